// `sinew batch` runner: input hashes, atomic per-trial output, worker processes, resume.
#include <sinew/batch/batch.hpp>
#include <sinew/report/batch_report.hpp>
#include <sinew/engine/pipeline.hpp>
#include <sinew/models/io.hpp>
#include <sinew/models/result_set.hpp>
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

void detail::writeBatchOutputs(const BatchSummary& s, const std::string& out_dir, bool report) {
  models::StagedFiles set(out_dir);
  writeBatchSummary(s, set);
  if (report) set.addText("report.html", report::renderBatchReport(out_dir, set.staged("summary.json")));
  set.commit();
}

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
  if (!t.external_loads.empty()) {  // the XML and the data file it names
    fnv(h, readBytes(t.external_loads));
    fnv(h, readBytes(models::readExternalLoads(t.external_loads).datafile_path));
  }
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
  models::Model trial_model = model;  // plus the --reserves file's body actuators, as sinew id does
  if (!t.reserves.empty()) {
    const models::ActuatorFile af = models::readActuatorFile(t.reserves, model);
    opt.reserves = af.coordinate;
    trial_model.body_actuators.insert(trial_model.body_actuators.end(), af.body.begin(), af.body.end());
  }
  if (!t.external_loads.empty()) {
    opt.external_loads = models::readExternalLoads(t.external_loads);
    models::checkExternalLoads(*opt.external_loads, model);
  }
  const models::Motion m = models::readMotion(t.motion);  // the degrees rule of `sinew id`, without a notice
  const models::Storage& motion = m.table;
  const bool degrees = m.in_degrees;
  const engine::PipelineResult r = engine::runPipeline(trial_model, motion, degrees, opt);
  detail::computeMetrics(trial_model, opt, r, res);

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

fs::path createOutputDir(const BatchOptions& options) {
  if (options.out_dir.empty()) throw BatchError("batch: no output directory given");
  const fs::path out(options.out_dir);
  try {
    fs::create_directories(out);
  } catch (const fs::filesystem_error& e) {
    throw BatchError("batch: cannot create output directory '" + out.string() + "': " + e.what());
  }
  return out;
}

void requireUniqueIds(const std::vector<BatchTrial>& trials) {
  std::set<std::string> ids;
  for (const auto& t : trials)
    if (!ids.insert(t.id).second) throw BatchError("batch: duplicate trial id '" + t.id + "'");
}

// Shared, immutable model descriptions: one per distinct model file, read up
// front (before any worker is forked, so workers share them copy-on-write).
struct ModelCache {
  std::map<std::string, std::shared_ptr<const models::Model>> by_file;
  std::map<std::string, std::string> errors;
};

ModelCache readModels(const std::vector<BatchTrial>& trials) {
  ModelCache mc;
  for (const auto& t : trials) {
    if (mc.by_file.count(t.model) || mc.errors.count(t.model)) continue;
    try {
      mc.by_file[t.model] = std::make_shared<const models::Model>(models::readOsim(t.model));
    } catch (const std::exception& e) {
      mc.errors[t.model] = e.what();
    }
  }
  return mc;
}

// One batch after its output directory and models are ready: per-trial results
// as they finish (with the progress callback), then the summary files.
class BatchRun {
 public:
  BatchRun(const std::vector<BatchTrial>& trials, const BatchOptions& options, const fs::path& out,
           std::chrono::steady_clock::time_point t0, ModelCache models)
      : trials_(trials), options_(options), out_(out), t0_(t0), models_(std::move(models)), stop_(options.stop) {
    summary_.trials.resize(trials.size());
  }

  // Decide per trial in the parent: model error, unchanged (skip) or to run.
  std::vector<size_t> planTrials() {
    std::vector<size_t> todo;
    for (size_t i = 0; i < trials_.size(); ++i) {
      const BatchTrial& t = trials_[i];
      try {
        const auto me = models_.errors.find(t.model);
        if (me != models_.errors.end()) throw BatchError(me->second);
        const fs::path dir = out_ / t.id;
        if (!options_.force && trialComplete(dir, trialInputHash(t))) {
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
    return todo;
  }

  // Sequential in this process (MPI ranks, debugging); stops between trials.
  void runInProcess(const std::vector<size_t>& todo) {
    for (size_t i : todo) {
      if (stopped()) break;
      const auto w0 = std::chrono::steady_clock::now();
      TrialResult r;
      try {
        r = runOne(trials_[i], *models_.by_file.at(trials_[i].model), out_, true);
      } catch (const std::exception& e) {
        r = failed(i, e.what());
      }
      r.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - w0).count();
      finish(i, std::move(r));
    }
  }

  // Persistent worker processes (MUMPS is not thread-safe; see batch_workers.hpp).
  void runInWorkers(const std::vector<size_t>& todo) {
    const int jobs = std::max(1, std::min<int>(options_.jobs, static_cast<int>(todo.size())));
    detail::WorkerPool pool(jobs, [&](size_t i) {
      runOne(trials_[i], *models_.by_file.at(trials_[i].model), out_, true);
    });
    size_t next = 0;
    while (next < todo.size() || pool.busyWorkers() > 0) {
      while (next < todo.size() && pool.idleWorkers() > 0 && !stopped()) pool.submit(todo[next++]);
      detail::WorkerReport rep;
      if (!pool.next(rep, stop_)) {
        // Interrupted: running trials are discarded (their temporary dirs removed).
        const std::vector<pid_t> busy = pool.killAll();
        removeLeftovers(out_, &busy);
        break;
      }
      TrialResult r;
      if (rep.ok) {
        try {
          r.trial = trials_[rep.index];
          readMetrics((out_ / trials_[rep.index].id / "batch_metrics.json").string(), r);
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

  // Summary files and report, unless interrupted (then they are left as they were).
  BatchSummary complete() {
    summary_.wall_s = elapsed();
    if (stopped() && done_ < static_cast<int>(trials_.size())) {
      summary_.interrupted = static_cast<int>(*stop_);
      for (size_t i = 0; i < trials_.size(); ++i)
        if (summary_.trials[i].trial.id.empty()) summary_.trials[i] = failed(i, "not run (interrupted)");
      return std::move(summary_);
    }
    if (options_.write_summary) detail::writeBatchOutputs(summary_, out_.string(), options_.report);
    return std::move(summary_);
  }

 private:
  double elapsed() const { return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0_).count(); }
  bool stopped() const { return stop_ && *stop_; }

  void finish(size_t i, TrialResult res) {
    summary_.trials[i] = std::move(res);
    ++done_;
    if (summary_.trials[i].status == TrialResult::Status::Failed) ++summary_.failed;
    if (summary_.trials[i].status == TrialResult::Status::Skipped) ++summary_.skipped;
    if (options_.progress)
      options_.progress(done_, static_cast<int>(trials_.size()), summary_.failed, summary_.skipped, elapsed());
  }

  TrialResult failed(size_t i, const std::string& what) const {
    TrialResult r;
    r.trial = trials_[i];
    r.status = TrialResult::Status::Failed;
    r.error = what;
    return r;
  }

  const std::vector<BatchTrial>& trials_;
  const BatchOptions& options_;
  const fs::path out_;
  const std::chrono::steady_clock::time_point t0_;
  const ModelCache models_;
  const volatile std::sig_atomic_t* stop_;
  BatchSummary summary_;
  int done_ = 0;
};

}  // namespace

BatchSummary runBatch(const std::vector<BatchTrial>& trials, const BatchOptions& options) {
  const auto t0 = std::chrono::steady_clock::now();
  const fs::path out = createOutputDir(options);
  requireUniqueIds(trials);
  if (options.remove_leftovers) removeLeftovers(out, nullptr);
  BatchRun run(trials, options, out, t0, readModels(trials));
  const std::vector<size_t> todo = run.planTrials();
  if (options.in_process) run.runInProcess(todo);
  else if (!todo.empty()) run.runInWorkers(todo);
  return run.complete();
}


}  // namespace sinew::batch
