// OpenSim Storage (.sto / .mot) reader and writer.
//
// Two header dialects are read:
//  * old SIMM style: name line, nRows=, nColumns=, optionally a
//    "# SIMM Motion File Header:" block with `datacolumns N`, `datarows N`,
//    `otherdata N`, `range a b`, `name ...`, then `endheader`;
//  * OpenSim 4 style: name line, version=1, nRows=, nColumns=,
//    inDegrees=yes|no, free-text comment lines, `endheader`.
// Files written by OpenSim's STOFileAdapter start directly with key=value
// lines (no name line); those are read too. After `endheader` comes one label
// row beginning with `time`, then numeric rows; cells are tab or space
// separated. nColumns counts the time column.
//
// OpenSim 4 table files (`version=` 2 or more; STOFileAdapter writes
// version=3, DataType=double, OpenSimVersion=...) are read as OpenSim reads
// them: Storage(file) hands such files to the STOFileAdapter, which keeps
// nRows/nColumns as plain metadata and lets the label row and the data rows
// decide the table's shape (every data row must still have one value per
// label). So for those files a disagreeing nRows/nColumns is not an error but
// one notice (Storage::notices). Older files (no version, or version=1) are
// read by OpenSim's legacy reader, which reads exactly nRows x nColumns
// numbers; there a disagreement is still an error (truncated file).
#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <sinew/models/io.hpp>
#include "sinew/models/errors.hpp"
#include "sinew/models/storage.hpp"

namespace sinew::models {
namespace {

constexpr double kPi = 3.14159265358979323846;

std::string trim(const std::string& s) {
  const char* ws = " \t\r\n\f\v";
  const size_t b = s.find_first_not_of(ws);
  if (b == std::string::npos) return "";
  const size_t e = s.find_last_not_of(ws);
  return s.substr(b, e - b + 1);
}

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

std::vector<std::string> splitLines(const std::string& text) {
  std::vector<std::string> lines;
  std::string cur;
  for (char c : text) {
    if (c == '\n') {
      if (!cur.empty() && cur.back() == '\r') cur.pop_back();
      lines.push_back(cur);
      cur.clear();
    } else {
      cur.push_back(c);
    }
  }
  if (!cur.empty()) {
    if (cur.back() == '\r') cur.pop_back();
    lines.push_back(cur);
  }
  return lines;
}

std::vector<std::string> splitWhitespace(const std::string& line) {
  std::vector<std::string> out;
  std::istringstream ss(line);
  std::string tok;
  while (ss >> tok) out.push_back(tok);
  return out;
}

// Labels are tab-separated (they may contain spaces); a label row without any
// tab is split on whitespace. Empty trailing fields (trailing tabs) are dropped.
std::vector<std::string> splitLabels(const std::string& line) {
  if (line.find('\t') == std::string::npos) return splitWhitespace(line);
  std::vector<std::string> out;
  size_t start = 0;
  while (true) {
    const size_t tab = line.find('\t', start);
    out.push_back(trim(line.substr(start, tab == std::string::npos ? std::string::npos : tab - start)));
    if (tab == std::string::npos) break;
    start = tab + 1;
  }
  while (!out.empty() && out.back().empty()) out.pop_back();
  return out;
}

class Reader {
 public:
  Reader(const std::string& text, const std::string& source) : lines_(splitLines(text)), src_(source) {}

  Storage read() {
    Storage s;
    s.source_file = src_;
    const size_t end = readHeader(s);
    readBody(s, end + 1);
    return s;
  }

 private:
  [[noreturn]] void fail(size_t line_index, const std::string& what) const {
    throw ParseError(src_ + ":" + std::to_string(line_index + 1) + ": " + what);
  }
  [[noreturn]] void failFile(const std::string& what) const { throw ParseError(src_ + ": " + what); }

  long parseCount(size_t i, const std::string& key, const std::string& value) const {
    char* endp = nullptr;
    errno = 0;
    const long n = std::strtol(value.c_str(), &endp, 10);
    if (value.empty() || *endp != '\0' || errno != 0 || n < 0) {
      fail(i, "header '" + key + "': expected a non-negative integer, got '" + value + "'");
    }
    return n;
  }

  struct DeclaredCount {
    size_t line = 0;
    std::string key, value;  // key empty: not in the header
  };

  // nRows/nColumns: -1 if absent. A malformed count is an error in older files;
  // OpenSim 4 table files keep it as text that nothing reads, so it is ignored.
  long parseDeclaredCount(const DeclaredCount& d) const {
    if (d.key.empty()) return -1;
    if (version_ >= 2) {
      char* endp = nullptr;
      errno = 0;
      const long n = std::strtol(d.value.c_str(), &endp, 10);
      return (d.value.empty() || *endp != '\0' || errno != 0 || n < 0) ? -1 : n;
    }
    return parseCount(d.line, d.key, d.value);
  }

  // Returns the index of the `endheader` line.
  size_t readHeader(Storage& s) {
    size_t i = 0;
    while (i < lines_.size() && trim(lines_[i]).empty()) ++i;
    if (i == lines_.size()) failFile("empty file (expected a storage header ending in 'endheader')");
    bool first = true;
    for (; i < lines_.size(); ++i) {
      const std::string line = trim(lines_[i]);
      if (lower(line) == "endheader") {
        n_rows_ = parseDeclaredCount(n_rows_text_);
        n_columns_ = parseDeclaredCount(n_columns_text_);
        return i;
      }
      if (line.empty()) continue;
      if (lower(line).rfind("time\t", 0) == 0) {
        fail(i, "found what looks like the column label row before 'endheader' (expected the header to end with a line 'endheader')");
      }
      const size_t eq = line.find('=');
      if (eq != std::string::npos) {
        readKeyValue(s, i, trim(line.substr(0, eq)), trim(line.substr(eq + 1)));
      } else if (first) {
        s.name = line;
      } else {
        readSimmOrComment(s, i, line);
      }
      first = false;
    }
    failFile("no 'endheader' line found in " + std::to_string(lines_.size()) +
             " lines (expected the header to end with a line 'endheader')");
  }

  void readKeyValue(Storage& s, size_t i, const std::string& key, const std::string& value) {
    const std::string k = lower(key);
    if (k == "nrows") {
      n_rows_text_ = {i, key, value};  // parsed at endheader, once the version is known
    } else if (k == "ncolumns") {
      n_columns_text_ = {i, key, value};
    } else if (k == "indegrees") {
      const std::string v = lower(value);
      if (v == "yes" || v == "true") {
        s.in_degrees = true;
      } else if (v == "no" || v == "false") {
        s.in_degrees = false;
      } else {
        fail(i, "header 'inDegrees': expected yes or no, got '" + value + "'");
      }
    } else if (k == "version") {
      // Written by writeStorage itself; not kept. It decides the dialect
      // (OpenSim: version <= 1 legacy Storage reader, else STOFileAdapter).
      char* endp = nullptr;
      const long v = std::strtol(value.c_str(), &endp, 10);
      if (!value.empty() && *endp == '\0') version_ = v;
    } else if (k == "datatype" && lower(value) != "double") {
      fail(i, "header 'DataType=" + value + "': only tables of numbers (DataType=double) are read, not " + value +
                  " tables");
    } else {
      s.header.emplace_back(key, value);
    }
  }

  // SIMM Motion File Header keys are checked against the data and dropped
  // (the writer produces OpenSim 4 headers); anything else is a comment.
  void readSimmOrComment(Storage& s, size_t i, const std::string& line) {
    if (lower(line).find("simm motion file header") != std::string::npos) {
      in_simm_block_ = true;  // banner dropped: the writer emits OpenSim 4 headers
      return;
    }
    const std::vector<std::string> tok = splitWhitespace(line);
    const std::string k = lower(tok[0]);
    if (!in_simm_block_) {
      s.comments.push_back(line);
    } else if (k == "datacolumns" && tok.size() == 2) {
      simm_columns_ = parseCount(i, tok[0], tok[1]);
    } else if (k == "datarows" && tok.size() == 2) {
      simm_rows_ = parseCount(i, tok[0], tok[1]);
    } else if ((k == "otherdata" && tok.size() == 2) || (k == "range" && tok.size() == 3) || k == "name") {
      // informational
    } else {
      s.comments.push_back(line);
    }
  }

  void readBody(Storage& s, size_t i) {
    while (i < lines_.size() && trim(lines_[i]).empty()) ++i;
    if (i == lines_.size()) failFile("no column label row after 'endheader' (expected 'time' and column labels)");
    const size_t label_line = i;
    std::vector<std::string> labels = splitLabels(lines_[i]);
    if (labels.empty() || lower(labels[0]) != "time") {
      fail(i, "first column label: expected 'time', got '" + (labels.empty() ? std::string() : labels[0]) + "'");
    }
    std::set<std::string> seen;
    std::string duplicates;
    int n_duplicates = 0;
    for (size_t c = 1; c < labels.size(); ++c) {
      if (labels[c].empty()) fail(i, "column " + std::to_string(c + 1) + ": empty column label");
      if (!seen.insert(labels[c]).second && n_duplicates++ < 4) duplicates += (duplicates.empty() ? "'" : ", '") + labels[c] + "'";
    }
    // OpenSim's Storage accepts repeated labels and finds the first column of a
    // name (gait2392's IK file repeats the GRF labels of both feet).
    if (n_duplicates > 0) {
      s.notices.push_back(src_ + ":" + std::to_string(i + 1) + ": " + std::to_string(n_duplicates) + " repeated column label(s) (" + duplicates +
                          (n_duplicates > 4 ? ", ..." : "") + "): the first column of each name is used, as OpenSim's Storage does");
    }
    s.labels.assign(labels.begin() + 1, labels.end());
    const size_t ncol = labels.size();
    const bool table_file = version_ >= 2;  // OpenSim 4 table file: counts are not checked
    for (long declared : {n_columns_, simm_columns_}) {
      if (!table_file && declared >= 0 && static_cast<size_t>(declared) != ncol) {
        fail(label_line, "header declares " + std::to_string(declared) + " columns (including time), label row has " +
                             std::to_string(ncol));
      }
    }

    for (++i; i < lines_.size(); ++i) {
      if (trim(lines_[i]).empty()) continue;
      const std::vector<std::string> cells = splitWhitespace(lines_[i]);
      if (cells.size() != ncol) {
        fail(i, "expected " + std::to_string(ncol) + " values (time + " + std::to_string(ncol - 1) +
                    " columns), got " + std::to_string(cells.size()));
      }
      std::vector<double> row(ncol - 1);
      for (size_t c = 0; c < ncol; ++c) {
        const double v = parseCell(i, c == 0 ? "time" : labels[c], c, cells[c]);
        if (c == 0) {
          if (!s.time.empty() && !(v > s.time.back())) {
            fail(i, "time " + cells[c] + " is not greater than the previous time " + formatDouble(s.time.back()) +
                        " (expected strictly increasing time, no duplicates)");
          }
          s.time.push_back(v);
        } else {
          row[c - 1] = v;
        }
      }
      s.data.push_back(std::move(row));
    }
    if (table_file) {
      noteCountMismatch(s, ncol);
      return;
    }
    for (long declared : {n_rows_, simm_rows_}) {
      if (declared >= 0 && static_cast<size_t>(declared) != s.time.size()) {
        failFile("header declares " + std::to_string(declared) + " rows, file has " + std::to_string(s.time.size()) +
                 " data rows (truncated file?)");
      }
    }
  }

  // OpenSim 4 table file whose nColumns/nRows disagree with the labels/rows:
  // one notice naming the file and both counts of each disagreement.
  void noteCountMismatch(Storage& s, size_t ncol) const {
    std::vector<std::string> parts;
    if (n_columns_ >= 0 && static_cast<size_t>(n_columns_) != ncol) {
      parts.push_back("nColumns=" + std::to_string(n_columns_) + " but the label row has " + std::to_string(ncol) +
                      " columns (including time)");
    }
    if (n_rows_ >= 0 && static_cast<size_t>(n_rows_) != s.time.size()) {
      parts.push_back("nRows=" + std::to_string(n_rows_) + " but the file has " + std::to_string(s.time.size()) +
                      " data rows");
    }
    if (parts.empty()) return;
    std::string msg = src_ + ": header says ";
    for (size_t k = 0; k < parts.size(); ++k) msg += (k ? " and " : "") + parts[k];
    msg += "; using the label row and the data rows, as OpenSim's reader does";
    s.notices.push_back(std::move(msg));
  }

  double parseCell(size_t i, const std::string& label, size_t c, const std::string& cell) const {
    char* endp = nullptr;
    const double v = std::strtod(cell.c_str(), &endp);
    const std::string where = "column " + std::to_string(c + 1) + " ('" + label + "')";
    if (endp == cell.c_str() || *endp != '\0') fail(i, where + ": expected a number, got '" + cell + "'");
    if (!std::isfinite(v)) fail(i, where + ": expected a finite number, got '" + cell + "'");
    return v;
  }

  std::vector<std::string> lines_;
  std::string src_;
  bool in_simm_block_ = false;
  long n_rows_ = -1, n_columns_ = -1, simm_rows_ = -1, simm_columns_ = -1;
  long version_ = 0;  // header `version=`; 0 if absent
  DeclaredCount n_rows_text_, n_columns_text_;
};

// Checks a storage before writing: consistent shape, finite values, increasing time.
void validateForWrite(const Storage& s, const std::string& path) {
  for (size_t r = 0; r < s.data.size() || r < s.time.size(); ++r) {
    if (r >= s.data.size() || r >= s.time.size()) {
      throw WriteError(path + ": storage has " + std::to_string(s.time.size()) + " times but " +
                       std::to_string(s.data.size()) + " data rows");
    }
    if (s.data[r].size() != s.labels.size()) {
      throw WriteError(path + ": row " + std::to_string(r) + " has " + std::to_string(s.data[r].size()) +
                       " values, expected " + std::to_string(s.labels.size()) + " (one per label)");
    }
    if (!std::isfinite(s.time[r])) throw WriteError(path + ": row " + std::to_string(r) + ": non-finite time");
    for (size_t c = 0; c < s.labels.size(); ++c) {
      if (!std::isfinite(s.data[r][c])) {
        throw WriteError(path + ": row " + std::to_string(r) + ", column '" + s.labels[c] + "': non-finite value");
      }
    }
  }
}

std::string csvField(const std::string& f) {
  if (f.find_first_of(",\"\n") == std::string::npos) return f;
  std::string out = "\"";
  for (char c : f) {
    if (c == '"') out += '"';
    out += c;
  }
  return out + "\"";
}

}  // namespace

int Storage::columnIndex(const std::string& label) const {
  for (size_t i = 0; i < labels.size(); ++i) {
    if (labels[i] == label) return static_cast<int>(i);
  }
  return -1;
}

std::vector<double> Storage::column(const std::string& label) const {
  const int c = columnIndex(label);
  if (c < 0) {
    throw ParseError((source_file.empty() ? name : source_file) + ": no column '" + label + "'");
  }
  std::vector<double> out;
  out.reserve(data.size());
  for (const auto& row : data) out.push_back(row[static_cast<size_t>(c)]);
  return out;
}

Storage readStorageString(const std::string& text, const std::string& source_name) {
  return Reader(text, source_name).read();
}

Storage readStorage(const std::string& path) { return readStorageString(readTextFile(path), path); }

void writeStorage(const Storage& s, const std::string& path) {
  validateForWrite(s, path);
  writeFileAtomically(path, [&](std::FILE* f) {
    std::fprintf(f, "%s\n", s.name.empty() ? "Storage" : s.name.c_str());
    std::fprintf(f, "version=1\n");
    std::fprintf(f, "nRows=%zu\n", s.time.size());
    std::fprintf(f, "nColumns=%zu\n", s.labels.size() + 1);
    if (s.in_degrees) std::fprintf(f, "inDegrees=%s\n", *s.in_degrees ? "yes" : "no");
    for (const auto& [k, v] : s.header) std::fprintf(f, "%s=%s\n", k.c_str(), v.c_str());
    for (const auto& c : s.comments) {
      if (c.find('=') == std::string::npos && lower(trim(c)) != "endheader") std::fprintf(f, "%s\n", c.c_str());
    }
    std::fprintf(f, "endheader\ntime");
    for (const auto& l : s.labels) std::fprintf(f, "\t%s", l.c_str());
    std::fprintf(f, "\n");
    for (size_t r = 0; r < s.time.size(); ++r) {
      std::fputs(formatDouble(s.time[r]).c_str(), f);
      for (double v : s.data[r]) std::fprintf(f, "\t%s", formatDouble(v).c_str());
      std::fputc('\n', f);
    }
  });
}

void writeCsv(const Storage& s, const std::string& path) {
  validateForWrite(s, path);
  writeFileAtomically(path, [&](std::FILE* f) {
    std::fprintf(f, "time");
    for (const auto& l : s.labels) std::fprintf(f, ",%s", csvField(l).c_str());
    std::fprintf(f, "\n");
    for (size_t r = 0; r < s.time.size(); ++r) {
      std::fputs(formatDouble(s.time[r]).c_str(), f);
      for (double v : s.data[r]) std::fprintf(f, ",%s", formatDouble(v).c_str());
      std::fputc('\n', f);
    }
  });
}

void convertDegreesToRadians(Storage& s, const std::vector<std::string>& rotational_columns) {
  std::vector<size_t> cols;
  for (const auto& name : rotational_columns) {
    const int c = s.columnIndex(name);
    if (c < 0) {
      throw ParseError((s.source_file.empty() ? s.name : s.source_file) + ": no column '" + name +
                       "' to convert from degrees to radians");
    }
    cols.push_back(static_cast<size_t>(c));
  }
  for (auto& row : s.data) {
    for (size_t c : cols) row[c] *= kPi / 180.0;
  }
  s.in_degrees = false;
  // Drop header comments such as "Angles are in degrees." that no longer hold.
  s.comments.erase(std::remove_if(s.comments.begin(), s.comments.end(),
                                  [](const std::string& c) { return lower(c).find("degree") != std::string::npos; }),
                   s.comments.end());
}

bool convertToRadiansIfInDegrees(Storage& s, const std::vector<std::string>& rotational_columns,
                                 std::optional<bool> in_degrees_override) {
  const std::optional<bool> degrees = in_degrees_override ? in_degrees_override : s.in_degrees;
  if (!degrees) {
    throw ParseError((s.source_file.empty() ? s.name : s.source_file) +
                     ": the header has no inDegrees flag (expected inDegrees=yes|no in the header, or the caller to "
                     "say whether the angles are in degrees)");
  }
  if (!*degrees) {
    s.in_degrees = false;
    return false;
  }
  std::vector<std::string> present;
  for (const auto& c : rotational_columns) {
    if (s.columnIndex(c) >= 0) present.push_back(c);
  }
  convertDegreesToRadians(s, present);
  return !present.empty();
}

}  // namespace sinew::models
