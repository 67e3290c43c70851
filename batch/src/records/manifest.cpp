// `sinew batch` manifest CSV and motion-list trials (no Simbody: also built into
// the libFuzzer target fuzz/fuzz_manifest.cpp).
#include <sinew/batch/records.hpp>
#include <sinew/models/errors.hpp>
#include <sinew/models/io.hpp>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace sinew::batch {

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
  throw BatchError(where + ": expected a number, got '" + s + "'");
}

void checkId(const std::string& id, const std::string& where) {
  if (id.empty() || id[0] == '.') throw BatchError(where + ": trial id must not be empty or start with '.'");
  for (char c : id)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.'))
      throw BatchError(where + ": trial id '" + id + "' may only contain letters, digits, '_', '-', '.'");
}

}  // namespace

std::vector<BatchTrial> readManifest(const std::string& path) {
  std::istringstream f;
  try {
    std::string text = models::readTextFile(path);  // regular files only (a FIFO would block)
    if (text.compare(0, 3, "\xEF\xBB\xBF") == 0) text.erase(0, 3);  // UTF-8 BOM (spreadsheet exports), as motions
    f.str(text);
  } catch (const models::ParseError& e) {
    throw BatchError(std::string(e.what()) + " (manifest)");
  }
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
      static const std::set<std::string> known{"trial", "model",   "motion",    "reserves", "external_loads",
                                               "start", "end",     "lowpass",   "criterion", "exponent"};
      for (const auto& h : header)
        if (!known.count(h)) throw BatchError(where + ": unknown manifest column '" + h + "'");
      for (const char* req : {"trial", "model", "motion"})
        if (std::find(header.begin(), header.end(), req) == header.end())
          throw BatchError(where + ": manifest header lacks the required column '" + req + "'");
      continue;
    }
    if (cells.size() != header.size())
      throw BatchError(where + ": expected " + std::to_string(header.size()) + " comma-separated cells, got " +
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
      else if (h == "external_loads") tr.external_loads = resolve(v);
      else if (v.empty()) continue;
      else if (h == "start") tr.start = parseNumber(v, w);
      else if (h == "end") tr.end = parseNumber(v, w);
      else if (h == "lowpass") {
        if (v == "none" || v == "off") tr.lowpass_hz = std::nullopt;
        else {
          tr.lowpass_hz = parseNumber(v, w);
          if (!(*tr.lowpass_hz > 0)) throw BatchError(w + ": cutoff must be > 0 Hz or 'none'");
        }
      } else if (h == "criterion") {
        if (v != "physiological" && v != "nonphysiological")
          throw BatchError(w + ": expected physiological|nonphysiological, got '" + v + "'");
        tr.physiological = v == "physiological";
      } else if (h == "exponent") {
        tr.exponent = parseNumber(v, w);
        if (!(tr.exponent >= 1)) throw BatchError(w + ": exponent must be >= 1");
      }
    }
    checkId(tr.id, where);
    if (tr.model.empty() || tr.motion.empty()) throw BatchError(where + ": model and motion must not be empty");
    if (!ids.insert(tr.id).second) throw BatchError(where + ": duplicate trial id '" + tr.id + "'");
    trials.push_back(tr);
  }
  if (header.empty()) throw BatchError(path + ": empty manifest (no header line)");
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
    if (!ids.insert(t.id).second) throw BatchError(m + ": two motions give the same trial id '" + t.id + "'");
    out.push_back(t);
  }
  return out;
}

}  // namespace sinew::batch
