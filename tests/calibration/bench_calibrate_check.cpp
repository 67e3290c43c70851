// Smoke check of `sinew bench calibrate --quick --json`: runs the command given on
// the command line, requires exit status 0, parses stdout as JSON and checks the
// documented keys (bench/src/bench_calibrate.cpp) and that the figures are sane.
#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <iostream>
#include <string>
#include <sys/wait.h>

namespace {

int failures = 0;

void check(bool ok, const std::string& what) {
  if (!ok) {
    std::cerr << "bench_calibrate_check: FAILED: " << what << "\n";
    ++failures;
  }
}

bool positive(const nlohmann::json& j, const char* key) {
  return j.contains(key) && j[key].is_number() && std::isfinite(j[key].get<double>()) && j[key].get<double>() > 0;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::cerr << "usage: bench_calibrate_check <command> [args...]\n";
    return 2;
  }
  std::string cmd;
  for (int i = 1; i < argc; ++i) cmd += std::string(i > 1 ? " " : "") + "'" + argv[i] + "'";
  FILE* p = popen(cmd.c_str(), "r");
  if (!p) return 2;
  std::string out;
  char buf[4096];
  for (size_t n; (n = fread(buf, 1, sizeof buf, p)) > 0;) out.append(buf, n);
  const int status = pclose(p);
  check(WIFEXITED(status) && WEXITSTATUS(status) == 0, "exit status 0");
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(out);
  } catch (const std::exception& e) {
    std::cerr << "bench_calibrate_check: stdout is not JSON: " << e.what() << "\n" << out << "\n";
    return 1;
  }
  check(j.value("suite", "") == "calibrate", "suite == calibrate");
  check(j.contains("muscles") && j["muscles"].is_array() && j["muscles"].size() == 12, "12 muscle rows (6 x 2 structures)");
  for (const auto& r : j["muscles"]) {
    const std::string w = r.value("muscle", "?") + "/" + r.value("structure", "?");
    for (const char* k : {"dim", "residuals", "residual_us", "jacobian_analytic_us", "jacobian_numeric_us",
                          "ratio_numeric_over_analytic", "iteration_analytic_ms", "iteration_numeric_ms"})
      check(positive(r, k), w + "." + k + " > 0");
    check(r.contains("jacobian_swept_us"), w + ".jacobian_swept_us present");
  }
  const auto& wm = j["whole_model"];
  check(wm.is_object() && positive(wm, "wall_s") && wm.contains("muscles") && wm["muscles"].size() == 6,
        "whole_model with 6 muscles and a wall time");
  check(wm.is_object() && wm.contains("validation_median_mm") && std::isfinite(wm["validation_median_mm"].get<double>()),
        "whole_model.validation_median_mm finite");
  if (failures) std::cerr << out << "\n";
  return failures ? 1 : 0;
}
