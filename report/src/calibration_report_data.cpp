// Readers of cost_history.csv and moment_arms.csv (see calibrate_report_data.hpp).
#include "calibration_report_data.hpp"
#include <sinew/report/errors.hpp>
#include <sinew/models/io.hpp>

#include <cerrno>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <stdexcept>

namespace sinew::report::calib_detail {

namespace {

using Header = std::map<std::string, size_t>;

[[noreturn]] void fail(const std::filesystem::path& f, size_t line, const std::string& what) {
  throw ReportError(f.string() + ":" + std::to_string(line) + ": " + what);
}

double parseNumber(const std::filesystem::path& f, size_t line, const std::string& col, const std::string& s) {
  if (s.empty()) return std::numeric_limits<double>::quiet_NaN();
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(s.c_str(), &end);
  if (end == s.c_str() || *end != '\0' || errno == ERANGE)
    fail(f, line, "column '" + col + "': expected a number, got '" + s + "'");
  return v;
}

Header readHeader(const std::filesystem::path& f, std::ifstream& is, const std::vector<std::string>& required,
                  std::vector<std::string>* names) {
  std::string line;
  if (!std::getline(is, line)) fail(f, 1, "empty file, expected a header line");
  if (!line.empty() && line.back() == '\r') line.pop_back();
  Header h;
  const auto cols = splitCsv(line);
  for (size_t i = 0; i < cols.size(); ++i) h[cols[i]] = i;
  for (const auto& r : required)
    if (!h.count(r)) fail(f, 1, "header lacks column '" + r + "'");
  if (names) *names = cols;
  return h;
}

}  // namespace

std::vector<std::string> splitCsv(const std::string& line) {
  std::vector<std::string> out;
  size_t b = 0;
  for (;;) {
    const size_t e = line.find(',', b);
    out.push_back(line.substr(b, e == std::string::npos ? std::string::npos : e - b));
    if (e == std::string::npos) break;
    b = e + 1;
  }
  return out;
}

std::vector<HistoryRun> readCostHistory(const std::filesystem::path& f, bool* present) {
  std::ifstream is(f);
  *present = static_cast<bool>(is);
  if (!is) return {};
  const std::vector<std::string> req = {"muscle", "run", "algorithm", "gradient", "start", "iteration", "cost_mm2",
                                        "fevals", "time_s"};
  const Header h = readHeader(f, is, req, nullptr);
  std::vector<HistoryRun> runs;
  std::map<std::string, size_t> open;  // run key -> index in runs
  std::string line;
  for (size_t ln = 2; std::getline(is, line); ++ln) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) continue;
    const auto c = splitCsv(line);
    if (c.size() != h.size())
      fail(f, ln, "expected " + std::to_string(h.size()) + " columns, got " + std::to_string(c.size()));
    auto col = [&](const char* n) -> const std::string& { return c[h.at(n)]; };
    auto val = [&](const char* n) { return parseNumber(f, ln, n, col(n)); };
    const std::string key = col("muscle") + "\n" + col("run") + "\n" + col("algorithm") + "\n" + col("gradient") +
                            "\n" + col("start");
    const double it = val("iteration");
    auto o = open.find(key);
    if (o == open.end() || runs[o->second].iteration.empty() || it <= runs[o->second].iteration.back()) {
      runs.push_back({col("muscle"), col("run"), col("algorithm"), col("gradient"), col("start"), {}, {}, {}, {}});
      open[key] = runs.size() - 1;
      o = open.find(key);
    }
    HistoryRun& r = runs[o->second];
    r.iteration.push_back(it);
    r.cost_mm2.push_back(val("cost_mm2"));
    r.fevals.push_back(val("fevals"));
    r.time_s.push_back(val("time_s"));
  }
  return runs;
}

int MomentArmTable::qColumn(const std::string& c) const {
  for (size_t i = 0; i < q_names.size(); ++i)
    if (q_names[i] == c + "_deg" || q_names[i] == c + "_m") return static_cast<int>(i);
  return -1;
}

std::string MomentArmTable::qUnit(int i) const {
  const std::string& n = q_names.at(static_cast<size_t>(i));
  return n.size() > 4 && n.compare(n.size() - 4, 4, "_deg") == 0 ? "deg" : "m";
}

MomentArmTable readMomentArms(const std::filesystem::path& f) {
  MomentArmTable t;
  std::ifstream is(f);
  if (!is) return t;
  t.present = true;
  std::vector<std::string> names;
  const Header h = readHeader(f, is, {"muscle", "coordinate", "set", "configuration", "target_mm", "model_mm",
                                      "engine_mm"}, &names);
  std::vector<size_t> qcols;
  for (size_t i = h.at("configuration") + 1; i < h.at("target_mm"); ++i) {
    // cppcheck-suppress containerOutOfBounds ; readHeader filled `names` through the pointer
    t.q_names.push_back(names.at(i));
    qcols.push_back(i);
  }
  std::string line;
  for (size_t ln = 2; std::getline(is, line); ++ln) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) continue;
    const auto c = splitCsv(line);
    if (c.size() != names.size())
      fail(f, ln, "expected " + std::to_string(names.size()) + " columns, got " + std::to_string(c.size()));
    auto val = [&](const std::string& n) { return parseNumber(f, ln, n, c[h.at(n)]); };
    MomentArmRow r;
    r.muscle = c[h.at("muscle")];
    r.coordinate = c[h.at("coordinate")];
    r.set = c[h.at("set")];
    const double k = val("configuration");
    if (!(k >= 0) || k != static_cast<double>(static_cast<int>(k)))
      fail(f, ln, "column 'configuration': expected a row index >= 0, got '" + c[h.at("configuration")] + "'");
    r.configuration = static_cast<int>(k);
    for (size_t i = 0; i < qcols.size(); ++i) r.q.push_back(parseNumber(f, ln, names[qcols[i]], c[qcols[i]]));
    r.target_mm = val("target_mm");
    r.model_mm = val("model_mm");
    r.engine_mm = val("engine_mm");
    t.rows.push_back(std::move(r));
  }
  return t;
}

}  // namespace sinew::report::calib_detail
