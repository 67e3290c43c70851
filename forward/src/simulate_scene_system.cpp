// Simbody system of a wrapping scene and its cable force element (see simulate.hpp).
#include <sinew/forward/simulate.hpp>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>

namespace sinew::forward {

using namespace engine;  // forward/ builds on the engine's muscle paths and errors

namespace {
std::atomic<int> g_stop_request{0};
static_assert(std::atomic<int>::is_always_lock_free, "the stop flag is set from signal handlers");
}  // namespace

void requestSimulationStop(int signal_number) { g_stop_request.store(signal_number == 0 ? -1 : signal_number); }
int simulationStopRequest() { return g_stop_request.load(); }
void clearSimulationStop() { g_stop_request.store(0); }

namespace {

SimTK::Vec3 toSimTK(const Eigen::Vector3d& v) { return {v[0], v[1], v[2]}; }
Eigen::Vector3d toEigen(const SimTK::Vec3& v) { return {v[0], v[1], v[2]}; }

SimTK::Rotation toRotation(const Eigen::Matrix3d& R) {
  SimTK::Mat33 M;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) M(i, j) = R(i, j);
  return SimTK::Rotation(M);  // orthonormalized by Simbody
}

SimTK::Transform toTransform(const Eigen::Isometry3d& X) {
  return SimTK::Transform(toRotation(X.linear()), toSimTK(X.translation()));
}

Eigen::Isometry3d toIsometry(const SimTK::Transform& X) {
  Eigen::Isometry3d E = Eigen::Isometry3d::Identity();
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) E.linear()(i, j) = X.R().asMat33()(i, j);
  E.translation() = toEigen(X.p());
  return E;
}

nlohmann::json vec(const SimTK::Vec3& v) { return nlohmann::json::array({v[0], v[1], v[2]}); }
nlohmann::json vec(const Eigen::Vector3d& v) { return nlohmann::json::array({v[0], v[1], v[2]}); }

// Mass properties of a body treated as a point mass (a small sphere's inertia keeps
// Simbody's mass matrix regular should the body ever rotate).
SimTK::Body::Rigid pointBody(double m) {
  return SimTK::Body::Rigid(SimTK::MassProperties(m, SimTK::Vec3(0), m * SimTK::UnitInertia::sphere(1e-3)));
}

}  // namespace

// One cable: its constant path description and the mutable solve state.
struct SceneSystem::Cable {
  SimCableSpec spec;
  MusclePathDef def;
  wrapping::SolverOptions options;
  // Warm starts of the last accepted state (one per wrapped segment; one here).
  std::vector<wrapping::WarmStart> accepted;
  std::vector<bool> accepted_contact;  // per obstacle, at the last accepted state
  // Path of the latest solved configuration (cache keyed on q).
  mutable MusclePathState work;
  mutable SimTK::Vector key_q;
  mutable bool key_valid = false;
  WrapCounters* counters = nullptr;

  void ensure(const SimTK::SimbodyMatterSubsystem& matter, const SimTK::State& s) const {
    const SimTK::Vector& q = s.getQ();
    bool same = key_valid && q.size() == key_q.size();
    for (int i = 0; same && i < q.size(); ++i) same = q[i] == key_q[i];
    if (same) return;
    // Always solve from the last ACCEPTED path: trial states never leak into it.
    if (work.warm.size() != accepted.size()) work.warm.resize(accepted.size());
    for (std::size_t k = 0; k < accepted.size(); ++k) work.warm[k] = accepted[k];
    const auto t0 = std::chrono::steady_clock::now();
    try {
      solveMusclePath(matter, s, def, work, &wrapping::solvePath, options);
    } catch (const std::exception& e) {
      // Simbody's integrator swallows exceptions from force evaluations (it
      // retries smaller steps); keep the reason for the final message.
      counters->last_error = "cable '" + spec.name + "' at t = " + std::to_string(s.getTime()) + ": " + e.what();
      key_valid = false;
      throw;
    }
    counters->seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    ++counters->solves;
    counters->newton_iterations += work.iterations;
    if (!work.converged) ++counters->failures;
    key_q = q;
    key_valid = true;
  }

  double tension(double L, double Ldot) const {
    return std::max(0.0, spec.stiffness * (L - spec.rest_length) + spec.damping * Ldot);  // simulate.hpp: T = max(0, k (L - L0) + c Ldot)
  }
  double elasticEnergy(double L) const {
    const double stretch = std::max(0.0, L - spec.rest_length);
    return 0.5 * spec.stiffness * stretch * stretch;
  }
};

namespace {

// Force::Custom element: T = max(0, k (L - L0) + c Ldot) along the solved path.
class CableForceElement final : public SimTK::Force::Custom::Implementation {
 public:
  CableForceElement(const SimTK::SimbodyMatterSubsystem& matter, const SceneSystem::Cable* cable)
      : matter_(matter), cable_(cable) {}
  void calcForce(const SimTK::State& s, SimTK::Vector_<SimTK::SpatialVec>& bodyForces,
                 SimTK::Vector_<SimTK::Vec3>& /*particleForces*/, SimTK::Vector& /*mobilityForces*/) const override {
    cable_->ensure(matter_, s);
    const double Ldot = calcLengtheningSpeed(matter_, s, cable_->work);  // Scholz2015 Eq. (81)
    const double T = cable_->tension(cable_->work.length, Ldot);
    applyMuscleTension(matter_, s, cable_->work, T, bodyForces);
  }
  SimTK::Real calcPotentialEnergy(const SimTK::State& s) const override {
    cable_->ensure(matter_, s);
    return cable_->elasticEnergy(cable_->work.length);
  }
  bool dependsOnlyOnPositions() const override { return cable_->spec.damping == 0; }

 private:
  const SimTK::SimbodyMatterSubsystem& matter_;
  const SceneSystem::Cable* cable_;
};

}  // namespace

SceneSystem::SceneSystem(const SimSceneSpec& spec)
    : spec_(spec), matter_(system_), forces_(system_) {
  // The handle's constructor adopts the element into the force subsystem (Simbody idiom).
  SimTK::Force::Gravity(forces_, matter_, toSimTK(spec_.gravity));  // NOLINT(bugprone-unused-raii)
  SimTK::MobilizedBody& ground = matter_.updGround();
  for (const SimBodySpec& b : spec_.bodies) {
    const SimTK::Rotation R_GB = toRotation(b.R_GB);
    switch (b.kind) {
      case SimBodyKind::Fixed: {
        SimTK::MobilizedBody::Weld w(ground, SimTK::Transform(R_GB, toSimTK(b.position)), pointBody(b.mass),
                                     SimTK::Transform());
        body_mobod_.push_back(w.getMobilizedBodyIndex());
        break;
      }
      case SimBodyKind::PointMass: {
        // q = ground position of the mass, u = its velocity.
        SimTK::MobilizedBody::Translation t(ground, SimTK::Transform(), pointBody(b.mass), SimTK::Transform());
        t.setDefaultTranslation(toSimTK(b.position));
        body_mobod_.push_back(t.getMobilizedBodyIndex());
        break;
      }
      case SimBodyKind::Prescribed: {
        // Slider along F's x axis = `direction`; q(t) = amplitude sin(2 pi f t + phase).
        const SimTK::Rotation R_GF(SimTK::UnitVec3(toSimTK(b.direction)), SimTK::XAxis);
        const SimTK::Rotation R_BM = ~R_GB * R_GF;  // body orientation R_GB = R_GF ~R_BM
        SimTK::MobilizedBody::Slider sl(ground, SimTK::Transform(R_GF, toSimTK(b.position)), pointBody(b.mass),
                                        SimTK::Transform(R_BM));
        // Adopted by the mobilizer `sl` on construction (Simbody idiom).
        SimTK::Motion::Sinusoid(sl, SimTK::Motion::Position, b.amplitude,  // NOLINT(bugprone-unused-raii)
                                2 * SimTK::Pi * b.frequency, b.phase);
        body_mobod_.push_back(sl.getMobilizedBodyIndex());
        break;
      }
    }
  }
  auto mobodOf = [&](const std::string& body) {
    if (body == "ground") return SimTK::GroundIndex;
    for (std::size_t i = 0; i < spec_.bodies.size(); ++i)
      if (spec_.bodies[i].name == body) return body_mobod_[i];
    throw SceneError(spec_.source + ": unknown body '" + body + "'");
  };
  for (const SimCableSpec& cs : spec_.cables) {
    auto c = std::make_unique<Cable>();
    c->spec = cs;
    c->options = spec_.solver;
    c->counters = &counters_;
    c->def.muscle = cs.name;
    c->def.points = {Station{mobodOf(cs.origin_body), toSimTK(cs.origin_B)},
                     Station{mobodOf(cs.insertion_body), toSimTK(cs.insertion_B)}};
    SegmentDef seg;
    seg.first_point = 0;
    wrapping::WarmStart ws;
    bool any_initial = false;
    for (const SimCableObstacle& co : cs.obstacles) {
      const auto it = std::find_if(spec_.surfaces.begin(), spec_.surfaces.end(),
                                   [&](const SimSurfaceSpec& s) { return s.name == co.surface; });
      if (it == spec_.surfaces.end())
        throw SceneError(spec_.source + ": cable '" + cs.name + "': unknown surface '" + co.surface + "'");
      ObstacleDef od;
      od.name = it->name;
      od.pathwrap = cs.name;
      od.body = mobodOf(it->body);
      od.X_BS = toTransform(it->X_BS);
      od.surface = it->surface;
      if (co.hint_S) {
        od.hint_S = toSimTK(*co.hint_S);
      } else if (co.initial) {
        // An 'initial' geodesic fixes the side as a hint does: the scene lays the cable
        // over the surface there (e.g. a pulley the straight line misses), so the convex
        // clear-line release of wrapping/src/ngv/path_solve.cpp must not undo it.
        od.hint_S = toSimTK(Eigen::Vector3d(it->surface->projectToSurface(co.initial->p_S)));
      }
      seg.obstacles.push_back(int(c->def.obstacles.size()));
      c->def.obstacles.push_back(od);
      ws.geodesics.push_back(co.initial ? *co.initial : wrapping::GeodesicParams{});
      if (co.initial) {
        // Put the guess on the surface with a tangent direction.
        wrapping::GeodesicParams& g = ws.geodesics.back();
        g.p_S = it->surface->projectToSurface(g.p_S);
        const Eigen::Vector3d N = it->surface->normal(g.p_S);
        g.t_S = (g.t_S - g.t_S.dot(N) * N).normalized();
      }
      ws.in_contact.push_back(co.initial.has_value());
      any_initial = any_initial || co.initial.has_value();
    }
    ws.valid = any_initial;
    c->def.segments = {seg};
    c->accepted.resize(1);
    c->accepted[0] = ws;
    // Adopted by the force subsystem on construction (Simbody idiom).
    SimTK::Force::Custom(forces_, new CableForceElement(matter_, c.get()));  // NOLINT(bugprone-unused-raii)
    cables_.push_back(std::move(c));
  }
  system_.realizeTopology();
}

SceneSystem::~SceneSystem() = default;

SimTK::State SceneSystem::initialState() {
  SimTK::State s = system_.getDefaultState();
  s.setTime(spec_.start_time);
  for (std::size_t i = 0; i < spec_.bodies.size(); ++i)
    if (spec_.bodies[i].kind == SimBodyKind::PointMass)
      matter_.getMobilizedBody(body_mobod_[i]).setUToFitLinearVelocity(s, toSimTK(spec_.bodies[i].velocity));
  system_.realize(s, SimTK::Stage::Time);
  system_.prescribe(s);  // prescribed q and u at the start time
  system_.realize(s, SimTK::Stage::Velocity);
  // The first solve may start cold (or from the scene's initial geodesics):
  // allow the full iteration count, then accept it as the warm start.
  for (auto& c : cables_) {
    c->key_valid = false;
    c->ensure(matter_, s);
    if (!c->work.converged)
      throw SceneError(spec_.source + ": cable '" + c->spec.name + "': the initial path did not converge (" +
                          c->work.message + "); give 'initial' geodesics or hints");
  }
  acceptStep(s);
  return s;
}

void SceneSystem::acceptStep(const SimTK::State& s) {
  for (auto& c : cables_) {
    c->ensure(matter_, s);
    ++counters_.accepted;
    if (!c->work.converged) ++counters_.accepted_unconverged;
    const std::vector<bool>& now = c->work.in_contact;
    if (c->accepted_contact.size() == now.size())
      for (std::size_t i = 0; i < now.size(); ++i) {
        if (c->accepted_contact[i] && !now[i]) ++counters_.lift_offs;
        if (!c->accepted_contact[i] && now[i]) ++counters_.touch_downs;
      }
    c->accepted_contact = now;
    for (std::size_t k = 0; k < c->accepted.size(); ++k) c->accepted[k] = c->work.warm[k];
  }
}

CableReading SceneSystem::readCable(int cable, const SimTK::State& s) const {
  const Cable& c = *cables_.at(std::size_t(cable));
  c.ensure(matter_, s);
  CableReading r;
  r.length = c.work.length;
  r.length_dot = calcLengtheningSpeed(matter_, s, c.work);
  r.tension = c.tension(r.length, r.length_dot);
  r.elastic_energy = c.elasticEnergy(r.length);
  r.converged = c.work.converged;
  r.in_contact = c.work.in_contact;
  return r;
}

nlohmann::json SceneSystem::cableGeometry(int cable, const SimTK::State& s) const {
  const Cable& c = *cables_.at(std::size_t(cable));
  c.ensure(matter_, s);
  const MusclePathState& ps = c.work;
  nlohmann::json segs = nlohmann::json::array();
  for (std::size_t k = 0; k + 1 < ps.p_G.size(); ++k)
    if (ps.straight[k]) segs.push_back({vec(ps.p_G[k]), vec(ps.p_G[k + 1])});
  nlohmann::json geos = nlohmann::json::array();
  const wrapping::PathProblem& pb = ps.problems.at(0);
  const wrapping::WarmStart& ws = ps.warm.at(0);
  for (std::size_t i = 0; i < pb.obstacles.size() && i < ws.in_contact.size(); ++i) {
    if (!ws.in_contact[i]) continue;
    const wrapping::Obstacle& o = pb.obstacles[i];
    const wrapping::GeodesicParams& g = ws.geodesics[i];
    std::vector<Eigen::Vector3d> samples;  // appended by the shooter, both ends included
    wrapping::GeodesicEnds ends;
    o.surface->shoot(g, ends, &samples);
    nlohmann::json pts = nlohmann::json::array();
    for (const auto& p : samples) pts.push_back(vec(o.X_GS * p));
    geos.push_back({{"surface", o.name}, {"length", ends.length}, {"points", pts}});
  }
  const CableReading r = readCable(cable, s);
  return {{"name", c.spec.name}, {"length", r.length}, {"tension", r.tension}, {"segments", segs},
          {"geodesics", geos}};
}

double SceneSystem::totalEnergy(const SimTK::State& s) const {
  system_.realize(s, SimTK::Stage::Dynamics);
  return system_.calcEnergy(s);  // kinetic + gravity + cable elastic (calcPotentialEnergy)
}

std::vector<std::string> SceneSystem::stateLabels() const {
  std::vector<std::string> values, speeds;
  for (const SimBodySpec& b : spec_.bodies) {
    const std::string j = "/jointset/" + b.name + "/" + b.name;
    if (b.kind == SimBodyKind::PointMass)
      for (const char* ax : {"_tx", "_ty", "_tz"}) {
        values.push_back(j + ax + "/value");
        speeds.push_back(j + ax + "/speed");
      }
    else if (b.kind == SimBodyKind::Prescribed) {
      values.push_back(j + "_q/value");
      speeds.push_back(j + "_q/speed");
    }
  }
  values.insert(values.end(), speeds.begin(), speeds.end());
  return values;
}

std::vector<double> SceneSystem::stateValues(const SimTK::State& s) const {
  std::vector<double> values, speeds;
  for (std::size_t i = 0; i < spec_.bodies.size(); ++i) {
    if (spec_.bodies[i].kind == SimBodyKind::Fixed) continue;
    const SimTK::MobilizedBody& mb = matter_.getMobilizedBody(body_mobod_[i]);
    for (int k = 0; k < mb.getNumQ(s); ++k) values.push_back(mb.getOneQ(s, k));
    for (int k = 0; k < mb.getNumU(s); ++k) speeds.push_back(mb.getOneU(s, k));
  }
  values.insert(values.end(), speeds.begin(), speeds.end());
  return values;
}

nlohmann::json SceneSystem::bodyPoses(const SimTK::State& s) const {
  nlohmann::json out = nlohmann::json::object();
  for (std::size_t i = 0; i < spec_.bodies.size(); ++i) {
    const SimTK::Transform X = matter_.getMobilizedBody(body_mobod_[i]).getBodyTransform(s);
    const Eigen::Isometry3d E = toIsometry(X);
    nlohmann::json R = nlohmann::json::array();
    for (int r = 0; r < 3; ++r)
      for (int k = 0; k < 3; ++k) R.push_back(E.linear()(r, k));
    out[spec_.bodies[i].name] = {{"position", vec(E.translation())}, {"rotation", R}};
  }
  return out;
}

SimRunStats runScene(SceneSystem& sys, const SimTK::State& initial, const SimFrameCallback& frame) {
  const SimSceneSpec& spec = sys.spec();
  SimTK::MultibodySystem& system = sys.updSystem();
  std::unique_ptr<SimTK::Integrator> integ;
  const std::string& type = spec.integrator.type;
  if (type == "rkm")
    integ = std::make_unique<SimTK::RungeKuttaMersonIntegrator>(system);
  else if (type == "rkf")
    integ = std::make_unique<SimTK::RungeKuttaFeldbergIntegrator>(system);
  else if (type == "rk3")
    integ = std::make_unique<SimTK::RungeKutta3Integrator>(system);
  else if (type == "verlet")
    integ = std::make_unique<SimTK::VerletIntegrator>(system);
  else
    throw SceneError(spec.source + ": integrator.type: unknown integrator '" + type + "'");
  integ->setAccuracy(spec.integrator.accuracy);
  if (spec.integrator.max_step > 0) integ->setMaximumStepSize(spec.integrator.max_step);
  if (spec.integrator.min_step > 0) integ->setMinimumStepSize(spec.integrator.min_step);
  integ->setAllowInterpolation(false);  // stop exactly at output times
  integ->setReturnEveryInternalStep(true);
  integ->setFinalTime(spec.end_time);

  const WrapCounters before = sys.wrapCounters();
  const auto t0 = std::chrono::steady_clock::now();
  integ->initialize(initial);
  sys.acceptStep(integ->getState());
  SimRunStats st;
  if (frame) frame(integ->getState());
  st.output_frames = 1;
  const double t_start = integ->getTime();
  long k = 1;
  double next = std::min(t_start + spec.output_interval, spec.end_time);
  for (;;) {
    SimTK::Integrator::SuccessfulStepStatus status;
    try {
      status = integ->stepTo(next);
    } catch (const std::exception& e) {
      const std::string& why = sys.wrapCounters().last_error;
      throw SceneError(spec.source + ": integration failed at t = " + std::to_string(integ->getTime()) + ": " +
                          e.what() + (why.empty() ? "" : "\nlast wrapping error: " + why));
    }
    sys.acceptStep(integ->getAdvancedState());
    if (status == SimTK::Integrator::ReachedReportTime || status == SimTK::Integrator::EndOfSimulation) {
      if (std::abs(integ->getTime() - next) <= 1e-12 * std::max(1.0, std::abs(next))) {
        if (frame) frame(integ->getState());
        ++st.output_frames;
        ++k;
        next = std::min(t_start + double(k) * spec.output_interval, spec.end_time);
      }
    }
    if (status == SimTK::Integrator::EndOfSimulation || integ->getTime() >= spec.end_time) break;
    if (simulationStopRequest() != 0) {
      st.interrupted = true;
      break;
    }
  }
  st.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  st.sim_time = integ->getTime() - t_start;
  st.steps_taken = integ->getNumStepsTaken();
  st.steps_attempted = integ->getNumStepsAttempted();
  st.error_test_failures = integ->getNumErrorTestFailures();
  st.realizations = integ->getNumRealizations();
  const WrapCounters& after = sys.wrapCounters();
  st.wrap.solves = after.solves - before.solves;
  st.wrap.newton_iterations = after.newton_iterations - before.newton_iterations;
  st.wrap.failures = after.failures - before.failures;
  st.wrap.seconds = after.seconds - before.seconds;
  st.wrap.accepted = after.accepted - before.accepted;
  st.wrap.accepted_unconverged = after.accepted_unconverged - before.accepted_unconverged;
  st.wrap.lift_offs = after.lift_offs - before.lift_offs;
  st.wrap.touch_downs = after.touch_downs - before.touch_downs;
  return st;
}

}  // namespace sinew::forward
