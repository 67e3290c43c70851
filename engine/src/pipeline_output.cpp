// Writing the pipeline's tables: temporary directory first, then rename.
#include <sinew/engine/errors.hpp>
#include <sinew/engine/pipeline.hpp>
#include <sinew/models/errors.hpp>
#include <sinew/models/io.hpp>

#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>

namespace sinew::engine {

namespace fs = std::filesystem;

namespace {

// Puts the complete result set `tmp` (a sibling of `out`, same file system) in
// place of `out` (issue 24: moving the files one by one left a mixed set when
// one rename failed). No `out` yet: one rename. An existing `out` is moved aside
// first, `tmp` renamed onto it, then the entries of the old folder that are not
// results of this run (other files the user keeps there) moved back in and the
// rest (the previous results) removed; if the switch fails the old folder is
// renamed back, so `out` holds either the previous or the new complete set. A
// folder that cannot be renamed (a symlink, the current directory, a mount
// point) gets the files one by one, as before.
void switchResultSet(const fs::path& tmp, const fs::path& out, const std::vector<std::string>& names) {
  std::error_code ec;
  if (!fs::exists(fs::symlink_status(out, ec))) {
    if (out.has_parent_path()) fs::create_directories(out.parent_path());
    models::renameIntoPlace(tmp.string(), out.string());
    return;
  }
  const fs::path old = out.string() + ".sinew-old-" + std::to_string(::getpid());
  if (fs::is_symlink(fs::symlink_status(out, ec)) || std::rename(out.c_str(), old.c_str()) != 0) {
    for (const auto& n : names) models::renameIntoPlace((tmp / n).string(), (out / n).string());
    fs::remove_all(tmp);
    return;
  }
  if (std::rename(tmp.c_str(), out.c_str()) != 0) {
    const int e = errno;
    std::rename(old.c_str(), out.c_str());  // the previous set back in place
    throw models::WriteError(out.string() + ": cannot switch the new results in (" + std::strerror(e) +
                             "); previous results kept");
  }
  for (const auto& entry : fs::directory_iterator(old)) {
    const std::string n = entry.path().filename().string();
    if (std::find(names.begin(), names.end(), n) == names.end()) fs::rename(entry.path(), out / n);
  }
  fs::remove_all(old, ec);
}

}  // namespace

std::vector<std::string> writePipelineOutputs(const PipelineResult& r, const std::string& dir, bool csv,
                                              const std::string& summary_json) {
  const std::string ext = csv ? ".csv" : ".sto";
  const std::string pre = r.model_name.empty() ? "" : r.model_name + "_";
  std::vector<std::pair<std::string, const models::Storage*>> files;
  files.push_back({"inverse_dynamics" + ext, &r.inverse_dynamics});
  files.push_back({pre + "MuscleAnalysis_Length" + ext, &r.length});
  files.push_back({pre + "MuscleAnalysis_LengtheningSpeed" + ext, &r.lengthening_speed});
  files.push_back({pre + "MuscleAnalysis_FiberLength" + ext, &r.fiber_length});
  files.push_back({pre + "MuscleAnalysis_PennationAngle" + ext, &r.pennation_angle});
  for (const auto& s : r.moment_arms) files.push_back({pre + "MuscleAnalysis_" + s.name + ext, &s});
  files.push_back({"Wrapping_diagnostics" + ext, &r.wrapping_diagnostics});
  if (r.so_ran) {
    files.push_back({pre + "StaticOptimization_activation" + ext, &r.so_activation});
    files.push_back({pre + "StaticOptimization_force" + ext, &r.so_force});
  }
  files.push_back({"JointReaction_ReactionLoads" + ext, &r.reactions});

  const fs::path out(dir.empty() ? "." : dir);
  const fs::path tmp = out.string() + ".sinew-tmp-" + std::to_string(::getpid());
  std::vector<std::string> names;
  try {
    fs::remove_all(tmp);
    fs::create_directories(tmp);
    for (const auto& [name, s] : files) {
      if (csv)
        models::writeCsv(*s, (tmp / name).string());
      else
        models::writeStorage(*s, (tmp / name).string());
      names.push_back(name);
    }
    {
      std::ofstream js(tmp / "summary.json");
      js << summary_json << "\n";
      js.close();  // buffered bytes are written here: check after closing (disk full)
      if (!js) throw models::WriteError((tmp / "summary.json").string() + ": write failed");
    }
    names.push_back("summary.json");
    switchResultSet(tmp, out, names);
  } catch (const fs::filesystem_error& e) {
    std::error_code ec;
    fs::remove_all(tmp, ec);
    throw models::WriteError(std::string("writing results to '") + out.string() + "': " + e.what());
  } catch (...) {
    std::error_code ec;
    fs::remove_all(tmp, ec);
    throw;
  }
  return names;
}

}  // namespace sinew::engine
