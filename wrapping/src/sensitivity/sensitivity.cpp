// Parameter sensitivities of converged NGV paths: length (envelope theorem) and
// length rate / moment arm (implicit differentiation of eps = 0, Scholz2015 Eq. 16,
// through the banded Jacobian of Eqs. 53-62). Derivation: docs/wrapping_sensitivity.md.
//
// Notation: path points pts = [O, P_0, Q_0, ..., P_{m-1}, Q_{m-1}, I]; straight
// segment s = 0..m joins A_s = pts[2s] and B_s = pts[2s+1], e_s = (B_s - A_s)/l_s.
//   L      = sum_s l_s + sum_k l_k                                   Eq. (74)
//   rho_j  = sum_s e_s . (V_{B_s}(B_s) - V_{A_s}(A_s))              Eq. (81)
// with V the rigid field of the body carrying the point (CoordinateRates j).
// Point gradients (Eqs. 59-62: de = (I - e e^T)(dB - dA)/l; e.(w x dB) = dB.(e x w)):
//   d rho/dB_s = (I - e e^T) dV / l + e x w_B,   d rho/dA_s = -(I - e e^T) dV / l - e x w_A.
#include <sinew/wrapping/errors.hpp>
#include "sensitivity_internal.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

extern "C" {
void dgbtrf_(const int* m, const int* n, const int* kl, const int* ku, double* ab, const int* ldab, int* ipiv,
             int* info);
void dgbtrs_(const char* trans, const int* n, const int* kl, const int* ku, const int* nrhs, const double* ab,
             const int* ldab, const int* ipiv, double* b, const int* ldb, int* info);
}

namespace sinew::wrapping {

const char* toString(ParameterKind k) {
  switch (k) {
    case ParameterKind::OriginPosition: return "origin_position";
    case ParameterKind::InsertionPosition: return "insertion_position";
    case ParameterKind::ObstacleTranslation: return "obstacle_translation";
    case ParameterKind::ObstacleRotation: return "obstacle_rotation";
    case ParameterKind::Radius: return "radius";
    case ParameterKind::Dimension: return "dimension";
  }
  return "unknown";
}

PathParameter PathParameter::origin(const Eigen::Vector3d& d, std::string n) {
  return {ParameterKind::OriginPosition, -1, d, std::move(n)};
}
PathParameter PathParameter::insertion(const Eigen::Vector3d& d, std::string n) {
  return {ParameterKind::InsertionPosition, -1, d, std::move(n)};
}
PathParameter PathParameter::translation(int i, const Eigen::Vector3d& d, std::string n) {
  return {ParameterKind::ObstacleTranslation, i, d, std::move(n)};
}
PathParameter PathParameter::rotation(int i, const Eigen::Vector3d& a, std::string n) {
  return {ParameterKind::ObstacleRotation, i, a, std::move(n)};
}
PathParameter PathParameter::radius(int i, std::string n) {
  return {ParameterKind::Radius, i, Eigen::Vector3d::Zero(), std::move(n)};
}
PathParameter PathParameter::dimension(int i, int index, std::string n) {
  return {ParameterKind::Dimension, i, Eigen::Vector3d::Zero(), std::move(n), index};
}

namespace {

using Vec3 = Eigen::Vector3d;

std::string paramLabel(const PathParameter& p, std::size_t j) {
  std::string s = "parameter " + std::to_string(j);
  if (!p.name.empty()) s += " ('" + p.name + "')";
  return s + " [" + toString(p.kind) + "]";
}

void validateInput(const PathProblem& pb, const WarmStart& warm, const std::vector<CoordinateRates>& coords,
                   const std::vector<PathParameter>& params) {
  const std::size_t n = pb.obstacles.size();
  if (!warm.valid || warm.geodesics.size() != n || warm.in_contact.size() != n)
    throw WrappingError("calcPathSensitivity: the warm start is not a solved path of this problem (" +
                                std::to_string(n) + " obstacles, warm start has " +
                                std::to_string(warm.in_contact.size()) + (warm.valid ? ")" : ", invalid)"));
  for (std::size_t i = 0; i < n; ++i)
    if (!pb.obstacles[i].surface)
      throw WrappingError("calcPathSensitivity: obstacle " + std::to_string(i) + " has no surface");
  for (std::size_t j = 0; j < coords.size(); ++j)
    if (coords[j].obstacles.size() != n)
      throw WrappingError("calcPathSensitivity: coordinate " + std::to_string(j) + " ('" + coords[j].name +
                                  "') has " + std::to_string(coords[j].obstacles.size()) +
                                  " obstacle velocity fields, expected " + std::to_string(n));
  for (std::size_t j = 0; j < params.size(); ++j) {
    const PathParameter& p = params[j];
    const bool obst = p.kind != ParameterKind::OriginPosition && p.kind != ParameterKind::InsertionPosition;
    if (obst && (p.obstacle < 0 || std::size_t(p.obstacle) >= n))
      throw WrappingError("calcPathSensitivity: " + paramLabel(p, j) + ": obstacle index " +
                                  std::to_string(p.obstacle) + " out of range [0, " + std::to_string(n) + ")");
    if (!p.direction_G.allFinite())
      throw WrappingError("calcPathSensitivity: " + paramLabel(p, j) + ": non-finite direction");
    if (p.kind == ParameterKind::Radius) {
      const Surface* s = pb.obstacles[std::size_t(p.obstacle)].surface.get();
      if (!dynamic_cast<const CylinderSurface*>(s) && !dynamic_cast<const SphereSurface*>(s))
        throw WrappingError("calcPathSensitivity: " + paramLabel(p, j) +
                                    ": Radius needs a sphere or cylinder, got '" + s->typeName() + "'");
    }
    if (p.kind == ParameterKind::Dimension)
      detail::checkDimensionSupported(*pb.obstacles[std::size_t(p.obstacle)].surface, p.index, paramLabel(p, j));
  }
}

struct Seg {
  Vec3 e;
  double l;
};

// Component of v orthogonal to e, divided by l: the map dB -> w.de of Eqs. (59)-(62).
inline Vec3 projected(const Vec3& v, const Seg& s) { return (v - v.dot(s.e) * s.e) / s.l; }

// ---------------------------------------------------------------------------
// calcPathSensitivity, phase by phase:
//   1. validate the input (validateInput);
//   2. evaluate the path: shoot the active geodesics, eps and J (Eqs. 16, 53-62),
//      path points and segments, L (Eq. 74);
//   3. rho (Eq. 81), its point gradients and d rho / d xi;
//   4. explicit variations per parameter: dL/dtheta, rho_theta, eps_theta;
//   5. implicit part: one banded LU of J, adjoint solve (and d xi / d theta);
//   6. finiteness checks and outputs.
// ---------------------------------------------------------------------------

// The path held by a warm start, evaluated once (the same evaluation as one
// Newton iteration).
struct EvaluatedPath {
  std::vector<int> active;  // active obstacles in path order
  std::vector<int> slot;    // per obstacle: its active index, or -1
  int m = 0;                // active contacts
  int n = 0;                // 4m natural coordinates xi
  std::vector<ngv::GeodesicState> geos;
  Eigen::VectorXd eps;      // path error, Eq. (16)
  ngv::BandMatrix J;        // d eps / d xi, Eqs. (53)-(62)
  int npts = 0;             // 2m + 2 path points
  std::vector<Vec3> pts;    // [O, P_0, Q_0, ..., I]
  std::vector<int> owner;   // -1 origin, -2 insertion, else obstacle index
  std::vector<Seg> seg;     // the m + 1 straight segments
};

// ---- Phase 2: evaluate the path ---------------------------------------------
// Active geodesics, shot once, with eps and J.
void shootActiveGeodesics(const PathProblem& pb, const WarmStart& warm, EvaluatedPath& path) {
  std::vector<int>& active = path.active;
  path.slot.assign(pb.obstacles.size(), -1);
  for (std::size_t i = 0; i < pb.obstacles.size(); ++i)
    if (warm.in_contact[i]) {
      path.slot[i] = int(active.size());
      active.push_back(int(i));
    }
  const int m = int(active.size()), n = 4 * m;
  path.m = m;
  path.n = n;
  path.geos.resize(static_cast<std::size_t>(m));
  for (int k = 0; k < m; ++k)
    ngv::evalGeodesic(pb.obstacles[std::size_t(active[std::size_t(k)])], warm.geodesics[std::size_t(active[std::size_t(k)])],
                      path.geos[std::size_t(k)]);
  path.eps = Eigen::VectorXd::Zero(n);
  path.J.resize(n, ngv::kLowerBand, ngv::kUpperBand);
  if (m > 0) ngv::evalPathError(pb.origin_G, pb.insertion_G, path.geos, m, path.eps, &path.J);
}

// Path points, their owners (whose fields move them), segments; returns L (Eq. 74).
double pathPointsAndLength(const PathProblem& pb, EvaluatedPath& path) {
  const int m = path.m;
  const int npts = 2 * m + 2;
  path.npts = npts;
  std::vector<Vec3>& pts = path.pts;
  std::vector<int>& owner = path.owner;
  pts.resize(static_cast<std::size_t>(npts));
  owner.resize(static_cast<std::size_t>(npts));
  pts[0] = pb.origin_G;
  owner[0] = -1;
  for (int k = 0; k < m; ++k) {
    pts[2 * std::size_t(k) + 1] = path.geos[std::size_t(k)].P.x;
    pts[2 * std::size_t(k) + 2] = path.geos[std::size_t(k)].Q.x;
    owner[2 * std::size_t(k) + 1] = owner[2 * std::size_t(k) + 2] = path.active[std::size_t(k)];
  }
  pts[std::size_t(npts - 1)] = pb.insertion_G;
  owner[std::size_t(npts - 1)] = -2;
  path.seg.resize(std::size_t(m) + 1);
  double L = 0;
  for (int s = 0; s <= m; ++s) {
    const Vec3 d = pts[2 * std::size_t(s) + 1] - pts[2 * std::size_t(s)];
    const double l = d.norm();
    path.seg[std::size_t(s)] = {l > 0 ? Vec3(d / l) : Vec3::Zero(), std::max(l, 1e-12)};
    L += l;
  }
  for (const auto& g : path.geos) L += g.ends.length;  // Eq. (74)
  return L;
}

// ---- Phase 3: rho and its derivatives -----------------------------------------
// rho_j (Eq. 81) and its gradient with respect to every path point (the point
// gradients of the file header, Eqs. 59-62).
void rateAndPointGradients(const EvaluatedPath& path, const std::vector<CoordinateRates>& coords,
                           Eigen::VectorXd& rho, std::vector<std::vector<Vec3>>& grad_rho) {
  const int nq = int(coords.size()), m = path.m;
  auto field = [&](int j, int who) -> const RigidVelocity& {
    const CoordinateRates& c = coords[std::size_t(j)];
    return who == -1 ? c.origin : who == -2 ? c.insertion : c.obstacles[std::size_t(who)];
  };
  rho = Eigen::VectorXd::Zero(nq);
  grad_rho.assign(std::size_t(nq), std::vector<Vec3>(std::size_t(path.npts), Vec3::Zero()));
  for (int j = 0; j < nq; ++j)
    for (int s = 0; s <= m; ++s) {
      const std::size_t a = 2 * std::size_t(s), b = a + 1;
      const RigidVelocity &FA = field(j, path.owner[a]), &FB = field(j, path.owner[b]);
      const Vec3 dV = FB.at(path.pts[b]) - FA.at(path.pts[a]);
      const Seg& sg = path.seg[std::size_t(s)];
      rho[j] += sg.e.dot(dV);
      const Vec3 pv = projected(dV, sg);
      grad_rho[std::size_t(j)][b] += pv + sg.e.cross(FB.w);
      grad_rho[std::size_t(j)][a] += -pv - sg.e.cross(FA.w);
    }
}

// d rho / d xi (n_q x 4m): natural variations move P_k by dP.x, Q_k by dQ.x.
Eigen::MatrixXd rateWrtNaturalCoordinates(const EvaluatedPath& path,
                                          const std::vector<std::vector<Vec3>>& grad_rho) {
  const int nq = int(grad_rho.size()), m = path.m;
  Eigen::MatrixXd rho_xi = Eigen::MatrixXd::Zero(nq, path.n);
  for (int j = 0; j < nq; ++j)
    for (int k = 0; k < m; ++k) {
      const ngv::GeodesicState& g = path.geos[std::size_t(k)];
      const Vec3& gP = grad_rho[std::size_t(j)][2 * std::size_t(k) + 1];
      const Vec3& gQ = grad_rho[std::size_t(j)][2 * std::size_t(k) + 2];
      for (int c = 0; c < 4; ++c) rho_xi(j, 4 * k + c) = gP.dot(g.dP.x.col(c)) + gQ.dot(g.dQ.x.col(c));
    }
  return rho_xi;
}

// ---- Phase 4: explicit variations per parameter ---------------------------------
// A parameter moves at most two path points (O, I, or P_k and Q_k), which touch
// only the geodesics next to them: O(1) work per parameter.
struct ExplicitMove {
  detail::TrihedronVariation tv;
  int k_var = -1;       // active geodesic whose trihedra move
  int q0 = 0, q1 = -1;  // moved points pts[q0..q1]
};

// The points parameter p moves (into dpts) and, for an obstacle parameter, the
// explicit variation of its geodesic's trihedra. Leaves q1 < q0 when nothing moves
// (an obstacle not in contact has no explicit dependence).
void explicitMove(const PathProblem& pb, const WarmStart& warm, const EvaluatedPath& path, const PathParameter& par,
                  std::size_t p, ExplicitMove& mv, std::vector<Vec3>& dpts) {
  detail::TrihedronVariation& tv = mv.tv;
  switch (par.kind) {
    case ParameterKind::OriginPosition:
      mv.q0 = mv.q1 = 0;
      dpts[0] = par.direction_G;
      break;
    case ParameterKind::InsertionPosition:
      mv.q0 = mv.q1 = path.npts - 1;
      dpts[std::size_t(mv.q0)] = par.direction_G;
      break;
    case ParameterKind::ObstacleTranslation:
    case ParameterKind::ObstacleRotation:
    case ParameterKind::Radius:
    case ParameterKind::Dimension: {
      mv.k_var = path.slot[std::size_t(par.obstacle)];
      if (mv.k_var < 0) break;  // not in contact: no explicit dependence
      const Obstacle& o = pb.obstacles[std::size_t(par.obstacle)];
      const ngv::GeodesicState& g = path.geos[std::size_t(mv.k_var)];
      if (par.kind == ParameterKind::Radius) {
        detail::radiusVariation(o, g, paramLabel(par, p), tv);
      } else if (par.kind == ParameterKind::Dimension) {
        detail::dimensionVariation(o, warm.geodesics[std::size_t(par.obstacle)], g, par.index, paramLabel(par, p), tv);
      } else {
        const bool tr = par.kind == ParameterKind::ObstacleTranslation;
        detail::rigidVariation(g, o.X_GS.translation(), tr ? par.direction_G : Vec3::Zero(),
                               tr ? Vec3::Zero() : par.direction_G, tv);
      }
      mv.q0 = 2 * mv.k_var + 1;
      mv.q1 = mv.q0 + 1;
      dpts[std::size_t(mv.q0)] = tv.xP;
      dpts[std::size_t(mv.q1)] = tv.xQ;
      break;
    }
  }
}

// L_theta (envelope theorem, geodesic coordinates fixed; returned) and rho_theta
// (column p of rho_th).
double explicitLengthAndRate(const EvaluatedPath& path, const std::vector<std::vector<Vec3>>& grad_rho,
                             const std::vector<Vec3>& dpts, const ExplicitMove& mv, int p, Eigen::MatrixXd& rho_th) {
  const int nq = int(grad_rho.size());
  double dL = mv.tv.dlength;
  for (int q = mv.q0; q <= mv.q1; ++q) {
    const Seg& sg = path.seg[std::size_t(q / 2)];
    dL += (q % 2 == 1 ? 1.0 : -1.0) * sg.e.dot(dpts[std::size_t(q)]);  // B_s odd, A_s even
    for (int j = 0; j < nq; ++j) rho_th(j, p) += grad_rho[std::size_t(j)][std::size_t(q)].dot(dpts[std::size_t(q)]);
  }
  return dL;
}

// eps_theta (column p of eps_th): Eq. (14) differentiated with the explicit moves
// (Eqs. 59-62 for de), on the geodesics whose segments end at a moved point.
void explicitPathError(const EvaluatedPath& path, const std::vector<Vec3>& dpts, const ExplicitMove& mv, int p,
                       Eigen::MatrixXd& eps_th) {
  const detail::TrihedronVariation& tv = mv.tv;
  const int k_lo = std::max(0, mv.q0 / 2 - 1), k_hi = std::min(path.m - 1, mv.q1 / 2);
  for (int k = k_lo; k <= k_hi; ++k) {
    const ngv::GeodesicState& g = path.geos[std::size_t(k)];
    const Seg &si = path.seg[std::size_t(k)], &so = path.seg[std::size_t(k) + 1];
    const Vec3 dei = projected(dpts[2 * std::size_t(k) + 1] - dpts[2 * std::size_t(k)], si);
    const Vec3 deo = projected(dpts[2 * std::size_t(k) + 3] - dpts[2 * std::size_t(k) + 2], so);
    const bool own = k == mv.k_var;
    eps_th(4 * k + 0, p) = dei.dot(g.P.N) + (own ? si.e.dot(tv.NP) : 0.0);
    eps_th(4 * k + 1, p) = dei.dot(g.P.B) + (own ? si.e.dot(tv.BP) : 0.0);
    eps_th(4 * k + 2, p) = deo.dot(g.Q.N) + (own ? so.e.dot(tv.NQ) : 0.0);
    eps_th(4 * k + 3, p) = deo.dot(g.Q.B) + (own ? so.e.dot(tv.BQ) : 0.0);
  }
}

// Explicit variations of every parameter: eps_th (4m x P), rho_th (n_q x P) and
// out.dlength (1 x P).
void explicitVariations(const PathProblem& pb, const WarmStart& warm, const EvaluatedPath& path,
                        const std::vector<PathParameter>& params, const std::vector<std::vector<Vec3>>& grad_rho,
                        Eigen::MatrixXd& eps_th, Eigen::MatrixXd& rho_th, PathSensitivity& out) {
  const int nq = int(grad_rho.size()), np = int(params.size());
  eps_th = Eigen::MatrixXd::Zero(path.n, np);
  rho_th = Eigen::MatrixXd::Zero(nq, np);
  out.dlength = Eigen::RowVectorXd::Zero(np);
  std::vector<Vec3> dpts(static_cast<std::size_t>(path.npts), Vec3::Zero());
  for (int p = 0; p < np; ++p) {
    ExplicitMove mv;
    explicitMove(pb, warm, path, params[std::size_t(p)], std::size_t(p), mv, dpts);
    if (mv.q1 < mv.q0) continue;  // obstacle not in contact: zero column
    out.dlength[p] = explicitLengthAndRate(path, grad_rho, dpts, mv, p, rho_th);
    explicitPathError(path, dpts, mv, p, eps_th);
    for (int q = mv.q0; q <= mv.q1; ++q) dpts[std::size_t(q)].setZero();
  }
}

// ---- Phase 5: implicit part ------------------------------------------------------
// One banded LU of J (LAPACK dgbtrf):
//   d rho/d theta = rho_theta + rho_xi dxi/dtheta,  J dxi/dtheta = -eps_theta,
// evaluated in adjoint form, J^T Lambda = rho_xi^T (n_q solves instead of P):
//   d rho/d theta = rho_theta - Lambda^T eps_theta.
// Fills lambda (4m x n_q) and, if opt.want_dxi, dxi (4m x P); on a singular or
// non-finite solve both are zeroed and out.ok / out.message say so.
void solveImplicit(const ngv::BandMatrix& J, const Eigen::MatrixXd& rho_xi, const Eigen::MatrixXd& eps_th,
                   const SensitivityOptions& opt, Eigen::MatrixXd& lambda, Eigen::MatrixXd& dxi,
                   PathSensitivity& out) {
  const int n = int(eps_th.rows()), nq = int(rho_xi.rows()), np = int(eps_th.cols());
  const int kl = J.lower(), ku = J.upper(), ldab = 2 * kl + ku + 1;
  std::vector<double> ab(std::size_t(ldab) * std::size_t(n), 0.0);
  for (int c = 0; c < n; ++c)
    for (int r = std::max(0, c - ku); r <= std::min(n - 1, c + kl); ++r)
      ab[std::size_t(kl + ku + r - c) + std::size_t(c) * std::size_t(ldab)] = J.at(r, c);
  std::vector<int> ipiv(static_cast<std::size_t>(n));
  int info = 0;
  dgbtrf_(&n, &n, &kl, &ku, ab.data(), &ldab, ipiv.data(), &info);
  if (info == 0 && nq > 0) {
    lambda = rho_xi.transpose();
    const char trans = 'T';
    dgbtrs_(&trans, &n, &kl, &ku, &nq, ab.data(), &ldab, ipiv.data(), lambda.data(), &n, &info);
  }
  if (info == 0 && opt.want_dxi) {
    dxi = -eps_th;
    const char trans = 'N';
    dgbtrs_(&trans, &n, &kl, &ku, &np, ab.data(), &ldab, ipiv.data(), dxi.data(), &n, &info);
  }
  if (info != 0 || !lambda.allFinite() || (opt.want_dxi && !dxi.allFinite())) {
    out.ok = false;
    out.message = "singular path-error Jacobian (contact at a switching boundary?): implicit term dropped";
    lambda.setZero();
    dxi.setZero(n, np);
  }
}

// ---- Phase 6: checks and outputs -------------------------------------------------
// dmoment_arm = -(rho_theta - Lambda^T eps_theta); never non-finite.
void finishOutputs(double L, const Eigen::VectorXd& rho, const Eigen::MatrixXd& rho_th, const Eigen::MatrixXd& lambda,
                   const Eigen::MatrixXd& eps_th, const Eigen::MatrixXd& dxi, const SensitivityOptions& opt,
                   PathSensitivity& out) {
  const int nq = int(rho_th.rows()), np = int(rho_th.cols()), n = int(eps_th.rows());
  if (!std::isfinite(L) || !rho.allFinite()) {
    out.ok = false;
    out.message = "non-finite path quantities";
  }
  out.dmoment_arm = -(rho_th - lambda.transpose() * eps_th);
  if (!out.dmoment_arm.allFinite() || !out.dlength.allFinite()) {
    out.ok = false;
    out.message = "non-finite derivative (degenerate path)";
    out.dmoment_arm.setZero(nq, np);
    out.dlength.setZero(np);
  }
  if (opt.want_dxi) out.dxi = dxi.size() ? dxi : Eigen::MatrixXd::Zero(n, np);
}

}  // namespace

PathSensitivity calcPathSensitivity(const PathProblem& pb, const WarmStart& warm,
                                    const std::vector<CoordinateRates>& coords,
                                    const std::vector<PathParameter>& params, const SensitivityOptions& opt) {
  validateInput(pb, warm, coords, params);                        // phase 1
  const int nq = int(coords.size()), np = int(params.size());

  EvaluatedPath path;                                             // phase 2
  shootActiveGeodesics(pb, warm, path);
  PathSensitivity out;
  out.active_contacts = path.m;
  out.path_error = path.n == 0 ? 0.0 : path.eps.lpNorm<Eigen::Infinity>();
  const double L = pathPointsAndLength(pb, path);
  out.length = L;

  Eigen::VectorXd rho;                                            // phase 3
  std::vector<std::vector<Vec3>> grad_rho;
  rateAndPointGradients(path, coords, rho, grad_rho);
  out.moment_arm = -rho;
  const Eigen::MatrixXd rho_xi = rateWrtNaturalCoordinates(path, grad_rho);

  Eigen::MatrixXd eps_th, rho_th;                                 // phase 4
  explicitVariations(pb, warm, path, params, grad_rho, eps_th, rho_th, out);

  Eigen::MatrixXd lambda = Eigen::MatrixXd::Zero(path.n, nq), dxi;  // phase 5
  out.ok = true;
  if (path.n > 0 && np > 0) solveImplicit(path.J, rho_xi, eps_th, opt, lambda, dxi, out);

  finishOutputs(L, rho, rho_th, lambda, eps_th, dxi, opt, out);  // phase 6
  return out;
}

}  // namespace sinew::wrapping
