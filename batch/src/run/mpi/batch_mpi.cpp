// `mpirun -np K sinew batch ...` (see batch_mpi.hpp). Compiled only with SINEW_WITH_MPI.
#include <sinew/batch/batch_mpi.hpp>
#include <sinew/report/batch_report.hpp>

#include "../batch_internal.hpp"

#include <mpi.h>
#include <nlohmann/json.hpp>


#include <chrono>
#include <cstdlib>
#include <string>

namespace sinew::batch {

using nlohmann::json;

bool launchedByMpirun() {
  return std::getenv("OMPI_COMM_WORLD_SIZE") != nullptr || std::getenv("PMIX_RANK") != nullptr ||
         std::getenv("PMI_RANK") != nullptr;
}

BatchSummary runBatchMpi(const std::vector<BatchTrial>& trials, BatchOptions options, int& rank, int& ranks) {
  const auto t0 = std::chrono::steady_clock::now();
  MPI_Init(nullptr, nullptr);
  int initialized = 0;
  MPI_Initialized(&initialized);
  if (!initialized)  // MPI_Init bound to MUMPS's sequential stub (link order, see apps/CMakeLists.txt)
    throw BatchError("batch: MPI_Init did not initialize OpenMPI (a stub MPI_Init shadows it)");
  int size = 1;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  ranks = size;

  // Rank 0 clears leftovers of an interrupted run before anyone starts a trial.
  if (rank == 0) {
    BatchOptions clean = options;
    clean.write_summary = false;
    clean.progress = nullptr;
    batch::runBatch({}, clean);
  }
  MPI_Barrier(MPI_COMM_WORLD);

  std::vector<BatchTrial> mine;
  std::vector<size_t> index;
  for (size_t i = static_cast<size_t>(rank); i < trials.size(); i += static_cast<size_t>(size)) {
    mine.push_back(trials[i]);
    index.push_back(i);
  }
  options.in_process = true;
  options.write_summary = false;
  options.remove_leftovers = false;
  options.stop = nullptr;  // mpirun forwards signals to the ranks itself
  if (rank != 0) options.progress = nullptr;
  BatchSummary part;
  std::string error;
  try {
    part = batch::runBatch(mine, options);
  } catch (const std::exception& e) {
    error = e.what();
  }

  // Gather (index, status, error, wall, cpu) of every trial at rank 0 as JSON text.
  json mine_json = json::array();
  for (size_t k = 0; k < part.trials.size(); ++k) {
    const TrialResult& r = part.trials[k];
    mine_json.push_back({{"i", index[k]},
                         {"status", static_cast<int>(r.status)},
                         {"error", r.error},
                         {"wall_s", r.wall_s},
                         {"cpu_s", r.cpu_s}});
  }
  if (!error.empty()) mine_json = json{{"rank_error", error}};
  const std::string text = mine_json.dump();
  const int len = static_cast<int>(text.size());
  std::vector<int> lens(static_cast<size_t>(size)), offs(static_cast<size_t>(size));
  MPI_Gather(&len, 1, MPI_INT, lens.data(), 1, MPI_INT, 0, MPI_COMM_WORLD);
  std::string all;
  if (rank == 0) {
    int total = 0;
    for (int r = 0; r < size; ++r) offs[static_cast<size_t>(r)] = total, total += lens[static_cast<size_t>(r)];
    all.resize(static_cast<size_t>(total));
  }
  MPI_Gatherv(text.data(), len, MPI_CHAR, all.data(), lens.data(), offs.data(), MPI_CHAR, 0, MPI_COMM_WORLD);

  BatchSummary summary;
  if (rank == 0) {
    summary.trials.resize(trials.size());
    std::string rank_errors;
    for (int r = 0; r < size; ++r) {
      const json j = json::parse(all.substr(static_cast<size_t>(offs[static_cast<size_t>(r)]),
                                            static_cast<size_t>(lens[static_cast<size_t>(r)])));
      if (j.is_object()) {
        rank_errors += "rank " + std::to_string(r) + ": " + j.at("rank_error").get<std::string>() + "\n";
        continue;
      }
      for (const auto& e : j) {
        const size_t i = e.at("i").get<size_t>();
        TrialResult& t = summary.trials[i];
        t.trial = trials[i];
        t.status = static_cast<TrialResult::Status>(e.at("status").get<int>());
        t.error = e.at("error").get<std::string>();
        t.wall_s = e.at("wall_s").get<double>();
        t.cpu_s = e.at("cpu_s").get<double>();
        if (t.status != TrialResult::Status::Failed) {
          try {
            batch::readTrialMetrics(options.out_dir, t);
          } catch (const std::exception& ex) {
            t.status = TrialResult::Status::Failed;
            t.error = ex.what();
          }
        }
      }
    }
    for (size_t i = 0; i < trials.size(); ++i)
      if (summary.trials[i].trial.id.empty()) {
        summary.trials[i].trial = trials[i];
        summary.trials[i].status = TrialResult::Status::Failed;
        summary.trials[i].error = "not run: " + rank_errors;
      }
    for (const auto& t : summary.trials) {
      summary.failed += t.status == TrialResult::Status::Failed ? 1 : 0;
      summary.skipped += t.status == TrialResult::Status::Skipped ? 1 : 0;
    }
    summary.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    detail::writeBatchOutputs(summary, options.out_dir, options.report);
  } else {
    summary = part;
  }
  MPI_Finalize();
  return summary;
}

}  // namespace sinew::batch
