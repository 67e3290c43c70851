// OpenSim ExternalLoads (sinew/models/external_loads.hpp) applied to the Simbody
// system of an Assembly as body spatial forces, as OpenSim's
// ExternalForce::implProduceForces does:
//   F_G   = R_GE f(t)                  (E = force_expressed_in_body)
//   p     = X_GP p(t)                  (P = point_expressed_in_body; no point
//                                       identifier: the applied body's origin)
//   T_G   = R_GE torque(t)             (the torque uses force_expressed_in_body too)
// applied to `applied_to_body` B: Simbody spatial force (moment about B's
// origin, force), both in ground: (T_G + (p - o_B) x F_G, F_G).
//
// Points expressed in ground: OpenSim's tools up to 4.1 re-expressed them in
// the applied body using the ExternalLoads' external_loads_model_kinematics_file
// low-pass filtered at lowpass_cutoff_frequency_for_load_kinematics
// (ExternalLoads::transformPointsExpressedInGroundToAppliedBodies), so the point
// then moved with the body; OpenSim >= 4.2 ignores that file. When the analysed
// kinematics are those load kinematics (same motion, same filter), the
// re-expressed point is at the measured ground point at every data time, so
// applying the ground point directly, as Sinew does, is what matters (the two
// differ only between data rows and when other kinematics are analysed).
#pragma once

#include <sinew/engine/assembly.hpp>
#include <sinew/models/external_loads.hpp>

#include <Simbody.h>

#include <vector>

namespace sinew::engine {

class ExternalLoadForces {
 public:
  /// Copies `loads` (must be resolved: readExternalLoads or loads.resolve()).
  /// Throws ModelError naming the force and property for a body the assembly
  /// does not have.
  ExternalLoadForces(const Assembly& assembly, const models::ExternalLoads& loads);

  /// Adds every enabled force at time t to `body_forces` (one SpatialVec per
  /// mobilized body, ground frame, moment about the body origin; resized and
  /// zeroed if it has the wrong size). `s` realized to Position.
  void addBodyForces(const SimTK::State& s, double t, SimTK::Vector_<SimTK::SpatialVec>& body_forces) const;

  const models::ExternalLoads& loads() const { return loads_; }

 private:
  struct Applied {
    SimTK::MobilizedBodyIndex body, force_frame, point_frame;
  };
  const Assembly& assembly_;
  models::ExternalLoads loads_;
  std::vector<Applied> applied_;  // per loads_.forces
};

}  // namespace sinew::engine
