// `sinew wrap scene.json [--json]`: solve one NGV wrapping scene and print the result.
#include <cstdio>
#include <cstring>
#include <string>

#include "command.hpp"
#include <sinew/forward/wrap_scene.hpp>

namespace {

void usage() {
  std::printf(
      "usage: sinew wrap <scene.json> [--json]\n\n"
      "Solves the shortest path from origin to insertion over the scene's obstacles\n"
      "(NGV method, Scholz et al. 2015) and prints status, iterations, path error,\n"
      "length [m], rate of length change [m/s] and per-obstacle contacts.\n"
      "  --json   machine-readable output\n");
}

int run(int argc, char** argv) {
  std::string file;
  bool json = false;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--json")) {
      json = true;
    } else if (!std::strcmp(argv[i], "--help") || !std::strcmp(argv[i], "-h")) {
      usage();
      return 0;
    } else if (file.empty() && argv[i][0] != '-') {
      file = argv[i];
    } else {
      std::fprintf(stderr, "sinew wrap: error: unexpected argument '%s'\n", argv[i]);
      usage();
      return 2;
    }
  }
  if (file.empty()) {
    usage();
    return 2;
  }
  const sinew::wrapping::PathProblem pb = sinew::forward::readWrapSceneFile(file);
  sinew::wrapping::WarmStart warm;
  const sinew::wrapping::PathSolution s = sinew::wrapping::solvePath(pb, warm, {});
  if (json) {
    nlohmann::json j = sinew::forward::wrapResultToJson(s);
    // Which rule chose the wrap sides of the cold start (docs/wrapping_surfaces.md).
    j["cold_start_rule"] = sinew::wrapping::toString(s.cold_start_rule);
    for (std::size_t i = 0; i < s.obstacles.size(); ++i)
      j["obstacles"][i]["cold_start_rule"] = sinew::wrapping::toString(s.obstacles[i].cold_start_rule);
    std::printf("%s\n", j.dump(2).c_str());
  } else {
    std::printf("status      %s\niterations  %d\npath_error  %.3e\nlength      %.12g m\nlength_dot  %.12g m/s\n",
                sinew::wrapping::toString(s.status), s.iterations, s.path_error, s.length, s.length_dot);
    if (s.cold_start_rule == sinew::wrapping::ColdStartRule::NearestPerpendicular)
      std::printf("cold_start  %s\n", sinew::wrapping::toString(s.cold_start_rule));
    if (!s.message.empty()) std::printf("message     %s\n", s.message.c_str());
    for (std::size_t i = 0; i < s.obstacles.size(); ++i) {
      const auto& o = s.obstacles[i];
      std::printf("obstacle %zu (%s): ", i, pb.obstacles[i].name.c_str());
      if (!o.in_contact) {
        std::printf("no contact\n");
        continue;
      }
      std::printf("geodesic %.9g m, P = [%.9g, %.9g, %.9g], Q = [%.9g, %.9g, %.9g]\n", o.geodesic_length, o.P_G.x(),
                  o.P_G.y(), o.P_G.z(), o.Q_G.x(), o.Q_G.y(), o.Q_G.z());
    }
  }
  return s.status == sinew::wrapping::SolveStatus::Failed ? 3 : 0;
}

const bool registered = sinew::app::registerCommand({"wrap", "solve one wrapping scene (JSON in, text/JSON out)", &run});

}  // namespace
