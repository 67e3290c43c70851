// `sinew batch` runner: manifest, input hashes, thread pool, atomic per-trial output.
#include <sinew/engine/batch.hpp>
#include <sinew/engine/errors.hpp>
#include <sinew/engine/pipeline.hpp>
#include <sinew/models/model.hpp>
#include <sinew/models/storage.hpp>

#include "batch_internal.hpp"

#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>

#include <algorithm>
#include <atomic>
#include <cctype>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <mutex>
#include <set>
#include <sstream>
#include <thread>

namespace sinew::engine {

namespace fs = std::filesystem;

namespace {

std::string readBytes(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  if (!f) throw InputError(path + ": cannot open file");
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
  if (!f) throw InputError(p.string() + ": write failed");
}

TrialResult runOne(const BatchTrial& t, const models::Model& model, const fs::path& out, bool force) {
  TrialResult res;
  res.trial = t;
  const std::string hash = trialInputHash(t);
  const fs::path dir = out / t.id;
  if (!force && trialComplete(dir, hash)) {
    res.status = TrialResult::Status::Skipped;
    batch_detail::readMetrics((dir / "batch_metrics.json").string(), res);
    return res;
  }
  PipelineOptions opt;
  opt.lowpass_hz = t.lowpass_hz;
  opt.start_time = t.start;
  opt.end_time = t.end;
  opt.physiological = t.physiological;
  opt.exponent = t.exponent;
  if (!t.reserves.empty()) opt.reserves = models::readActuators(t.reserves, model);
  const models::Storage motion = models::readStorage(t.motion);
  const bool degrees = motion.in_degrees ? *motion.in_degrees : fs::path(t.motion).extension() != ".sto";
  const PipelineResult r = runPipeline(model, motion, degrees, opt);
  batch_detail::computeMetrics(model, opt, r, res);

  const fs::path tmp = out / ("." + t.id + ".tmp-" + std::to_string(::getpid()));
  std::error_code ec;
  fs::remove_all(tmp, ec);
  try {
    auto files = writePipelineOutputs(r, tmp.string(), false, batch_detail::trialSummaryJson(res, degrees, r));
    writeText(tmp / "batch_metrics.json", batch_detail::metricsJson(res));
    files.push_back("batch_metrics.json");
    std::string h = hash + "\n";
    for (const auto& f : files) h += f + "\n";
    writeText(tmp / "input_hash.txt", h);
    fs::remove_all(dir);
    fs::rename(tmp, dir);
  } catch (...) {
    fs::remove_all(tmp, ec);
    throw;
  }
  return res;
}

// Ipopt's MUMPS (Debian libmumps-seq) is not thread-safe: two concurrent SO
// solves abort in DMUMPS_LOAD_INIT. With jobs > 1 each trial therefore runs in
// a fork()ed child process (the worker thread waits for it); the child writes
// OUT/<trial>/ atomically as in runOne and reports an error through a file.
// The model description is read once before forking and shared copy-on-write.
TrialResult runInChild(const BatchTrial& t, const models::Model& model, const fs::path& out, bool force) {
  TrialResult res;
  res.trial = t;
  const std::string hash = trialInputHash(t);
  const fs::path dir = out / t.id;
  if (!force && trialComplete(dir, hash)) {
    res.status = TrialResult::Status::Skipped;
    batch_detail::readMetrics((dir / "batch_metrics.json").string(), res);
    return res;
  }
  const fs::path err = out / ("." + t.id + ".error");
  std::error_code ec;
  fs::remove(err, ec);
  std::fflush(nullptr);
  const pid_t pid = ::fork();
  if (pid < 0) throw InputError("batch: fork() failed for trial '" + t.id + "'");
  if (pid == 0) {
    int code = 0;
    try {
      runOne(t, model, out, true);
    } catch (const std::exception& e) {
      std::ofstream f(err, std::ios::binary);
      f << e.what();
      code = 1;
    } catch (...) {
      code = 1;
    }
    ::_exit(code);
  }
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    std::string what;
    if (fs::exists(err)) {
      std::ifstream f(err, std::ios::binary);
      std::ostringstream ss;
      ss << f.rdbuf();
      what = ss.str();
      fs::remove(err, ec);
    }
    if (what.empty())
      what = WIFSIGNALED(status) ? "trial process killed by signal " + std::to_string(WTERMSIG(status))
                                 : "trial process exited with status " + std::to_string(WEXITSTATUS(status));
    throw InputError(what);
  }
  batch_detail::readMetrics((dir / "batch_metrics.json").string(), res);
  return res;
}

}  // namespace

BatchSummary runBatch(const std::vector<BatchTrial>& trials, const BatchOptions& options) {
  const auto t0 = std::chrono::steady_clock::now();
  auto elapsed = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(); };
  if (options.out_dir.empty()) throw InputError("batch: no output directory given");
  const fs::path out(options.out_dir);
  try {
    fs::create_directories(out);
  } catch (const fs::filesystem_error& e) {
    throw InputError("batch: cannot create output directory '" + out.string() + "': " + e.what());
  }
  std::set<std::string> ids;
  for (const auto& t : trials)
    if (!ids.insert(t.id).second) throw InputError("batch: duplicate trial id '" + t.id + "'");
  // Leftovers of an interrupted batch (temporary trial dirs, error notes) are removed.
  for (const auto& e : fs::directory_iterator(out)) {
    const std::string n = e.path().filename().string();
    if (!n.empty() && n[0] == '.' && (n.find(".tmp-") != std::string::npos ||
                                      (n.size() > 6 && n.compare(n.size() - 6, 6, ".error") == 0))) {
      std::error_code ec;
      fs::remove_all(e.path(), ec);
    }
  }

  // Shared, immutable model descriptions: one per distinct model file, read up front.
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

  const int jobs = std::max(1, std::min<int>(options.jobs, static_cast<int>(std::max<size_t>(1, trials.size()))));
  BatchSummary summary;
  summary.trials.resize(trials.size());
  std::atomic<size_t> next{0};
  std::mutex mu;
  int done = 0;
  auto worker = [&] {
    for (;;) {
      const size_t i = next.fetch_add(1);
      if (i >= trials.size()) return;
      const BatchTrial& t = trials[i];
      const auto w0 = std::chrono::steady_clock::now();
      TrialResult res;
      try {
        const auto me = model_errors.find(t.model);
        if (me != model_errors.end()) throw InputError(me->second);
        res = jobs > 1 ? runInChild(t, *models_by_file.at(t.model), out, options.force)
                       : runOne(t, *models_by_file.at(t.model), out, options.force);
      } catch (const std::exception& e) {
        res = TrialResult{};
        res.trial = t;
        res.status = TrialResult::Status::Failed;
        res.error = e.what();
      }
      res.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - w0).count();
      std::lock_guard<std::mutex> lock(mu);
      summary.trials[i] = std::move(res);
      ++done;
      if (summary.trials[i].status == TrialResult::Status::Failed) ++summary.failed;
      if (summary.trials[i].status == TrialResult::Status::Skipped) ++summary.skipped;
      if (options.progress)
        options.progress(done, static_cast<int>(trials.size()), summary.failed, summary.skipped, elapsed());
    }
  };
  std::vector<std::thread> pool;
  for (int k = 1; k < jobs; ++k) pool.emplace_back(worker);
  worker();
  for (auto& th : pool) th.join();
  summary.wall_s = elapsed();
  writeBatchSummary(summary, out.string());
  return summary;
}

}  // namespace sinew::engine
