// `sinew batch` runner: input hashes, atomic per-trial output, worker processes, resume.
#include <sinew/batch/batch.hpp>
#include <sinew/report/batch_report.hpp>
#include <sinew/engine/pipeline.hpp>
#include <sinew/models/io.hpp>
#include <sinew/models/model.hpp>
#include <sinew/models/storage.hpp>

#include "batch_internal.hpp"
#include "batch_workers.hpp"

#include <unistd.h>

#include <csignal>

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <set>
#include <sstream>

namespace sinew::batch {

namespace fs = std::filesystem;

namespace {

std::string readBytes(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  if (!f) throw BatchError(path + ": cannot open file");
  std::ostringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

void fnv(std::uint64_t& h, const std::string& s) {
  for (unsigned char c : s) {
    h ^= c;
    h *= 1099511628211ULL;
  }
  h ^= 0xff;  // separator, so ("ab","c") != ("a","bc")
  h *= 1099511628211ULL;
}

std::string optionsString(const BatchTrial& t) {
  char buf[256];
  std::snprintf(buf, sizeof buf, "start=%s;end=%s;lowpass=%s;physiological=%d;exponent=%.17g",
                t.start ? std::to_string(*t.start).c_str() : "-", t.end ? std::to_string(*t.end).c_str() : "-",
                t.lowpass_hz ? std::to_string(*t.lowpass_hz).c_str() : "none", t.physiological ? 1 : 0,
                t.exponent);
  return buf;
}

}  // namespace

std::string trialInputHash(const BatchTrial& t) {
  std::uint64_t h = 1469598103934665603ULL;
  fnv(h, readBytes(t.model));
  fnv(h, readBytes(t.motion));
  fnv(h, t.reserves.empty() ? std::string("<no reserves>") : readBytes(t.reserves));
  fnv(h, optionsString(t));
  char buf[32];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

namespace {

// input_hash.txt: line 1 the hash, then one output file name per line.
bool trialComplete(const fs::path& dir, const std::string& hash) {
  std::ifstream f(dir / "input_hash.txt");
  std::string line;
  if (!f || !std::getline(f, line) || line != hash) return false;
  int n = 0;
  while (std::getline(f, line))
    if (!line.empty()) {
      if (!fs::is_regular_file(dir / line)) return false;
      ++n;
    }
  return n > 0;
}

void writeText(const fs::path& p, const std::string& text) {
  std::ofstream f(p, std::ios::binary);
  f << text;
  if (!f) throw BatchError(p.string() + ": write failed");
}

TrialResult runOne(const BatchTrial& t, const models::Model& model, const fs::path& out, bool force) {
  TrialResult res;
  res.trial = t;
  const std::string hash = trialInputHash(t);
  const fs::path dir = out / t.id;
  if (!force && trialComplete(dir, hash)) {
    res.status = TrialResult::Status::Skipped;
    readMetrics((dir / "batch_metrics.json").string(), res);
    return res;
  }
  engine::PipelineOptions opt;
  opt.lowpass_hz = t.lowpass_hz;
  opt.start_time = t.start;
  opt.end_time = t.end;
  opt.physiological = t.physiological;
  opt.exponent = t.exponent;
  if (!t.reserves.empty()) opt.reserves = models::readActuators(t.reserves, model);
  const models::Motion m = models::readMotion(t.motion);  // the degrees rule of `sinew id`, without a notice
  const models::Storage& motion = m.table;
  const bool degrees = m.in_degrees;
  const engine::PipelineResult r = engine::runPipeline(model, motion, degrees, opt);
  detail::computeMetrics(model, opt, r, res);

  const fs::path tmp = out / ("." + t.id + ".tmp-" + std::to_string(::getpid()));
  std::error_code ec;
  fs::remove_all(tmp, ec);
  try {
    auto files = engine::writePipelineOutputs(r, tmp.string(), false, detail::trialSummaryJson(res, degrees, r));
    writeText(tmp / "batch_metrics.json", metricsJson(res));
    files.push_back("batch_metrics.json");
    std::string h = hash + "\n";
    for (const auto& f : files) h += f + "\n";
    writeText(tmp / "input_hash.txt", h);
    fs::remove_all(dir);
    models::renameIntoPlace(tmp.string(), dir.string());
  } catch (...) {
    fs::remove_all(tmp, ec);
    throw;
  }
  return res;
}

void removeTree(const fs::path& p) {
  std::error_code ec;
  fs::remove_all(p, ec);
}

// Leftovers of an interrupted batch: temporary trial dirs (all, or only those of
// the given worker pids) and error notes of the old fork-per-trial runner.
void removeLeftovers(const fs::path& out, const std::vector<pid_t>* pids) {
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(out, ec)) {
    const std::string n = e.path().filename().string();
    if (n.empty() || n[0] != '.') continue;
    const size_t tmp = n.find(".tmp-");
    bool match = false;
    if (tmp != std::string::npos) {
      match = pids == nullptr;
      // ".<trial>.tmp-<pid>" and the writer's own ".<trial>.tmp-<pid>.sinew-tmp-<pid>"
      if (pids)
        for (pid_t pid : *pids) {
          const std::string p = std::to_string(pid);
          const size_t end = tmp + 5 + p.size();
          match = match || (n.compare(tmp + 5, p.size(), p) == 0 && (end == n.size() || n[end] == '.'));
        }
    } else if (pids == nullptr && n.size() > 6 && n.compare(n.size() - 6, 6, ".error") == 0) {
      match = true;
    }
    if (match) removeTree(e.path());
  }
}

}  // namespace

BatchSummary runBatch(const std::vector<BatchTrial>& trials, const BatchOptions& options) {
  const auto t0 = std::chrono::steady_clock::now();
  auto elapsed = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(); };
  if (options.out_dir.empty()) throw BatchError("batch: no output directory given");
  const fs::path out(options.out_dir);
  try {
    fs::create_directories(out);
  } catch (const fs::filesystem_error& e) {
    throw BatchError("batch: cannot create output directory '" + out.string() + "': " + e.what());
  }
  std::set<std::string> ids;
  for (const auto& t : trials)
    if (!ids.insert(t.id).second) throw BatchError("batch: duplicate trial id '" + t.id + "'");
  if (options.remove_leftovers) removeLeftovers(out, nullptr);

  // Shared, immutable model descriptions: one per distinct model file, read up
  // front (before any worker is forked, so workers share them copy-on-write).
  std::map<std::string, std::shared_ptr<const models::Model>> models_by_file;
  std::map<std::string, std::string> model_errors;
  for (const auto& t : trials) {
    if (models_by_file.count(t.model) || model_errors.count(t.model)) continue;
    try {
      models_by_file[t.model] = std::make_shared<const models::Model>(models::readOsim(t.model));
    } catch (const std::exception& e) {
      model_errors[t.model] = e.what();
    }
  }

  BatchSummary summary;
  summary.trials.resize(trials.size());
  int done = 0;
  auto finish = [&](size_t i, TrialResult res) {
    summary.trials[i] = std::move(res);
    ++done;
    if (summary.trials[i].status == TrialResult::Status::Failed) ++summary.failed;
    if (summary.trials[i].status == TrialResult::Status::Skipped) ++summary.skipped;
    if (options.progress)
      options.progress(done, static_cast<int>(trials.size()), summary.failed, summary.skipped, elapsed());
  };
  auto failed = [&](size_t i, const std::string& what) {
    TrialResult r;
    r.trial = trials[i];
    r.status = TrialResult::Status::Failed;
    r.error = what;
    return r;
  };

  // Decide per trial in the parent: model error, unchanged (skip) or to run.
  std::vector<size_t> todo;
  for (size_t i = 0; i < trials.size(); ++i) {
    const BatchTrial& t = trials[i];
    try {
      const auto me = model_errors.find(t.model);
      if (me != model_errors.end()) throw BatchError(me->second);
      const fs::path dir = out / t.id;
      if (!options.force && trialComplete(dir, trialInputHash(t))) {
        TrialResult r;
        r.trial = t;
        r.status = TrialResult::Status::Skipped;
        readMetrics((dir / "batch_metrics.json").string(), r);
        finish(i, std::move(r));
      } else {
        todo.push_back(i);
      }
    } catch (const std::exception& e) {
      finish(i, failed(i, e.what()));
    }
  }
  const volatile std::sig_atomic_t* stop = options.stop;
  auto stopped = [&] { return stop && *stop; };

  if (options.in_process) {
    // Sequential in this process (MPI ranks, debugging); stops between trials.
    for (size_t i : todo) {
      if (stopped()) break;
      const auto w0 = std::chrono::steady_clock::now();
      TrialResult r;
      try {
        r = runOne(trials[i], *models_by_file.at(trials[i].model), out, true);
      } catch (const std::exception& e) {
        r = failed(i, e.what());
      }
      r.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - w0).count();
      finish(i, std::move(r));
    }
  } else if (!todo.empty()) {
    // Persistent worker processes (MUMPS is not thread-safe; see batch_workers.hpp).
    const int jobs = std::max(1, std::min<int>(options.jobs, static_cast<int>(todo.size())));
    detail::WorkerPool pool(jobs, [&](size_t i) {
      runOne(trials[i], *models_by_file.at(trials[i].model), out, true);
    });
    size_t next = 0;
    while (next < todo.size() || pool.busyWorkers() > 0) {
      while (next < todo.size() && pool.idleWorkers() > 0 && !stopped()) pool.submit(todo[next++]);
      detail::WorkerReport rep;
      if (!pool.next(rep, stop)) {
        // Interrupted: running trials are discarded (their temporary dirs removed).
        const std::vector<pid_t> busy = pool.killAll();
        removeLeftovers(out, &busy);
        break;
      }
      TrialResult r;
      if (rep.ok) {
        try {
          r.trial = trials[rep.index];
          readMetrics((out / trials[rep.index].id / "batch_metrics.json").string(), r);
        } catch (const std::exception& e) {
          r = failed(rep.index, e.what());
        }
      } else {
        r = failed(rep.index, rep.error);
      }
      r.wall_s = rep.wall_s;
      r.cpu_s = rep.cpu_s;
      finish(rep.index, std::move(r));
    }
  }
  summary.wall_s = elapsed();
  if (stopped() && done < static_cast<int>(trials.size())) {
    summary.interrupted = static_cast<int>(*stop);
    for (size_t i = 0; i < trials.size(); ++i)
      if (summary.trials[i].trial.id.empty()) summary.trials[i] = failed(i, "not run (interrupted)");
    return summary;  // summary files and report are left as they were
  }
  if (options.write_summary) {
    writeBatchSummary(summary, out.string());
    if (options.report) report::writeBatchReport(out.string());
  }
  return summary;
}


}  // namespace sinew::batch
