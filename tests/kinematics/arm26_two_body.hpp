// arm26 (OpenSim 4 file) as a hand-built two-body Simbody system for the
// kinematics tests: numbers from docs/arm26_model.md §2–4 (base welded at (0, 0.8, 0),
// gravity −9.8066 m/s² in y, shoulder and elbow pins about their file axes).
// The engine's .osim assembly is tested elsewhere; this is an independent oracle.
#pragma once

#include <Simbody.h>

namespace sinew::testing {

struct Arm26TwoBody {
  SimTK::MultibodySystem system;
  SimTK::SimbodyMatterSubsystem matter{system};
  SimTK::GeneralForceSubsystem forces{system};
  SimTK::Force::Gravity gravity{forces, matter, SimTK::Vec3(0, -9.8066, 0)};
  SimTK::MobilizedBody::Pin humerus;
  SimTK::MobilizedBody::Pin ulna;

  static SimTK::MassProperties massProps(double m, const SimTK::Vec3& com,
                                         const SimTK::Vec3& I_com) {
    const SimTK::Inertia I(I_com);  // about the COM, body axes
    return SimTK::MassProperties(m, com, I.shiftFromMassCenter(com, m));
  }
  // Pin frame whose z axis is `axis` (parent offset frame = child frame at q = 0).
  static SimTK::Rotation zAlong(const SimTK::Vec3& axis) {
    return SimTK::Rotation(SimTK::UnitVec3(axis), SimTK::ZAxis);
  }

  Arm26TwoBody()
      : humerus(matter.Ground(),
                SimTK::Transform(zAlong({-0.05889802, 0.0023, 0.99826136}),
                                 SimTK::Vec3(0, 0.8, 0) + SimTK::Vec3(-0.017545, -0.007, 0.17)),
                SimTK::Body::Rigid(massProps(1.864572, {0, -0.180496, 0}, {0.01481, 0.004551, 0.013193})),
                SimTK::Transform(zAlong({-0.05889802, 0.0023, 0.99826136}), SimTK::Vec3(0))),
        ulna(humerus,
             SimTK::Transform(zAlong({0.04940001, 0.03660001, 0.99810825}),
                              SimTK::Vec3(0.0061, -0.2904, -0.0123)),
             SimTK::Body::Rigid(massProps(1.534315, {0, -0.181479, 0}, {0.019281, 0.001571, 0.020062})),
             SimTK::Transform(zAlong({0.04940001, 0.03660001, 0.99810825}), SimTK::Vec3(0))) {}

  // Sets q = (shoulder, elbow), u likewise, and realizes to `stage`.
  void set(SimTK::State& s, const double q[2], const double u[2], SimTK::Stage stage) const {
    humerus.setOneQ(s, 0, q[0]);
    ulna.setOneQ(s, 0, q[1]);
    humerus.setOneU(s, 0, u[0]);
    ulna.setOneU(s, 0, u[1]);
    system.realize(s, stage);
  }
};

}  // namespace sinew::testing
