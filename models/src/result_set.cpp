// Result sets written all or nothing (result_set.hpp).
#include <sinew/models/errors.hpp>
#include <sinew/models/output_lock.hpp>
#include <sinew/models/result_set.hpp>

#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>

namespace sinew::models {

namespace fs = std::filesystem;

namespace {

constexpr const char* kStagePrefix = ".sinew-tmp-";
constexpr const char* kAsidePrefix = ".sinew-old-";

std::string pidText() { return std::to_string(static_cast<long>(::getpid())); }

// Staging and set-aside folders left in `dir` by runs that were killed.
void removeStaleStages(const fs::path& dir) {
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    const std::string n = e.path().filename().string();
    for (const char* prefix : {kStagePrefix, kAsidePrefix}) {
      if (n.rfind(prefix, 0) != 0) continue;
      char* end = nullptr;
      const long pid = std::strtol(n.c_str() + std::strlen(prefix), &end, 10);
      if (end && *end == '\0' && pid != ::getpid() && !processRunning(pid)) fs::remove_all(e.path(), ec);
    }
  }
}

void renameOrThrow(const fs::path& from, const fs::path& to, const std::string& what) {
  if (std::rename(from.c_str(), to.c_str()) != 0)
    throw WriteError(to.string() + ": cannot " + what + " (" + std::strerror(errno) + ")");
}

}  // namespace

StagedFiles::StagedFiles(std::string dir) : dir_(dir.empty() ? std::string(".") : std::move(dir)) {
  std::error_code ec;
  if (!fs::exists(fs::symlink_status(dir_, ec))) {
    fs::create_directories(dir_, ec);
    if (ec) throw WriteError(dir_ + ": cannot create the output directory (" + ec.message() + ")");
    created_dir_ = true;
  } else if (!fs::is_directory(dir_, ec)) {
    throw WriteError(dir_ + ": exists and is not a directory; expected an output directory");
  }
  removeStaleStages(dir_);
  stage_ = (fs::path(dir_) / (kStagePrefix + pidText())).string();
  fs::remove_all(stage_, ec);
  fs::create_directory(stage_, ec);
  if (ec) {
    if (created_dir_) fs::remove(dir_, ec);
    throw WriteError(dir_ + ": cannot write into the output directory (" + ec.message() + ")");
  }
}

StagedFiles::~StagedFiles() {
  std::error_code ec;
  fs::remove_all(stage_, ec);
  // A first run that failed leaves no empty folder behind (only if nothing else
  // was put there meanwhile: remove() refuses a non-empty directory).
  if (!committed_ && created_dir_) fs::remove(dir_, ec);
}

std::string StagedFiles::path(const std::string& name) {
  if (name.empty() || name.find('/') != std::string::npos || name[0] == '.')
    throw WriteError(dir_ + ": '" + name + "' is not a plain result file name");
  names_.push_back(name);
  return (fs::path(stage_) / name).string();
}

std::string StagedFiles::staged(const std::string& name) const {
  for (const auto& n : names_)
    if (n == name) return (fs::path(stage_) / name).string();
  throw WriteError(dir_ + ": '" + name + "' is not a staged file of this result set");
}

void StagedFiles::addText(const std::string& name, const std::string& text) {
  const std::string p = path(name);
  std::ofstream out(p, std::ios::binary);
  out << text;
  out.close();  // buffered bytes are written here: check after closing (disk full)
  if (!out) throw WriteError(p + ": write failed (disk full?)");
}

std::vector<std::string> StagedFiles::commit() {
  const fs::path dir(dir_), stage(stage_), aside = dir / (kAsidePrefix + pidText());
  std::vector<std::string> moved_aside, moved_in;
  std::error_code ec;
  try {
    for (const auto& n : names_)
      if (!fs::exists(stage / n, ec)) throw WriteError((stage / n).string() + ": staged file was not written");
    for (const auto& n : names_) {
      if (fs::exists(fs::symlink_status(dir / n, ec))) {
        if (moved_aside.empty()) {
          fs::create_directory(aside, ec);
          if (ec) throw WriteError(aside.string() + ": cannot create (" + ec.message() + ")");
        }
        renameOrThrow(dir / n, aside / n, "move the previous file aside");
        moved_aside.push_back(n);
      }
      renameOrThrow(stage / n, dir / n, "move the new file into place");
      moved_in.push_back(n);
    }
  } catch (const WriteError& e) {
    for (const auto& n : moved_in) fs::remove_all(dir / n, ec);
    for (const auto& n : moved_aside) std::rename((aside / n).c_str(), (dir / n).c_str());
    fs::remove_all(aside, ec);
    throw WriteError(std::string(e.what()) + "; the previous results in " + dir_ + " are kept");
  }
  fs::remove_all(aside, ec);
  fs::remove_all(stage, ec);
  committed_ = true;
  return names_;
}

}  // namespace sinew::models
