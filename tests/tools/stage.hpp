// A fresh temporary folder for a run-tool test; files copied (or written) into it
// under the names a setup file expects. Removed when the Stage goes.
#pragma once

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

namespace sinew::tools::test {

struct Stage {
  std::filesystem::path dir;
  /// <tmp>/sinew-<tag>-<pid>, empty.
  explicit Stage(const std::string& tag)
      : dir(std::filesystem::temp_directory_path() / ("sinew-" + tag + "-" + std::to_string(::getpid()))) {
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
  }
  ~Stage() {
    std::error_code ec;
    std::filesystem::remove_all(dir, ec);
  }
  Stage(const Stage&) = delete;
  Stage& operator=(const Stage&) = delete;
  /// Copies SINEW_DATA_DIR/`from` to dir/`to` (subfolders created); returns its path.
  std::string put(const std::string& from, const std::string& to) const {
    const std::filesystem::path p = dir / to;
    std::filesystem::create_directories(p.parent_path());
    std::filesystem::copy_file(std::string(SINEW_DATA_DIR) + "/" + from, p,
                               std::filesystem::copy_options::overwrite_existing);
    return p.string();
  }
  /// Writes `text` as dir/`to` (subfolders created); returns its path.
  std::string write(const std::string& to, const std::string& text) const {
    const std::filesystem::path p = dir / to;
    std::filesystem::create_directories(p.parent_path());
    std::ofstream(p) << text;
    return p.string();
  }
};

}  // namespace sinew::tools::test
