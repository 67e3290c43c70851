// A set of result files written all or nothing (issue 24). Every command that
// writes more than one file into an output folder (`sinew id`, `simulate`,
// `batch`'s summary and report, `run-tool`) stages the files in a temporary
// folder inside the output folder and then moves them in together: after a
// failure (disk full, a file blocked by a directory, an exception while
// filling) the folder holds the previous files, untouched, and nothing
// temporary is left.
#pragma once

#include <string>
#include <vector>

namespace sinew::models {

class StagedFiles {
 public:
  /// Creates `dir` if needed (remembered, so that a failed first run removes it
  /// again) and the staging folder `<dir>/.sinew-tmp-<pid>`. Staging folders of
  /// earlier runs whose process is gone (killed) are removed. Throws WriteError.
  explicit StagedFiles(std::string dir);
  /// Removes the staging folder when commit() was not reached or failed.
  ~StagedFiles();
  StagedFiles(const StagedFiles&) = delete;
  StagedFiles& operator=(const StagedFiles&) = delete;

  /// Where to write the file `name` (a plain file name, no '/'); the name joins
  /// the set. Write it completely (and check the stream) before commit().
  std::string path(const std::string& name);
  /// Writes `text` as the file `name` of the set (WriteError when the write fails).
  void addText(const std::string& name, const std::string& text);
  /// Where the staged file `name` (added before) is until commit(), e.g. to read
  /// it back for another file of the set. Throws WriteError for an unknown name.
  std::string staged(const std::string& name) const;

  /// Moves every staged file onto `<dir>/<name>`. A file or folder of that name
  /// already there is first moved aside, and put back if a later move fails, so
  /// the set lands whole or not at all. Other entries of `dir` are left alone.
  /// Returns the names, in the order they were added. Throws WriteError.
  std::vector<std::string> commit();

  const std::string& dir() const { return dir_; }

 private:
  std::string dir_, stage_;
  std::vector<std::string> names_;
  bool created_dir_ = false, committed_ = false;
};

}  // namespace sinew::models
