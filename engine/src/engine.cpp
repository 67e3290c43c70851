// Engine: assembly + muscle paths + muscle force element + per-frame kinematics.
#include <sinew/engine/engine.hpp>
#include <sinew/engine/errors.hpp>

#include <cmath>
#include <limits>

namespace sinew::engine {

namespace {

// Simbody Force::Custom element: muscle tensions along their solved paths.
// Forces depend on the tensions held by the Engine; the Engine invalidates the
// Dynamics stage of its state when they change (setMuscleTensions).
class MuscleForceElement final : public SimTK::Force::Custom::Implementation {
 public:
  explicit MuscleForceElement(Engine* engine) : engine_(engine) {}
  void calcForce(const SimTK::State& s, SimTK::Vector_<SimTK::SpatialVec>& bodyForces,
                 SimTK::Vector_<SimTK::Vec3>& /*particleForces*/, SimTK::Vector& mobilityForces) const override {
    engine_->addMuscleForces(s, bodyForces);  // ensures the paths of `s` when a tension is nonzero
    // MovingPathPoints: the work of their motion in their bodies, as mobility
    // forces on their coordinates (OpenSim GeometryPath::produceForces).
    const Eigen::VectorXd& T = engine_->muscleTensions();
    for (int i = 0; i < engine_->numMuscles(); ++i)
      if (T[i] != 0 && engine_->paths()[static_cast<size_t>(i)].hasVariablePoints())
        applyMuscleMobilityForces(engine_->matter(), s, engine_->pathState(i), T[i], mobilityForces);
  }
  SimTK::Real calcPotentialEnergy(const SimTK::State&) const override { return 0; }

 private:
  Engine* engine_;
};

}  // namespace

// cppcheck-suppress passedByValue ; small options struct, by value in the public header (ABI kept)
Engine::Engine(const models::Model& model, EngineOptions options) : options_(options) {
  assembly_ = std::make_unique<Assembly>(model);
  // The handle's constructor adopts the element into the force subsystem, which owns it;
  // the temporary handle itself is not needed.
  SimTK::Force::Custom(assembly_->forces(), new MuscleForceElement(this));  // NOLINT(bugprone-unused-raii)
  discrete_ = std::make_unique<SimTK::Force::DiscreteForces>(assembly_->forces(), assembly_->matter());
  assembly_->finalize();
  state_ = assembly_->defaultState();
  assembly_->system().realize(state_, SimTK::Stage::Position);

  nc_ = assembly_->numCoordinates();
  for (const auto& c : assembly_->coordinates()) coord_names_.push_back(c.name);
  path_defs_ = buildMusclePaths(*assembly_, state_, &assignments_, &warnings_, options_.strict_wrapping);
  for (auto& def : path_defs_)
    for (auto& ob : def.obstacles) {
      if (!options_.one_sided_cylinders) ob.one_sided_axis = -1;
      if (!options_.finite_cylinders) ob.half_length = std::numeric_limits<double>::infinity();
    }
  nm_ = static_cast<int>(path_defs_.size());
  for (const auto& d : path_defs_) muscle_names_.push_back(d.muscle);

  path_states_.resize(nm_);
  diagnostics_.resize(nm_);
  lengths_ = Eigen::VectorXd::Zero(nm_);
  speeds_ = Eigen::VectorXd::Zero(nm_);
  tensions_ = Eigen::VectorXd::Zero(nm_);
  mobility_forces_ = Eigen::VectorXd::Zero(nc_);
  moment_arms_ = Eigen::MatrixXd::Zero(nc_, nm_);
  const int nu = state_.getNU();
  sb_udot_.resize(nu);
  sb_tau_.resize(nu);
  sb_body_forces_.resize(matter().getNumBodies());

  // Solve the default pose once so that every accessor is valid from the start.
  Eigen::VectorXd q0(nc_), u0 = Eigen::VectorXd::Zero(nc_);
  for (int j = 0; j < nc_; ++j) q0[j] = assembly_->coordinates()[j].default_value;
  setFrame(0.0, q0, u0);
}

Engine::~Engine() = default;

const models::Model& Engine::model() const { return assembly_->model(); }

void Engine::solvePaths(const SimTK::State& s) {
  for (int i = 0; i < nm_; ++i) {
    MusclePathState& ps = path_states_[i];
    solveMusclePath(matter(), s, path_defs_[i], ps, options_.path_solver, options_.solver_options);
    lengths_[i] = ps.length;
    PathDiagnostics& d = diagnostics_[i];
    d.iterations = ps.iterations;
    d.path_error = ps.path_error;
    d.converged = ps.converged;
    d.in_contact = ps.in_contact;
    d.wrap_skipped = ps.wrap_skipped;
    d.message = ps.message;
  }
  paths_q_ = s.getQ();
  paths_valid_ = true;
}

void Engine::ensurePaths(const SimTK::State& s) {
  const SimTK::Vector& q = s.getQ();
  bool same = paths_valid_ && q.size() == paths_q_.size();
  for (int k = 0; same && k < q.size(); ++k) same = q[k] == paths_q_[k];
  if (!same) solvePaths(s);
}

void Engine::resetWarmStarts() {
  for (auto& ps : path_states_)
    for (auto& w : ps.warm) w.valid = false;
  paths_valid_ = false;
}

void Engine::setFrame(double time, const Eigen::VectorXd& q, const Eigen::VectorXd& u, bool with_kinematics) {
  if (q.size() != nc_ || u.size() != nc_)
    throw InputError("Engine::setFrame: expected q and u of size " + std::to_string(nc_) + ", got " +
                     std::to_string(q.size()) + " and " + std::to_string(u.size()));
  for (int j = 0; j < nc_; ++j)
    if (!std::isfinite(q[j]) || !std::isfinite(u[j]))
      throw InputError("Engine::setFrame: non-finite q or u for coordinate '" + coord_names_[j] + "' at t = " +
                       std::to_string(time));
  state_.setTime(time);
  if (assembly_->qdotIsU()) {
    for (int j = 0; j < nc_; ++j) {
      const auto& c = assembly_->coordinates()[j];
      state_.updQ()[c.q_index] = q[j];
      state_.updU()[c.u_index] = u[j];
    }
  } else {
    // Ball / Free joints: `u` holds the coordinates' rates q̇; the speeds are
    // u = N(q)^-1 q̇ (Simbody's kinematic map, Euler angles).
    sb_qlike_.resize(state_.getNQ());
    sb_qlike_ = 0;
    for (int j = 0; j < nc_; ++j) {
      const auto& c = assembly_->coordinates()[j];
      state_.updQ()[c.q_index] = q[j];
      sb_qlike_[c.q_index] = u[j];
    }
    assembly_->system().realize(state_, SimTK::Stage::Position);
    matter().multiplyByNInv(state_, false, sb_qlike_, sb_ulike_);
    state_.updU() = sb_ulike_;
  }
  assembly_->system().realize(state_, SimTK::Stage::Velocity);
  applyExternalLoads(time);
  solvePaths(state_);
  if (with_kinematics) {
    body_kin_.read(matter(), state_);
    for (int i = 0; i < nm_; ++i) speeds_[i] = calcLengtheningSpeed(body_kin_, path_states_[i]);
    calcMomentArms();
  }
  tensions_.setZero();
  if (mobility_forces_.cwiseAbs().maxCoeff() != 0) setMobilityForces(Eigen::VectorXd::Zero(nc_));
  if (body_actuator_forces_ && !external_) discrete_->clearAllBodyForces(state_);  // else reset by applyExternalLoads
  body_actuator_forces_ = false;
  state_.invalidateAllCacheAtOrAbove(SimTK::Stage::Dynamics);
}

void Engine::setExternalLoads(const models::ExternalLoads& loads) {
  external_ = std::make_unique<ExternalLoadForces>(*assembly_, loads);
  external_forces_.resize(matter().getNumBodies());
  external_forces_.setToZero();
}

void Engine::applyExternalLoads(double time) {
  if (!external_) return;
  external_forces_.setToZero();
  external_->addBodyForces(state_, time, external_forces_);
  discrete_->setAllBodyForces(state_, external_forces_);  // a discrete variable: invalidates Dynamics
}

void Engine::setMobilityForces(const Eigen::VectorXd& tau) {
  if (tau.size() != nc_)
    throw InputError("Engine::setMobilityForces: expected " + std::to_string(nc_) + " forces, got " +
                     std::to_string(tau.size()));
  mobility_forces_ = tau;
  SimTK::Vector f(state_.getNU(), 0.0);
  for (int j = 0; j < nc_; ++j) f[assembly_->coordinates()[j].u_index] = tau[j];
  discrete_->setAllMobilityForces(state_, f);  // a discrete variable: invalidates Dynamics
}

void Engine::calcForwardAccelerations(Eigen::VectorXd& udot) {
  assembly_->system().realize(state_, SimTK::Stage::Acceleration);
  udot.resize(nc_);
  if (assembly_->qdotIsU()) {
    for (int j = 0; j < nc_; ++j) udot[j] = state_.getUDot()[assembly_->coordinates()[j].u_index];
  } else {
    // Coordinate accelerations q̈ = N u̇ + Ṅ u (Simbody's QDotDot).
    for (int j = 0; j < nc_; ++j) udot[j] = state_.getQDotDot()[assembly_->coordinates()[j].q_index];
  }
}

void Engine::calcMomentArms() {
  // r_j = -dL/dq_j: Eq. (81) evaluated with u = unit vector j (qdot = u for
  // Pin and Slider mobilizers), at the stations of the current solve; a
  // MovingPathPoint's motion in its body is part of its station velocity
  // (calcLengtheningSpeed), a ConditionalPathPoint out of its range is not in
  // the solved path.
  const SimTK::Vector u_saved = state_.getU();
  for (int j = 0; j < nc_; ++j) {
    SimTK::Vector& U = state_.updU();  // updU() each time: it marks u as changed
    U = 0;
    U[assembly_->coordinates()[j].u_index] = 1;
    assembly_->system().realize(state_, SimTK::Stage::Velocity);
    body_kin_.read(matter(), state_);
    for (int i = 0; i < nm_; ++i) moment_arms_(j, i) = -calcLengtheningSpeed(body_kin_, path_states_[i]);
  }
  state_.updU() = u_saved;
  assembly_->system().realize(state_, SimTK::Stage::Velocity);
}

void Engine::calcInverseDynamics(const Eigen::VectorXd& udot, Eigen::VectorXd& tau) {
  if (udot.size() != nc_)
    throw InputError("Engine::calcInverseDynamics: expected udot of size " + std::to_string(nc_) + ", got " +
                     std::to_string(udot.size()));
  sb_udot_ = 0;
  if (assembly_->qdotIsU()) {
    for (int j = 0; j < nc_; ++j) sb_udot_[assembly_->coordinates()[j].u_index] = udot[j];
  } else {
    // `udot` holds q̈: u̇ = N^-1 (q̈ - Ṅ u), from q̈ = N u̇ + Ṅ u.
    sb_qlike_.resize(state_.getNQ());
    sb_qlike_ = 0;
    for (int j = 0; j < nc_; ++j) sb_qlike_[assembly_->coordinates()[j].q_index] = udot[j];
    matter().multiplyByNDot(state_, false, state_.getU(), sb_ndot_u_);
    sb_qlike_ -= sb_ndot_u_;
    matter().multiplyByNInv(state_, false, sb_qlike_, sb_udot_);
  }
  const auto& gravity = assembly_->gravity().getBodyForces(state_);
  // tau = M udot + C - g - J^T F_ext (gravity and external loads as applied body
  // forces; no muscles, no other forces).
  if (external_) {
    sb_body_forces_ = gravity;
    sb_body_forces_ += external_forces_;
    matter().calcResidualForceIgnoringConstraints(state_, SimTK::Vector(), sb_body_forces_, sb_udot_, sb_tau_);
  } else {
    matter().calcResidualForceIgnoringConstraints(state_, SimTK::Vector(), gravity, sb_udot_, sb_tau_);
  }
  tau.resize(nc_);
  for (int j = 0; j < nc_; ++j) tau[j] = sb_tau_[assembly_->coordinates()[j].u_index];
}

void Engine::setMuscleTensions(const Eigen::VectorXd& tension) {
  if (tension.size() != nm_)
    throw InputError("Engine::setMuscleTensions: expected " + std::to_string(nm_) + " tensions, got " +
                     std::to_string(tension.size()));
  for (int i = 0; i < nm_; ++i)
    if (!std::isfinite(tension[i]))
      throw InputError("Engine::setMuscleTensions: non-finite tension for muscle '" + muscle_names_[i] + "'");
  tensions_ = tension;
  state_.invalidateAllCacheAtOrAbove(SimTK::Stage::Dynamics);
}

void Engine::addMuscleForces(const SimTK::State& s, SimTK::Vector_<SimTK::SpatialVec>& bodyForces) {
  if (nm_ == 0 || tensions_.cwiseAbs().maxCoeff() == 0) return;
  ensurePaths(s);
  for (int i = 0; i < nm_; ++i) applyMuscleTension(matter(), s, path_states_[i], tensions_[i], bodyForces);
}

// ---------------------------------------------------------------------------
// Body actuators (OpenSim PointActuator::computeForce, TorqueActuator::computeForce)
// ---------------------------------------------------------------------------

namespace {

SimTK::Vec3 vec3(const models::Vec3& v) { return {v[0], v[1], v[2]}; }

// Adds actuator `a` at actuation `f` to the ground-frame body forces F.
void addBodyActuator(const Assembly& as, const SimTK::State& s, const models::BodyActuator& a, double f,
                     SimTK::Vector_<SimTK::SpatialVec>& F) {
  const std::string what = std::string(a.kind == models::BodyActuator::Kind::Point ? "PointActuator" : "TorqueActuator") +
                           " '" + a.name + "'";
  const SimTK::MobilizedBody& body = as.matter().getMobilizedBody(as.bodyIndex(a.body, what));
  SimTK::Vec3 dir = vec3(a.direction).normalize() * f;
  if (!a.force_is_global) dir = body.getBodyRotation(s) * dir;  // body frame -> ground
  if (a.kind == models::BodyActuator::Kind::Point) {
    SimTK::Vec3 p = vec3(a.point);
    if (a.point_is_global) p = body.findStationAtGroundPoint(s, p);
    body.applyForceToBodyPoint(s, p, dir, F);
  } else {
    body.applyBodyTorque(s, dir, F);
    if (!a.body_b.empty())
      as.matter().getMobilizedBody(as.bodyIndex(a.body_b, what)).applyBodyTorque(s, -dir, F);
  }
}

}  // namespace

Eigen::VectorXd Engine::bodyActuatorGeneralizedForce(const models::BodyActuator& a) const {
  SimTK::Vector_<SimTK::SpatialVec> F(matter().getNumBodies(), SimTK::SpatialVec(SimTK::Vec3(0), SimTK::Vec3(0)));
  addBodyActuator(*assembly_, state_, a, 1.0, F);
  SimTK::Vector f;
  matter().multiplyBySystemJacobianTranspose(state_, F, f);
  Eigen::VectorXd out(nc_);
  for (int j = 0; j < nc_; ++j) out[j] = f[assembly_->coordinates()[j].u_index];
  return out;
}

void Engine::setBodyActuatorForces(const std::vector<models::BodyActuator>& acts, const Eigen::VectorXd& actuation) {
  if (actuation.size() != static_cast<Eigen::Index>(acts.size()))
    throw InputError("Engine::setBodyActuatorForces: expected " + std::to_string(acts.size()) + " actuations, got " +
                     std::to_string(actuation.size()));
  SimTK::Vector_<SimTK::SpatialVec> F(matter().getNumBodies(), SimTK::SpatialVec(SimTK::Vec3(0), SimTK::Vec3(0)));
  if (external_) F += external_forces_;
  for (size_t k = 0; k < acts.size(); ++k) {
    if (!std::isfinite(actuation[k]))
      throw InputError("Engine::setBodyActuatorForces: non-finite actuation for '" + acts[k].name + "'");
    addBodyActuator(*assembly_, state_, acts[k], actuation[k], F);
  }
  discrete_->setAllBodyForces(state_, F);  // a discrete variable: invalidates Dynamics
  body_actuator_forces_ = true;
}

}  // namespace sinew::engine
