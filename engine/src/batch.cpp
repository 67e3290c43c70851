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

std::string trim(const std::string& s) {
  const size_t a = s.find_first_not_of(" \t\r");
  if (a == std::string::npos) return "";
  return s.substr(a, s.find_last_not_of(" \t\r") - a + 1);
}

std::vector<std::string> splitComma(const std::string& line) {
  std::vector<std::string> out;
  size_t p = 0;
  for (;;) {
    const size_t q = line.find(',', p);
    out.push_back(trim(line.substr(p, q == std::string::npos ? std::string::npos : q - p)));
    if (q == std::string::npos) break;
    p = q + 1;
  }
  return out;
}

double parseNumber(const std::string& s, const std::string& where) {
  try {
    size_t pos = 0;
    const double v = std::stod(s, &pos);
    if (pos == s.size() && std::isfinite(v)) return v;
  } catch (const std::exception&) {
  }
  throw InputError(where + ": expected a number, got '" + s + "'");
}

void checkId(const std::string& id, const std::string& where) {
  if (id.empty() || id[0] == '.') throw InputError(where + ": trial id must not be empty or start with '.'");
  for (char c : id)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.'))
      throw InputError(where + ": trial id '" + id + "' may only contain letters, digits, '_', '-', '.'");
}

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

std::vector<BatchTrial> readManifest(const std::string& path) {
  std::ifstream f(path);
  if (!f) throw InputError(path + ": cannot open manifest");
  const fs::path base = fs::path(path).parent_path();
  auto resolve = [&](const std::string& p) {
    if (p.empty() || fs::path(p).is_absolute()) return p;
    return (base / p).lexically_normal().string();
  };
  std::string line;
  std::vector<std::string> header;
  std::vector<BatchTrial> trials;
  std::set<std::string> ids;
  int lineno = 0;
  while (std::getline(f, line)) {
    ++lineno;
    const std::string t = trim(line);
    if (t.empty() || t[0] == '#') continue;
    const std::string where = path + ":" + std::to_string(lineno);
    auto cells = splitComma(t);
    if (header.empty()) {
      header = cells;
      static const std::set<std::string> known{"trial", "model", "motion", "reserves", "start",
                                               "end", "lowpass", "criterion", "exponent"};
      for (const auto& h : header)
        if (!known.count(h)) throw InputError(where + ": unknown manifest column '" + h + "'");
      for (const char* req : {"trial", "model", "motion"})
        if (std::find(header.begin(), header.end(), req) == header.end())
          throw InputError(where + ": manifest header lacks the required column '" + req + "'");
      continue;
    }
    if (cells.size() != header.size())
      throw InputError(where + ": expected " + std::to_string(header.size()) + " comma-separated cells, got " +
                       std::to_string(cells.size()));
    BatchTrial tr;
    for (size_t c = 0; c < header.size(); ++c) {
      const std::string& h = header[c];
      const std::string& v = cells[c];
      const std::string w = where + ", column '" + h + "'";
      if (h == "trial") tr.id = v;
      else if (h == "model") tr.model = resolve(v);
      else if (h == "motion") tr.motion = resolve(v);
      else if (h == "reserves") tr.reserves = resolve(v);
      else if (v.empty()) continue;
      else if (h == "start") tr.start = parseNumber(v, w);
      else if (h == "end") tr.end = parseNumber(v, w);
      else if (h == "lowpass") {
        if (v == "none" || v == "off") tr.lowpass_hz = std::nullopt;
        else {
          tr.lowpass_hz = parseNumber(v, w);
          if (!(*tr.lowpass_hz > 0)) throw InputError(w + ": cutoff must be > 0 Hz or 'none'");
        }
      } else if (h == "criterion") {
        if (v != "physiological" && v != "nonphysiological")
          throw InputError(w + ": expected physiological|nonphysiological, got '" + v + "'");
        tr.physiological = v == "physiological";
      } else if (h == "exponent") {
        tr.exponent = parseNumber(v, w);
        if (!(tr.exponent >= 1)) throw InputError(w + ": exponent must be >= 1");
      }
    }
    checkId(tr.id, where);
    if (tr.model.empty() || tr.motion.empty()) throw InputError(where + ": model and motion must not be empty");
    if (!ids.insert(tr.id).second) throw InputError(where + ": duplicate trial id '" + tr.id + "'");
    trials.push_back(tr);
  }
  if (header.empty()) throw InputError(path + ": empty manifest (no header line)");
  return trials;
}

std::vector<BatchTrial> trialsFromMotions(const std::string& model, const std::vector<std::string>& motions,
                                          const BatchTrial& options) {
  std::vector<BatchTrial> out;
  std::set<std::string> ids;
  for (const auto& m : motions) {
    BatchTrial t = options;
    t.model = model;
    t.motion = m;
    t.id = fs::path(m).stem().string();
    checkId(t.id, m);
    if (!ids.insert(t.id).second) throw InputError(m + ": two motions give the same trial id '" + t.id + "'");
    out.push_back(t);
  }
  return out;
}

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
