// Writing the pipeline's tables as one result set (models::StagedFiles).
#include <sinew/engine/errors.hpp>
#include <sinew/engine/pipeline.hpp>
#include <sinew/models/errors.hpp>
#include <sinew/models/io.hpp>
#include <sinew/models/result_set.hpp>

#include <filesystem>

namespace sinew::engine {

namespace fs = std::filesystem;

namespace {

// (file name, table) of every table of `r`, in the order written.
std::vector<std::pair<std::string, const models::Storage*>> pipelineTables(const PipelineResult& r, bool csv) {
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
  return files;
}

}  // namespace

std::vector<std::string> pipelineOutputNames(const PipelineResult& r, bool csv) {
  std::vector<std::string> names;
  for (const auto& f : pipelineTables(r, csv)) names.push_back(f.first);
  names.push_back("summary.json");
  return names;
}

std::vector<std::string> writePipelineOutputs(const PipelineResult& r, const std::string& dir, bool csv,
                                              const std::string& summary_json) {
  const auto files = pipelineTables(r, csv);
  // All or nothing (issue 24): staged inside the folder, then moved in together.
  const std::string out = dir.empty() ? "." : dir;
  try {
    models::StagedFiles set(out);
    for (const auto& [name, s] : files) {
      if (csv)
        models::writeCsv(*s, set.path(name));
      else
        models::writeStorage(*s, set.path(name));
    }
    set.addText("summary.json", summary_json + "\n");
    return set.commit();
  } catch (const fs::filesystem_error& e) {
    throw models::WriteError(std::string("writing results to '") + out + "': " + e.what());
  }
}

}  // namespace sinew::engine
