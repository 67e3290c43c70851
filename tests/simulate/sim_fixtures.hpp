// Inline wrapping-pendulum scenes for the simulate tests.
#pragma once

#include <sinew/forward/simulate.hpp>

#include <sinew/forward/wrap_scene.hpp>

#include <cstdio>
#include <string>

namespace sinew::test {

inline forward::SimSceneSpec sceneFrom(const std::string& text) {
  return forward::parseSimScene(nlohmann::json::parse(text), "inline.json", &forward::makeWrapShape);
}

inline std::string num(double x) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.17g", x);
  return buf;
}

// A 1 kg mass hanging from a fixed point over a fixed obstacle (a "pulley
// pendulum"): the cable leaves the origin, runs over the top of the obstacle and
// hangs down to the mass, which is pushed sideways. {SHAPE} is a shape object body.
inline std::string pendulumScene(const std::string& shape, double damping, double end_time, double accuracy,
                                 const std::string& velocity = "[0.6, 0, 0.3]") {
  return R"({
    "gravity": [0, -9.81, 0],
    "bodies": [{"name": "mass", "type": "point_mass", "mass": 1.0,
                "position": [0.12, -0.5, 0.0], "velocity": )" + velocity + R"(}],
    "surfaces": [{"name": "obstacle", "body": "ground", )" + shape + R"(, "position": [0, 0, 0]}],
    "cables": [{"name": "cable", "origin": {"body": "ground", "point": [-0.3, 0.0, 0.0]},
                "insertion": {"body": "mass", "point": [0, 0, 0]},
                "obstacles": [{"surface": "obstacle",
                               "initial": {"point": [0, 0.1, 0], "direction": [1, 0, 0], "length": 0.05}}],
                "stiffness": 400, "rest_length": 0.95, "damping": )" + num(damping) + R"(}],
    "integrator": {"type": "rkm", "accuracy": )" + num(accuracy) + R"(},
    "time": {"end": )" + num(end_time) + R"(, "output_interval": 0.01}
  })";
}

// A 1 kg mass on a 1 m cable hanging from (-0.3, 0.5, 0), swinging in the x-y
// plane past a fixed cylinder (radius 0.1) at the origin: the cable touches the
// cylinder's left side whenever the mass swings right of x ~ 0.1, and lifts off
// on the way back.
inline std::string liftOffScene(double output_interval) {
  return R"({
    "gravity": [0, -9.81, 0],
    "bodies": [{"name": "mass", "type": "point_mass", "mass": 1.0,
                "position": [-0.3, -0.5, 0.0], "velocity": [1.5, 0, 0]}],
    "surfaces": [{"name": "cylinder", "shape": "cylinder", "radius": 0.1}],
    "cables": [{"name": "cable", "origin": {"point": [-0.3, 0.5, 0.0]}, "insertion": {"body": "mass"},
                "obstacles": [{"surface": "cylinder", "hint": [-1, 0, 0]}],
                "stiffness": 2000, "rest_length": 0.99}],
    "integrator": {"type": "rkm", "accuracy": 1e-8},
    "time": {"end": 3.0, "output_interval": )" + num(output_interval) + R"(}
  })";
}

}  // namespace sinew::test
