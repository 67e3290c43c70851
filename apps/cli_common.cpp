// Small helpers shared by several `sinew` subcommands (see cli_common.hpp).
#include "cli_common.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <stdexcept>
#include <vector>

namespace sinew::app {

std::optional<double> parseLowpass(const std::string& s) {
  if (s == "none" || s == "off") return std::nullopt;
  try {
    size_t pos = 0;
    const double v = std::stod(s, &pos);
    if (pos == s.size() && v > 0 && std::isfinite(v)) return v;
  } catch (const std::exception&) {
  }
  throw UsageError("--lowpass: expected a cutoff in Hz (> 0) or 'none', got '" + s + "'");
}

std::string checkOutputPath(const std::string& path) {
  if (path.find_first_not_of(" \t") == std::string::npos)
    return "expected a non-empty output path (an empty one would write into the current directory)";
  return "";
}

namespace {

// Levenshtein distance (insertions, deletions, substitutions), O(|a|·|b|).
size_t editDistance(const std::string& a, const std::string& b) {
  std::vector<size_t> prev(b.size() + 1), cur(b.size() + 1);
  for (size_t j = 0; j <= b.size(); ++j) prev[j] = j;
  for (size_t i = 1; i <= a.size(); ++i) {
    cur[0] = i;
    for (size_t j = 1; j <= b.size(); ++j)
      cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, prev[j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1)});
    std::swap(prev, cur);
  }
  return prev[b.size()];
}

}  // namespace

std::string suggestOption(const CLI::App& app, const std::string& word) {
  std::string w = word.substr(0, word.find('='));
  while (!w.empty() && w.front() == '-') w.erase(0, 1);
  if (w.empty()) return "";
  std::string best;
  size_t best_d = 3;
  for (const CLI::Option* o : app.get_options()) {
    for (const std::string& n : o->get_lnames()) {
      const size_t d = editDistance(w, n);
      const size_t limit = n.size() <= 4 ? 1 : 2;
      if (d <= limit && d < best_d) {
        best_d = d;
        best = "--" + n;
      }
    }
  }
  return best;
}

int parseFailure(const CLI::App& app, const CLI::ParseError& e) {
  if (e.get_exit_code() == 0) return app.exit(e);  // --help: CLI11 prints the help
  const std::string what = e.what();
  std::string hint;
  std::istringstream words(what);
  for (std::string w; words >> w && hint.empty();) {
    if (w.size() > 1 && w[0] == '-') {
      while (!w.empty() && (w.back() == ',' || w.back() == '.' || w.back() == ':')) w.pop_back();
      const std::string s = suggestOption(app, w);
      if (!s.empty() && s != w) hint = "; did you mean `" + s + "`?";
    }
  }
  std::fprintf(stderr, "%s: error: %s%s (see '%s --help')\n", app.get_name().c_str(), what.c_str(), hint.c_str(),
               app.get_name().c_str());
  return kExitUsage;
}

}  // namespace sinew::app
