// OpenSim ExternalLoads as Simbody body forces (rules in
// sinew/engine/external_loads.hpp).
#include <sinew/engine/external_loads.hpp>

#include <sinew/engine/errors.hpp>

namespace sinew::engine {

ExternalLoadForces::ExternalLoadForces(const Assembly& assembly, const models::ExternalLoads& loads)
    : assembly_(assembly), loads_(loads) {
  const std::string src = loads.source_file.empty() ? std::string("external loads") : loads.source_file;
  for (const models::ExternalForce& f : loads_.forces) {
    const std::string what = src + ": ExternalForce '" + f.name + "' ";
    Applied a;
    a.body = assembly.bodyIndex(f.applied_to_body, what + "applied_to_body");
    a.force_frame = assembly.bodyIndex(f.force_expressed_in_body, what + "force_expressed_in_body");
    a.point_frame = f.specifiesPoint() ? assembly.bodyIndex(f.point_expressed_in_body, what + "point_expressed_in_body")
                                       : a.body;
    if (f.appliesForce() && f.force_columns[0] < 0)
      throw ModelError(what + "is not resolved (call ExternalLoads::resolve())");
    applied_.push_back(a);
  }
}

void ExternalLoadForces::addBodyForces(const SimTK::State& s, double t,
                                       SimTK::Vector_<SimTK::SpatialVec>& body_forces) const {
  const SimTK::SimbodyMatterSubsystem& matter = assembly_.matter();
  if (body_forces.size() != matter.getNumBodies()) {
    body_forces.resize(matter.getNumBodies());
    body_forces.setToZero();
  }
  for (size_t i = 0; i < loads_.forces.size(); ++i) {
    const models::ExternalForce& f = loads_.forces[i];
    if (!f.enabled) continue;
    const Applied& a = applied_[i];
    const models::ExternalLoadSample smp = loads_.sample(i, t);
    const SimTK::MobilizedBody& B = matter.getMobilizedBody(a.body);
    const SimTK::Rotation& R_GE = matter.getMobilizedBody(a.force_frame).getBodyRotation(s);
    if (f.appliesForce()) {
      const SimTK::Vec3 F_G = R_GE * toVec3(smp.force);
      SimTK::Vec3 p_G = B.getBodyOriginLocation(s);
      if (f.specifiesPoint()) p_G = matter.getMobilizedBody(a.point_frame).getBodyTransform(s) * toVec3(smp.point);
      const SimTK::Vec3 r = p_G - B.getBodyOriginLocation(s);
      body_forces[a.body] += SimTK::SpatialVec(r % F_G, F_G);
    }
    if (f.appliesTorque()) {
      body_forces[a.body] += SimTK::SpatialVec(R_GE * toVec3(smp.torque), SimTK::Vec3(0));
    }
  }
}

}  // namespace sinew::engine
