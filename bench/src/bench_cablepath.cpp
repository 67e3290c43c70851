// Simbody CablePath side of the wrapping benchmark (see bench_cablepath.hpp).
#include <sinew/error.hpp>
#include <sinew/bench/bench_cablepath.hpp>

// Simbody 3.7 headers: std::iterator (deprecated in C++17) and false-positive
// -Warray-bounds from Vec/Rotation inlining under -O2.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wdeprecated-declarations"
#pragma GCC diagnostic ignored "-Warray-bounds"
#include <Simbody.h>
#pragma GCC diagnostic pop

#include <iostream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace sinew::bench {
namespace {

// CablePath 3.7 prints its Newton iterations to std::cout; silence it (failbit
// makes every operator<< a no-op) while Simbody runs, so the timing is not
// dominated by terminal output.
class QuietCout {
 public:
  QuietCout() : old_(std::cout.rdstate()) { std::cout.setstate(std::ios::failbit); }
  ~QuietCout() { std::cout.clear(old_); }
  QuietCout(const QuietCout&) = delete;
  QuietCout& operator=(const QuietCout&) = delete;

 private:
  std::ios::iostate old_;
};

SimTK::Vec3 toSimTK(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }

SimTK::Transform toSimTK(const Eigen::Isometry3d& X) {
  SimTK::Mat33 m;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) m(r, c) = X.linear()(r, c);
  SimTK::Rotation R;
  R.setRotationFromMat33TrustMe(m);
  return {R, toSimTK(X.translation())};
}

}  // namespace

struct CablePathBench::Impl {
  SimTK::MultibodySystem system;
  SimTK::SimbodyMatterSubsystem matter{system};
  SimTK::CableTrackerSubsystem cables{system};
  std::vector<SimTK::MobilizedBody::Free> bodies;
  std::unique_ptr<SimTK::CablePath> path;
  SimTK::State state;
};

CablePathBench::CablePathBench(const SceneState& initial) : impl_(std::make_unique<Impl>()) {
  QuietCout quiet;
  std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>> contacts_S;
  exactParallelCylinderLength(initial, &contacts_S);

  Impl& m = *impl_;
  SimTK::Body::Rigid body(SimTK::MassProperties(1.0, SimTK::Vec3(0), SimTK::UnitInertia(1.0)));
  for (std::size_t i = 0; i < initial.obstacles.size(); ++i)
    m.bodies.emplace_back(m.matter.Ground(), SimTK::Transform(), body, SimTK::Transform());
  m.path = std::make_unique<SimTK::CablePath>(m.cables, m.matter.Ground(), toSimTK(initial.origin_G),
                                              m.matter.Ground(), toSimTK(initial.insertion_G));
  for (std::size_t i = 0; i < initial.obstacles.size(); ++i) {
    const ObstacleState& o = initial.obstacles[i];
    if (o.shape != Shape::Cylinder)
      throw Error("CablePathBench: obstacle " + std::to_string(i) + " is not a cylinder");
    SimTK::CableObstacle::Surface surface(*m.path, m.bodies[i], SimTK::Transform(),
                                          SimTK::ContactGeometry::Cylinder(o.radius));
    surface.setContactPointHints(toSimTK(contacts_S[i].first), toSimTK(contacts_S[i].second));
    surface.setNearPoint(toSimTK(o.X_GS.inverse() * o.hint_G));
  }
  m.system.realizeTopology();
  m.state = m.system.getDefaultState();
}

CablePathBench::~CablePathBench() = default;

double CablePathBench::solve(const SceneState& s) {
  QuietCout quiet;
  Impl& m = *impl_;
  if (s.obstacles.size() != m.bodies.size())
    throw Error("CablePathBench: scene has " + std::to_string(s.obstacles.size()) +
                                " obstacles, the cable was built for " + std::to_string(m.bodies.size()));
  m.state.setTime(s.t);
  for (std::size_t i = 0; i < m.bodies.size(); ++i) m.bodies[i].setQToFitTransform(m.state, toSimTK(s.obstacles[i].X_GS));
  m.system.realize(m.state, SimTK::Stage::Position);
  return m.path->getCableLength(m.state);
}

}  // namespace sinew::bench
