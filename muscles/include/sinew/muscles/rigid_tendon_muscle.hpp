// One muscle of either curve family for the rigid-tendon computations (static
// optimization, muscle analysis): Thelen 2003 (thelen2003.hpp, for
// Thelen2003Muscle and Thelen2003Muscle_Deprecated) or Millard 2012
// (millard2012.hpp, for Millard2012EquilibriumMuscle with its curves built once).
#pragma once

#include <sinew/muscles/millard2012.hpp>
#include <sinew/muscles/thelen2003.hpp>

#include <string>
#include <variant>

namespace sinew::muscles {

class RigidTendonMuscle {
 public:
  /// Thelen 2003 curves (implicit: a ThelenParams is such a muscle).
  RigidTendonMuscle(const ThelenParams& p) : m_(p) {}  // NOLINT(google-explicit-constructor)
  /// Millard 2012 curves; throws MuscleParameterError naming `name` (see Millard2012Muscle).
  RigidTendonMuscle(const MillardParams& p, const std::string& name) : m_(Millard2012Muscle(p, name)) {}

  bool isMillard() const { return std::holds_alternative<Millard2012Muscle>(m_); }
  /// Null unless the muscle has that family.
  const ThelenParams* thelen() const { return std::get_if<ThelenParams>(&m_); }
  const Millard2012Muscle* millard() const { return std::get_if<Millard2012Muscle>(&m_); }

  RigidTendonKinematics calcRigidTendonKinematics(double mt_length, double mt_speed) const {
    if (const auto* t = thelen()) return muscles::calcRigidTendonKinematics(*t, mt_length, mt_speed);
    return millard()->calcRigidTendonKinematics(mt_length, mt_speed);
  }
  RigidTendonForces calcRigidTendonForces(double mt_length, double mt_speed, bool force_length_velocity = true) const {
    if (const auto* t = thelen()) return muscles::calcRigidTendonForces(*t, mt_length, mt_speed, force_length_velocity);
    return millard()->calcRigidTendonForces(mt_length, mt_speed, force_length_velocity);
  }

 private:
  std::variant<ThelenParams, Millard2012Muscle> m_;
};

/// The family a muscle of sinew::models::Muscle's shape uses: Millard 2012
/// curves for `millard` true (MuscleType::Millard2012Equilibrium), else Thelen
/// 2003 — its parameters copied from `params` (a models::MuscleParams).
template <class P>
RigidTendonMuscle rigidTendonMuscleFrom(const P& params, bool millard, const std::string& name) {
  if (millard) return RigidTendonMuscle(millardParamsFrom(params), name);
  return RigidTendonMuscle(thelenParamsFrom(params));
}

}  // namespace sinew::muscles
