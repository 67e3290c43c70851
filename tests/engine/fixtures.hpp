// Tiny in-code models for engine tests (no files): a two-link arm with skewed
// joint axes and offset frames, three straight muscles, optional obstacles.
#pragma once

#include <sinew/models/model.hpp>

#include <cmath>

namespace sinew::engine::testing {

inline models::Vec3 unit(double x, double y, double z) {
  const double n = std::sqrt(x * x + y * y + z * z);
  return {x / n, y / n, z / n};
}

inline models::Model twoLinkArm() {
  models::Model m;
  m.name = "two_link";
  m.source_file = "<two_link fixture>";
  m.gravity = {0, -9.80665, 0};
  models::Body upper{"upper", 2.0, {0.01, -0.2, 0.02}, {0.021, 0.004, 0.019, 0.001, -0.0005, 0.0003}};
  models::Body lower{"lower", 1.5, {-0.01, -0.18, 0.0}, {0.015, 0.002, 0.016, -0.0004, 0.0002, 0.0006}};
  m.bodies = {upper, lower};

  models::Joint shoulder;
  shoulder.name = "shoulder";
  shoulder.type = models::JointType::Pin;
  shoulder.parent_frame = {"ground_offset", "ground", {0.1, 0.8, -0.05}, {0.1, -0.2, 0.3}};
  shoulder.child_frame = {"upper_offset", "upper", {0.0, 0.02, 0.01}, {0.05, 0.1, -0.2}};
  shoulder.axis = unit(-0.06, 0.02, 1.0);
  models::Coordinate qs;
  qs.name = "q_shoulder";
  qs.default_value = 0.1;
  shoulder.coordinate = qs;

  models::Joint elbow;
  elbow.name = "elbow";
  elbow.type = models::JointType::Pin;
  elbow.parent_frame = {"upper_offset", "upper", {0.006, -0.29, -0.012}, {0, 0, 0}};
  elbow.child_frame = {"lower_offset", "lower", {0, 0, 0}, {0.0, 0.0, 0.1}};
  elbow.axis = unit(0.05, 0.04, 1.0);
  models::Coordinate qe;
  qe.name = "q_elbow";
  qe.default_value = 0.5;
  elbow.coordinate = qe;
  m.joints = {shoulder, elbow};

  struct Point {
    std::string name, body;
    models::Vec3 location;
  };
  auto muscle = [](const std::string& name, const std::vector<Point>& fixed) {
    std::vector<models::PathPoint> pts;
    for (const Point& f : fixed) {
      models::PathPoint p;
      p.name = f.name;
      p.body = f.body;
      p.location = f.location;
      pts.push_back(p);
    }
    models::Muscle mu;
    mu.name = name;
    mu.params.max_isometric_force = 500;
    mu.params.optimal_fiber_length = 0.1;
    mu.params.tendon_slack_length = 0.2;
    mu.path = std::move(pts);
    return mu;
  };
  // Biarticular flexor, monoarticular extensor (two via points), elbow-only flexor.
  m.muscles.push_back(muscle("biart", {{"o", "ground", {0.12, 0.82, 0.0}},
                                       {"v", "upper", {0.03, -0.15, 0.0}},
                                       {"i", "lower", {0.02, -0.05, 0.01}}}));
  m.muscles.push_back(muscle("ext", {{"o", "upper", {-0.02, -0.1, 0.0}},
                                     {"v1", "upper", {-0.03, -0.2, 0.0}},
                                     {"v2", "upper", {-0.02, -0.28, 0.0}},
                                     {"i", "lower", {-0.02, 0.02, 0.0}}}));
  m.muscles.push_back(muscle("flex", {{"o", "upper", {0.01, -0.17, 0.0}},
                                      {"i", "lower", {0.0, -0.03, 0.0}}}));
  return m;
}

}  // namespace sinew::engine::testing
