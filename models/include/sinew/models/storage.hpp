// OpenSim Storage files (.sto / .mot): a header, `endheader`, a label row
// beginning with `time`, then numeric rows.
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace sinew::models {

struct Storage {
  std::string name;                  // first header line (e.g. "Coordinates")
  std::vector<std::string> labels;   // column labels excluding "time"
  std::vector<double> time;          // [s], strictly increasing
  std::vector<std::vector<double>> data;  // data[row][col], col indexes `labels`
  std::optional<bool> in_degrees;    // from the header, if it says so
  std::vector<std::pair<std::string, std::string>> header;  // other key=value lines, in order
  std::vector<std::string> comments;  // free-text header lines (not key=value, not SIMM block keys)
  std::string source_file;           // where it was read from (for error messages); may be empty
  // Things the reader tolerated that the user should hear about, each naming
  // the file (e.g. an OpenSim 4 table whose nColumns/nRows disagree with the
  // data). Callers print them; readMotion() passes them on in Motion::notice.
  std::vector<std::string> notices;

  int columnIndex(const std::string& label) const;  // -1 if absent
  std::vector<double> column(const std::string& label) const;  // throws if absent
  size_t rows() const { return time.size(); }
};

// Reads either header dialect (SIMM-style nRows/nColumns/datacolumns/range, or
// version=1 with inDegrees), and OpenSim 4 table files (version=3,
// DataType=double, OpenSimVersion=..., state-path labels such as
// /jointset/<joint>/<coord>/value). Throws ParseError naming file and line
// (ragged row, non-numeric or non-finite cell, non-increasing time, ...). For
// version >= 2 files nRows/nColumns are not checked (as OpenSim's
// STOFileAdapter); a disagreement adds one entry to `notices`. For older files
// it is an error.
Storage readStorage(const std::string& path);
Storage readStorageString(const std::string& text, const std::string& source_name);

// Writes OpenSim 4 style (version=1, nRows, nColumns, inDegrees, endheader),
// atomically (temp file then rename). Values written with 17 significant digits.
void writeStorage(const Storage& s, const std::string& path);
void writeCsv(const Storage& s, const std::string& path);

// Multiplies the named columns by pi/180 and sets in_degrees = false. Whether a
// file is in degrees is the caller's decision (`in_degrees` as read, or an
// override: the opensim-core test motion has no flag but is in degrees).
// Throws ParseError naming the storage if a column is absent.
void convertDegreesToRadians(Storage& s, const std::vector<std::string>& rotational_columns);

// Honours the degrees flag: angles are in degrees if `in_degrees_override` says
// so, else if the header says so. Neither (the opensim-core test motion) →
// ParseError asking the caller to decide. Converts those of
// `rotational_columns` that the storage has (absent ones are skipped), sets
// in_degrees = false, and returns whether anything was converted.
bool convertToRadiansIfInDegrees(Storage& s, const std::vector<std::string>& rotational_columns,
                                 std::optional<bool> in_degrees_override = std::nullopt);

}  // namespace sinew::models
