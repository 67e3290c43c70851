// Smoke check of `sinew bench wrapping --quick --json`: runs the command given on
// the command line, requires exit status 0, parses stdout as JSON and checks the
// documented keys (docs/benchmarks.md) and that the figures are sane.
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
    std::cerr << "bench_json_check: FAILED: " << what << "\n";
    ++failures;
  }
}

bool finiteNumber(const nlohmann::json& j, const char* key) {
  return j.contains(key) && j[key].is_number() && std::isfinite(j[key].get<double>());
}

void checkRun(const nlohmann::json& r, const std::string& where) {
  for (const char* key : {"n", "steps", "us_per_solve", "us_per_obstacle", "us_per_obstacle_per_iteration",
                          "real_time_factor", "max_path_error", "mean_path_error", "max_path_error_2",
                          "mean_iterations", "failed_steps", "contact_events"})
    check(finiteNumber(r, key), where + "." + key + " is a finite number");
  if (finiteNumber(r, "us_per_solve")) check(r["us_per_solve"].get<double>() > 0, where + ".us_per_solve > 0");
  if (finiteNumber(r, "failed_steps")) check(r["failed_steps"].get<int>() == 0, where + ": no failed solve");
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::cerr << "usage: bench_json_check <command> [args...]\n";
    return 2;
  }
  std::string cmd;
  for (int i = 1; i < argc; ++i) cmd += std::string(i > 1 ? " '" : "'") + argv[i] + "'";
  FILE* p = popen(cmd.c_str(), "r");
  if (!p) {
    std::cerr << "bench_json_check: cannot run " << cmd << "\n";
    return 1;
  }
  std::string out;
  char buf[4096];
  for (std::size_t n; (n = std::fread(buf, 1, sizeof buf, p)) > 0;) out.append(buf, n);
  const int status = pclose(p);
  check(status != -1 && WIFEXITED(status) && WEXITSTATUS(status) == 0, "command exits 0: " + cmd);

  nlohmann::json j;
  try {
    j = nlohmann::json::parse(out);
  } catch (const std::exception& e) {
    std::cerr << "bench_json_check: stdout is not JSON (" << e.what() << "):\n" << out.substr(0, 2000) << "\n";
    return 1;
  }
  check(j.value("suite", "") == "wrapping", "suite == wrapping");
  for (const char* section : {"accuracy_6_1", "speed_6_3", "weaving", "cablepath", "targets"})
    check(j.contains(section), std::string("section ") + section);
  if (failures) return 1;

  const auto& acc = j["accuracy_6_1"];
  checkRun(acc["two_iterations"], "accuracy_6_1.two_iterations");
  checkRun(acc["one_iteration"], "accuracy_6_1.one_iteration");
  check(acc["two_iterations"]["max_path_error"].get<double>() <= acc["one_iteration"]["max_path_error"].get<double>(),
        "two Newton iterations per step are at least as accurate as one");
  check(acc["two_iterations"]["mean_iterations"].get<double>() == 2.0, "exactly 2 iterations per step");

  for (const char* section : {"speed_6_3", "weaving"}) {
    check(j[section]["rows"].is_array() && !j[section]["rows"].empty(), std::string(section) + ".rows not empty");
    for (const auto& r : j[section]["rows"]) checkRun(r, section);
  }
  for (const auto& r : j["weaving"]["rows"]) {
    check(finiteNumber(r, "max_length_error"), "weaving.max_length_error");
    // One warm-started Newton step per 1 ms keeps the length at the exact unrolled
    // value far below a micrometre.
    if (finiteNumber(r, "max_length_error"))
      check(r["max_length_error"].get<double>() < 1e-6, "weaving length matches the unrolled oracle (< 1e-6 m)");
  }
  check(j["cablepath"]["rows"].is_array() && !j["cablepath"]["rows"].empty(), "cablepath.rows not empty");
  for (const auto& r : j["cablepath"]["rows"]) {
    for (const char* key : {"cablepath_us_per_solve", "sinew_us_per_solve", "speedup", "max_length_difference",
                            "cablepath_max_length_error", "sinew_max_length_error", "cablepath_length_error_t0",
                            "sinew_length_error_t0"})
      check(finiteNumber(r, key), std::string("cablepath.") + key);
    if (finiteNumber(r, "sinew_length_error_t0"))
      check(r["sinew_length_error_t0"].get<double>() < 1e-9, "sinew matches the planar oracle at t = 0");
    if (finiteNumber(r, "max_length_difference"))
      check(r["max_length_difference"].get<double>() < 1e-2, "CablePath and sinew agree on the length (< 1 cm)");
  }
  if (failures) {
    std::cerr << out.substr(0, 4000) << "\n";
    return 1;
  }
  std::cout << "bench_json_check: OK (" << out.size() << " bytes of JSON)\n";
  return 0;
}
