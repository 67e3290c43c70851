// `sinew model FILE.osim [--actuators FILE.xml] [--json]`: reads an OpenSim
// model and prints what was read: bodies, joints, coordinates, muscles, wrap
// objects, actuators, markers and warnings (human summary or JSON).
#include <CLI/CLI.hpp>

#include <cmath>
#include <cstdio>
#include <string>

#include "cli_common.hpp"
#include "command.hpp"
#include "sinew/models/model.hpp"
#include "sinew/models/model_json.hpp"

namespace {

namespace sm = sinew::models;

constexpr double kRadToDeg = 180.0 / 3.14159265358979323846;

std::string vec(const sm::Vec3& v) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "(%.6g, %.6g, %.6g)", v[0], v[1], v[2]);
  return buf;
}

std::string limit(double v, double scale) {
  if (v <= -sm::kUnbounded) return "-inf";
  if (v >= sm::kUnbounded) return "inf";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v * scale);
  return buf;
}

void printSummary(const sm::Model& m) {
  const auto coords = m.coordinates();
  std::printf("model '%s' from %s (OpenSim format version %d)\n", m.name.c_str(), m.source_file.c_str(),
              m.format_version);
  std::printf("%zu bodies, %zu joints, %zu coordinates, %zu muscles, %zu wrap objects, %zu actuators, %zu markers\n",
              m.bodies.size(), m.joints.size(), coords.size(), m.muscles.size(), m.wrap_objects.size(),
              m.actuators.size(), m.markers.size());
  std::printf("gravity %s m/s^2 (in ground '%s')\n", vec(m.gravity).c_str(), m.ground_name.c_str());

  std::printf("\nbodies:\n");
  for (const auto& b : m.bodies) {
    std::printf("  %-22s mass %-10.7g kg  com %s m  inertia [%g %g %g %g %g %g] kg m^2\n", b.name.c_str(), b.mass,
                vec(b.com).c_str(), b.inertia[0], b.inertia[1], b.inertia[2], b.inertia[3], b.inertia[4],
                b.inertia[5]);
  }

  std::printf("\njoints (parent before child):\n");
  for (const auto& j : m.joints) {
    std::printf("  %-12s %-6s (%s) %s -> %s, parent offset %s\n", j.name.c_str(), sm::jointTypeName(j.type),
                j.source_type.c_str(), j.parent_frame.body.c_str(), j.child_frame.body.c_str(),
                vec(j.parent_frame.translation).c_str());
    if (j.coordinate) {
      const sm::Coordinate& c = *j.coordinate;
      const double s = c.rotational ? kRadToDeg : 1.0;
      std::printf("               axis %s, coordinate %s, range [%s, %s] %s, default %g%s%s\n", vec(j.axis).c_str(),
                  c.name.c_str(), limit(c.range_min, s).c_str(), limit(c.range_max, s).c_str(),
                  c.rotational ? "deg" : "m", c.default_value * s, c.clamped ? ", clamped" : "",
                  c.locked ? ", locked" : "");
    }
    for (const sm::Coordinate& c : j.coordinates) {
      const double s = c.rotational ? kRadToDeg : 1.0;
      std::string slots;
      static const char* kSlot[6] = {"rotation1", "rotation2", "rotation3", "translation1", "translation2", "translation3"};
      for (int k = 0; k < 6; ++k) {
        const sm::TransformAxis& ax = j.spatial[size_t(k)];
        if (ax.coordinate != c.name) continue;
        slots += (slots.empty() ? "" : ", ") + std::string(kSlot[k]) + " " + vec(ax.axis) +
                 (ax.function ? " " + ax.function->typeName() : "");
      }
      std::printf("               coordinate %s (%s), range [%s, %s] %s, default %g%s%s; %s\n", c.name.c_str(),
                  c.rotational ? "rotational" : "translational", limit(c.range_min, s).c_str(),
                  limit(c.range_max, s).c_str(), c.rotational ? "deg" : "m", c.default_value * s,
                  c.clamped ? ", clamped" : "", c.locked ? ", locked" : "", slots.c_str());
    }
  }

  std::printf("\nmuscles:\n");
  for (const auto& mu : m.muscles) {
    const sm::MuscleParams& p = mu.params;
    std::string wraps;
    for (const auto& w : mu.wraps) {
      wraps += (wraps.empty() ? "" : ", ") + w.wrap_object;
      if (w.range[0] != -1 || w.range[1] != -1) {
        wraps += " [" + std::to_string(w.range[0]) + ".." + std::to_string(w.range[1]) + "]";
      }
    }
    std::printf("  %-10s %s F0 %g N, l0 %g m, lts %g m, pennation %.4g deg, %zu path points, wraps: %s\n",
                mu.name.c_str(), sm::muscleTypeName(mu.type), p.max_isometric_force, p.optimal_fiber_length,
                p.tendon_slack_length, p.pennation_angle_at_optimal * kRadToDeg, mu.path.size(),
                wraps.empty() ? "none" : wraps.c_str());
  }

  std::printf("\nwrap objects:\n");
  for (const auto& w : m.wrap_objects) {
    char size[96];
    switch (w.shape) {
      case sm::WrapShape::Cylinder: std::snprintf(size, sizeof size, "radius %g m, length %g m", w.radius, w.length); break;
      case sm::WrapShape::Sphere: std::snprintf(size, sizeof size, "radius %g m", w.radius); break;
      case sm::WrapShape::Ellipsoid: std::snprintf(size, sizeof size, "radii %s m", vec(w.dimensions).c_str()); break;
      case sm::WrapShape::Torus:
        std::snprintf(size, sizeof size, "inner radius %g m, outer radius %g m", w.inner_radius, w.outer_radius);
        break;
    }
    std::printf("  %-12s %-13s on %-10s %s, quadrant %s%s\n", w.name.c_str(), sm::wrapShapeName(w.shape),
                w.body.c_str(), size, w.quadrant.c_str(), w.active ? "" : " (inactive)");
  }

  std::printf("\nactuators:%s\n", m.actuators.empty() ? " none" : "");
  for (const auto& a : m.actuators) {
    std::printf("  %-24s CoordinateActuator on %s, optimal force %g, controls [%s, %s]\n", a.name.c_str(),
                a.coordinate.c_str(), a.optimal_force, limit(a.min_control, 1).c_str(), limit(a.max_control, 1).c_str());
  }
  std::printf("\nmarkers:%s\n", m.markers.empty() ? " none" : "");
  for (const auto& mk : m.markers) {
    std::printf("  %-22s on %-20s at %s m\n", mk.name.c_str(), mk.body.c_str(), vec(mk.location).c_str());
  }
  std::printf("\nwarnings:%s\n", m.warnings.empty() ? " none" : "");
  for (const auto& w : m.warnings) std::printf("  %s\n", w.c_str());
}

int run(int argc, char** argv) {
  CLI::App app("Read an OpenSim .osim model and print what was read.", argv[0]);
  std::string file;
  std::string actuator_file;
  bool json = false;
  app.add_option("file,--model", file, "OpenSim model (.osim), format versions 10901 ... 40000; positional or --model")->required();
  app.add_option("--actuators", actuator_file, "separate actuator file (e.g. arm26_Reserve_Actuators.xml) to add");
  app.add_flag("--json", json, "print JSON (bodies, joints, coordinates, muscles, wrap_objects, ...)");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return sinew::app::parseFailure(app, e);
  }
  sm::Model model = sm::readOsim(file);
  if (!actuator_file.empty()) {
    for (auto& a : sm::readActuators(actuator_file, model)) model.actuators.push_back(std::move(a));
  }
  if (json) {
    std::printf("%s\n", sm::toJson(model).dump(2).c_str());
  } else {
    printSummary(model);
  }
  return 0;
}

const bool registered = sinew::app::registerCommand({"model", "print the bodies, joints, muscles and wrap objects read from an .osim file", &run});

}  // namespace
