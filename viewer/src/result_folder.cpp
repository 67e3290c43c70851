// Which kind of result folder `sinew view` was given, and the files it needs.
#include <sinew/data_path.hpp>
#include <sinew/viewer/view.hpp>

#include <filesystem>
#include <fstream>

namespace sinew::viewer {

namespace fs = std::filesystem;

const char* toString(ResultKind k) {
  switch (k) {
    case ResultKind::Id: return "id";
    case ResultKind::BatchTrial: return "batch-trial";
    case ResultKind::SimulateModel: return "simulate-model";
    case ResultKind::SimulateScene: return "simulate-scene";
  }
  return "?";
}

namespace {

nlohmann::json readJson(const fs::path& p) {
  std::ifstream in(p);
  if (!in) throw ViewerError(p.string() + ": cannot open");
  try {
    nlohmann::json j;
    in >> j;
    if (!j.is_object()) throw ViewerError(p.string() + ": expected a JSON object");
    return j;
  } catch (const nlohmann::json::exception& e) {  // parse_error, out_of_range for 1e99999
    throw ViewerError(p.string() + ": invalid JSON: " + e.what());
  }
}

// A file named in summary.json (`key`): as written when it exists, else relative
// to the folder and its parents, else under the bundled data folder.
std::string resolveNamed(const fs::path& dir, const nlohmann::json& summary, const std::string& key,
                         const std::string& override_file) {
  const fs::path summary_file = dir / "summary.json";
  if (!override_file.empty()) {
    if (!fs::is_regular_file(override_file))
      throw ViewerError("--" + key + " " + override_file + ": no such file");
    return override_file;
  }
  if (!summary.contains(key) || !summary[key].is_string() || summary[key].get<std::string>().empty())
    throw ViewerError(summary_file.string() + ": expected a \"" + key + "\" file name (or pass --" + key + ")");
  const fs::path named = summary[key].get<std::string>();
  if (fs::is_regular_file(named)) return named.string();
  if (named.is_relative()) {
    for (fs::path p = fs::absolute(dir).lexically_normal(); !p.empty(); p = p.parent_path()) {
      if (fs::is_regular_file(p / named)) return (p / named).lexically_normal().string();
      if (p == p.root_path()) break;
    }
    const std::string s = named.generic_string();
    if (s.rfind("data/", 0) == 0) {
      const std::string bundled = dataPath(s.substr(5));
      if (fs::is_regular_file(bundled)) return bundled;
    }
  }
  throw ViewerError(summary_file.string() + ": the " + key + " file '" + named.string() +
                    "' does not exist (relative to the current directory, the folder or its parents); run "
                    "`sinew view` from the directory the run was started in, or pass --" + key + " FILE");
}

}  // namespace

ResultFolder openResultFolder(const std::string& dir_arg, const ViewOptions& options) {
  ResultFolder f;
  fs::path dir = dir_arg;
  if (fs::is_regular_file(dir) && dir.filename() == "paths.json") dir = dir.parent_path();
  if (dir.empty()) dir = ".";
  f.dir = dir.string();
  if (!fs::is_directory(dir))
    throw ViewerError(dir_arg + ": no such result folder (expected the --out folder of sinew id, sinew simulate or a "
                      "sinew batch trial)");
  if (fs::is_regular_file(dir / "paths.json")) {
    f.kind = ResultKind::SimulateScene;
    f.summary = readJson(dir / "paths.json");
    if (f.summary.value("format", "") != "sinew-simulate-paths-1" || !f.summary.contains("frames") ||
        !f.summary["frames"].is_array() || f.summary["frames"].empty())
      throw ViewerError((dir / "paths.json").string() + ": expected a sinew-simulate-paths-1 file with frames");
    return f;
  }
  if (!fs::is_regular_file(dir / "summary.json"))
    throw ViewerError(dir.string() + ": not a result folder: expected summary.json (sinew id, sinew simulate "
                      "--model, a sinew batch trial) or paths.json (sinew simulate SCENE)");
  f.summary = readJson(dir / "summary.json");
  if (fs::is_regular_file(dir / "states.sto") && !fs::is_regular_file(dir / "inverse_dynamics.sto")) {
    f.kind = ResultKind::SimulateModel;
    f.states_file = (dir / "states.sto").string();
    f.model_file = resolveNamed(dir, f.summary, "model", options.model_file);
    return f;
  }
  if (f.summary.contains("trials"))
    throw ViewerError(dir.string() + ": this is a sinew batch folder; view one of its trials: sinew view " +
                      (dir / "<trial>").string());
  if (!fs::is_regular_file(dir / "inverse_dynamics.sto"))
    throw ViewerError(dir.string() + ": expected inverse_dynamics.sto next to summary.json (a sinew id result "
                      "folder) or states.sto (sinew simulate --model)");
  f.kind = f.summary.contains("trial") ? ResultKind::BatchTrial : ResultKind::Id;
  f.model_file = resolveNamed(dir, f.summary, "model", options.model_file);
  f.motion_file = resolveNamed(dir, f.summary, "motion", options.motion_file);
  return f;
}

}  // namespace sinew::viewer
