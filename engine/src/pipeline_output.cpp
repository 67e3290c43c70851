// Writing the pipeline's tables: temporary directory first, then rename.
#include <sinew/engine/errors.hpp>
#include <sinew/engine/pipeline.hpp>
#include <sinew/models/errors.hpp>
#include <sinew/models/io.hpp>

#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>

namespace sinew::engine {

namespace fs = std::filesystem;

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
    fs::create_directories(out);
    for (const auto& n : names) models::renameIntoPlace((tmp / n).string(), (out / n).string());
    fs::remove_all(tmp);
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
