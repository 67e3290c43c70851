// SO problem set-up from a model description and rigid-tendon muscle forces
// (see static_optimization.hpp).
#include <cmath>
#include <string>

#include "sinew/engine/static_optimization.hpp"

namespace sinew::engine {

SOProblem makeSOProblem(const models::Model& model, const std::vector<std::string>& coordinate_names,
                        const std::vector<models::CoordinateActuator>& reserves, double exponent) {
  SOProblem pb;
  pb.coordinate_names = coordinate_names;
  pb.exponent = exponent;
  const int nm = static_cast<int>(model.muscles.size());
  pb.a_min.resize(nm);
  pb.a_max.resize(nm);
  for (int i = 0; i < nm; ++i) {
    const models::Muscle& m = model.muscles[i];
    if (!m.applies_force)
      throw SOInputError(model.source_file + ": muscle '" + m.name +
                         "' has appliesForce false; static optimization expects force-applying muscles only");
    pb.muscle_names.push_back(m.name);
    pb.a_min[i] = m.min_control;  // OpenSim SO: activation bounds are the actuator's control bounds
    pb.a_max[i] = m.max_control;
  }
  pb.reserves = resolveReserves(reserves, coordinate_names, true);
  return pb;
}

std::vector<Reserve> resolveReserves(const std::vector<models::CoordinateActuator>& reserves,
                                     const std::vector<std::string>& coordinate_names, bool skip_disabled) {
  std::vector<Reserve> out;
  for (const models::CoordinateActuator& a : reserves) {
    if (skip_disabled && !a.applies_force) continue;
    int j = -1;
    for (size_t c = 0; c < coordinate_names.size(); ++c)
      if (coordinate_names[c] == a.coordinate) j = static_cast<int>(c);
    if (j < 0) {
      std::string known;
      for (const auto& n : coordinate_names) known += (known.empty() ? "" : ", ") + n;
      throw SOInputError("reserve actuator '" + a.name + "': unknown coordinate '" + a.coordinate +
                         "' (model coordinates: " + known + ")");
    }
    Reserve r;
    r.name = a.name;
    r.coordinate = j;
    r.optimal_force = a.optimal_force;
    r.min_control = a.min_control;
    r.max_control = a.max_control;
    out.push_back(r);
  }
  return out;
}

namespace {

muscles::RigidTendonForces forcesOf(const muscles::ThelenParams& p, double l, double v, bool flv) {
  return muscles::calcRigidTendonForces(p, l, v, flv);
}
muscles::RigidTendonForces forcesOf(const muscles::RigidTendonMuscle& m, double l, double v, bool flv) {
  return m.calcRigidTendonForces(l, v, flv);
}

template <class MuscleList>
void setSOMuscleForcesOf(const MuscleList& muscles, const std::vector<std::string>& muscle_names,
                         const Eigen::VectorXd& lengths, const Eigen::VectorXd& speeds,
                         const SOMuscleForceOptions& options, SOFrame& frame) {
  const int nm = static_cast<int>(muscles.size());
  if (static_cast<int>(muscle_names.size()) != nm || lengths.size() != nm || speeds.size() != nm)
    throw SOInputError("static optimization muscle forces: expected " + std::to_string(nm) +
                       " names, lengths and speeds, got " + std::to_string(muscle_names.size()) + ", " +
                       std::to_string(lengths.size()) + ", " + std::to_string(speeds.size()));
  frame.f_active.resize(nm);
  frame.f_passive.resize(nm);
  const bool flv = options.criterion == SOCriterion::Physiological;
  for (int i = 0; i < nm; ++i) {
    if (!std::isfinite(lengths[i]) || !std::isfinite(speeds[i]) || lengths[i] <= 0)
      throw SOInputError("static optimization at t = " + std::to_string(frame.time) + " s: muscle '" +
                         muscle_names[i] + "' has musculotendon length " + std::to_string(lengths[i]) +
                         " m and speed " + std::to_string(speeds[i]) + " m/s (expected finite, length > 0)");
    // Thelen: RS2020 Eqs. (20)-(21), rigid tendon, constant-width pennation;
    // Millard: the same with its curves (muscles/millard2012.hpp).
    const muscles::RigidTendonForces f = forcesOf(muscles[i], lengths[i], speeds[i], flv);
    frame.f_active[i] = f.active_per_activation;
    frame.f_passive[i] = options.passive ? f.passive : 0.0;
  }
}

}  // namespace

void setSOMuscleForces(const std::vector<muscles::ThelenParams>& muscles,
                       const std::vector<std::string>& muscle_names, const Eigen::VectorXd& lengths,
                       const Eigen::VectorXd& speeds, const SOMuscleForceOptions& options, SOFrame& frame) {
  setSOMuscleForcesOf(muscles, muscle_names, lengths, speeds, options, frame);
}

void setSOMuscleForces(const std::vector<muscles::RigidTendonMuscle>& muscles,
                       const std::vector<std::string>& muscle_names, const Eigen::VectorXd& lengths,
                       const Eigen::VectorXd& speeds, const SOMuscleForceOptions& options, SOFrame& frame) {
  setSOMuscleForcesOf(muscles, muscle_names, lengths, speeds, options, frame);
}

std::vector<muscles::RigidTendonMuscle> rigidTendonMuscles(const models::Model& model) {
  std::vector<muscles::RigidTendonMuscle> out;
  out.reserve(model.muscles.size());
  for (const models::Muscle& m : model.muscles)
    out.push_back(muscles::rigidTendonMuscleFrom(m.params, m.type == models::MuscleType::Millard2012Equilibrium,
                                                 m.name));
  return out;
}

}  // namespace sinew::engine
