// Explicit parameter variations of boundary trihedra (geodesic coordinates fixed):
// the eps_theta blocks of the implicit derivative (docs/wrapping_sensitivity.md Sec. 2).
//
// Pose parameters: the geodesic is held fixed in S (p_S, t_S, length), so it moves
// rigidly with S: dx = dp + dphi x (x - o), dN = dphi x N, dB = dphi x B.
//
// Radius of a cylinder (axis z of S): coordinates (phi_P, z_P, psi, l) held fixed,
// t_P = alpha e_phi + beta e_z with (alpha, beta) = (cos psi, sin psi). The helix
// (cylinder.cpp) has phi_Q = phi_P + alpha l / R, z_Q = z_P + beta l, so per unit R:
//   dx_P = N_P,  dN_P = 0,  dB_P = 0
//   dphi_Q/dR = -alpha l / R^2
//   dx_Q = N_Q - (alpha l / R) e_phi,Q,  dN_Q = -(alpha l / R^2) e_phi,Q,
//   dB_Q = beta de_phi,Q = (alpha beta l / R^2) N_Q          (B = beta e_phi - alpha e_z)
// Radius of a sphere: coordinates (p_S / R, t_S, l) held fixed; with c = cos(l/R),
// s = sin(l/R), Q = R (c N_P + s t_P), N_Q = c N_P + s t_P, t_Q = c t_P - s N_P:
//   dx_P = N_P, dN_P = dB_P = 0,  dx_Q = N_Q - (l/R) t_Q,  dN_Q = -(l/R^2) t_Q,  dB_Q = 0.
#include <sinew/wrapping/errors.hpp>
#include "sensitivity_internal.hpp"

#include <stdexcept>
#include <string>

namespace sinew::wrapping::detail {

void rigidVariation(const ngv::GeodesicState& g, const Eigen::Vector3d& o_G, const Eigen::Vector3d& dp_G,
                    const Eigen::Vector3d& dphi_G, TrihedronVariation& out) {
  out.xP = dp_G + dphi_G.cross(g.P.x - o_G);
  out.NP = dphi_G.cross(g.P.N);
  out.BP = dphi_G.cross(g.P.B);
  out.xQ = dp_G + dphi_G.cross(g.Q.x - o_G);
  out.NQ = dphi_G.cross(g.Q.N);
  out.BQ = dphi_G.cross(g.Q.B);
  out.dlength = 0;
}

void radiusVariation(const Obstacle& o, const ngv::GeodesicState& g, const std::string& who,
                     TrihedronVariation& out) {
  const GeodesicEnds& e = g.ends;  // in S
  const Eigen::Matrix3d& R_GS = o.X_GS.linear();
  const double l = e.length;
  out = TrihedronVariation{};
  if (const auto* cyl = dynamic_cast<const CylinderSurface*>(o.surface.get())) {
    const double R = cyl->radius();
    const Eigen::Vector3d ephiP(-e.P.N.y(), e.P.N.x(), 0.0);
    const Eigen::Vector3d ephiQ(-e.Q.N.y(), e.Q.N.x(), 0.0);
    const double alpha = e.P.t.dot(ephiP), beta = e.P.t.z();
    out.xP = R_GS * e.P.N;
    out.xQ = R_GS * (e.Q.N - (alpha * l / R) * ephiQ);
    out.NQ = R_GS * (-(alpha * l / (R * R)) * ephiQ);
    out.BQ = R_GS * ((alpha * beta * l / (R * R)) * e.Q.N);
    return;
  }
  if (const auto* sph = dynamic_cast<const SphereSurface*>(o.surface.get())) {
    const double R = sph->radius();
    out.xP = R_GS * e.P.N;
    out.xQ = R_GS * (e.Q.N - (l / R) * e.Q.t);
    out.NQ = R_GS * (-(l / (R * R)) * e.Q.t);
    return;
  }
  throw WrappingError("calcPathSensitivity: " + who + ": a Radius parameter needs a sphere or cylinder, got '" +
                              o.surface->typeName() + "'");
}

}  // namespace sinew::wrapping::detail
