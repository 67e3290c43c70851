// Damped Newton iteration of the NGV method (Scholz2015 Secs. 4.3 and 6).
#include "workspace.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/Cholesky>

namespace sinew::wrapping::detail {

void WorkspaceDeleter::operator()(Workspace* w) const { delete w; }

void Workspace::reserve(int n) {
  const std::size_t un = std::size_t(n);
  active.reserve(un);
  if (params.size() < un) {
    params.resize(un);
    trial.resize(un);
    geos.resize(un);
    geos_trial.resize(un);
    events.resize(un);
  }
  if (eps.size() < 4 * n) {
    eps.setZero(4 * n);
    eps_trial.setZero(4 * n);
    dxi.setZero(4 * n);
  }
  J.resize(4 * n, ngv::kLowerBand, ngv::kUpperBand);
  J_trial.resize(4 * n, ngv::kLowerBand, ngv::kUpperBand);
}

namespace {
// A pinned end (an end point E on the surface of the first / last active contact,
// path_solve_steps.cpp "End points on a surface"): the segment E -> P (or Q -> E)
// has zero length at the solution, so its direction, and the conditions
// e . N = e . B = 0 at that end (Scholz2015 Eq. 14), are undefined there. They are
// replaced by the boundary point's tangential offset from E, scaled to be
// dimensionless like the direction cosines:
//   eps = [(X - E) . t, (X - E) . B] / scale,  X = P (or Q),
//   d eps / d xi = [t^T dX + (X - E)^T dt, B^T dX + (X - E)^T dB] / scale,
// with dX, dN, dB of Scholz2015 Eqs. (40)-(41), (51)-(52) and dt = dN x B + N x dB
// (t = N x B). Only the contact's own block changes (no coupling: E is fixed).
void pinEnd(const Trihedron& X, const ngv::BoundaryDerivatives& dX, const Eigen::Vector3d& E, double scale,
            int row, int col, Eigen::VectorXd& eps, ngv::BandMatrix* J) {
  const Eigen::Vector3d r = X.x - E;
  const Eigen::Vector3d t = X.N.cross(X.B);
  eps[row] = r.dot(t) / scale;
  eps[row + 1] = r.dot(X.B) / scale;
  if (!J) return;
  for (int j = 0; j < 4; ++j) {
    const Eigen::Vector3d dt = dX.N.col(j).cross(X.B) + X.N.cross(dX.B.col(j));
    J->at(row, col + j) = (t.dot(dX.x.col(j)) + r.dot(dt)) / scale;
    J->at(row + 1, col + j) = (X.B.dot(dX.x.col(j)) + r.dot(dX.B.col(j))) / scale;
  }
}
}  // namespace

bool evaluate(const PathProblem& pb, Workspace& ws, bool trial, bool with_jacobian) {
  const int m = ws.m();
  auto& params = trial ? ws.trial : ws.params;
  auto& geos = trial ? ws.geos_trial : ws.geos;
  auto& eps = trial ? ws.eps_trial : ws.eps;
  auto& J = trial ? ws.J_trial : ws.J;
  for (int k = 0; k < m; ++k)
    ngv::evalGeodesic(pb.obstacles[std::size_t(ws.active[std::size_t(k)])], params[std::size_t(k)],
                      geos[std::size_t(k)]);
  J.resize(4 * m, ngv::kLowerBand, ngv::kUpperBand);  // no allocation: capacity reserved
  ngv::evalPathError(pb.origin_G, pb.insertion_G, geos, m, eps, with_jacobian ? &J : nullptr);
  if (m > 0 && ws.pinnedStart())
    pinEnd(geos[0].P, geos[0].dP, pb.origin_G, ws.pin_scale, 0, 0, eps, with_jacobian ? &J : nullptr);
  if (m > 0 && ws.pinnedEnd()) {
    const int r0 = 4 * (m - 1);
    pinEnd(geos[std::size_t(m - 1)].Q, geos[std::size_t(m - 1)].dQ, pb.insertion_G, ws.pin_scale, r0 + 2, r0, eps,
           with_jacobian ? &J : nullptr);
  }
  return eps.head(4 * m).allFinite();
}

namespace {
double infNorm(const Eigen::VectorXd& v, int n) { return n == 0 ? 0.0 : v.head(n).lpNorm<Eigen::Infinity>(); }
}  // namespace

namespace {
// One Levenberg-Marquardt step on 1/2 |eps|^2 from ws.params (J, eps current):
// (J^T J + mu I) d = -J^T eps with mu raised until the merit decreases. On success
// the trial becomes current (with its Jacobian) and merit is updated.
bool levenbergMarquardtStep(const PathProblem& pb, Workspace& ws, double& merit) {
  const int m = ws.m(), n = 4 * m;
  constexpr int kMaxDense = 100;  // unknowns; beyond this the fallback is skipped
  if (n > kMaxDense) return false;
  const Eigen::MatrixXd Jd = ws.J.toDense();
  const Eigen::VectorXd g = Jd.transpose() * ws.eps.head(n);
  const Eigen::MatrixXd H = Jd.transpose() * Jd;
  double mu = 1e-4 * std::max(H.diagonal().maxCoeff(), 1e-12);
  for (int attempt = 0; attempt < 12; ++attempt, mu *= 10) {
    const Eigen::VectorXd d = -(H + mu * Eigen::MatrixXd::Identity(n, n)).ldlt().solve(g);
    if (!d.allFinite()) continue;
    for (int k = 0; k < m; ++k) {
      ws.trial[std::size_t(k)] = ws.params[std::size_t(k)];
      pb.obstacles[std::size_t(ws.active[std::size_t(k)])].surface->applyCorrection(ws.trial[std::size_t(k)],
                                                                                   d.segment<4>(4 * k));
    }
    if (!evaluate(pb, ws, true, true)) continue;
    const double merit_trial = ws.eps_trial.head(n).squaredNorm();
    if (merit_trial < merit) {
      merit = merit_trial;
      std::swap(ws.params, ws.trial);
      std::swap(ws.geos, ws.geos_trial);
      std::swap(ws.eps, ws.eps_trial);
      std::swap(ws.J, ws.J_trial);
      return true;
    }
  }
  return false;
}
}  // namespace

NewtonOutcome runNewton(const PathProblem& pb, Workspace& ws, int max_iterations,
                        const SolverOptions& opt) {
  NewtonOutcome out;
  const int m = ws.m();
  const int n = 4 * m;
  if (m == 0) {
    out.converged = true;
    return out;
  }
  if (!evaluate(pb, ws, false, true)) {
    out.stalled = true;
    out.error = INFINITY;
    return out;
  }
  double err = infNorm(ws.eps, n);
  double merit = ws.eps.head(n).squaredNorm();
  constexpr int kMaxHalvings = 12;
  constexpr double kMaxAngleStep = 0.5;  // [rad]
  const double max_len_step = 0.25 * (pb.insertion_G - pb.origin_G).norm() + 1e-12;
  while (err > opt.tolerance && out.iterations < max_iterations) {
    ++out.iterations;
    // Scholz2015 Eq. (63): d xi = -J^{-1} eps, banded LU (LAPACK dgbsv).
    ws.dxi.head(n) = -ws.eps.head(n);
    if (!ws.J.solveInPlace(ws.dxi.data()) || !ws.dxi.head(n).allFinite()) {
      out.stalled = true;
      break;
    }
    // Step limit (trust region): no length-like correction larger than a quarter
    // of the O-I distance, no rotation beyond 0.5 rad; never active near a solution.
    double big_len = 0, big_ang = 0;
    for (int k = 0; k < m; ++k) {
      const auto d = ws.dxi.segment<4>(4 * k);
      big_len = std::max({big_len, std::abs(d[0]), std::abs(d[1]), std::abs(d[3])});
      big_ang = std::max(big_ang, std::abs(d[2]));
    }
    double alpha = 1.0;
    if (big_len > max_len_step) alpha = std::min(alpha, max_len_step / big_len);
    if (big_ang > kMaxAngleStep) alpha = std::min(alpha, kMaxAngleStep / big_ang);
    bool accepted = false;
    for (int h = 0; h <= kMaxHalvings; ++h) {
      for (int k = 0; k < m; ++k) {
        ws.trial[std::size_t(k)] = ws.params[std::size_t(k)];
        const Eigen::Vector4d d = alpha * ws.dxi.segment<4>(4 * k);
        // Scholz2015 Eqs. (64)-(73): natural corrections -> new geodesic parameters.
        pb.obstacles[std::size_t(ws.active[std::size_t(k)])].surface->applyCorrection(
            ws.trial[std::size_t(k)], d);
      }
      // The Jacobian at the trial point is needed only if another iteration may follow.
      const bool finite = evaluate(pb, ws, true, out.iterations < max_iterations);
      const double merit_trial = finite ? ws.eps_trial.head(n).squaredNorm() : INFINITY;
      // Accept a decrease of the merit 1/2 |eps|^2; at round-off level accept the
      // full step regardless (no decrease is measurable there).
      const bool roundoff = h == 0 && merit < 1e-26 && merit_trial < 4 * merit;
      if (finite && (!opt.line_search || merit_trial < merit || roundoff)) {
        accepted = true;
        merit = merit_trial;
        break;
      }
      if (!opt.line_search && !finite) break;
      alpha *= 0.5;
    }
    if (!accepted) {
      // The factorisation consumed J: re-evaluate it, then try Levenberg-Marquardt
      // steps (dense, rare path) before declaring a stall.
      evaluate(pb, ws, false, true);
      if (!levenbergMarquardtStep(pb, ws, merit)) {
        out.stalled = true;
        break;
      }
    }
    if (accepted) {
      std::swap(ws.params, ws.trial);
      std::swap(ws.geos, ws.geos_trial);
      std::swap(ws.eps, ws.eps_trial);
      std::swap(ws.J, ws.J_trial);
    }
    err = infNorm(ws.eps, n);
  }
  out.error = err;
  out.converged = err <= opt.tolerance;
  return out;
}

}  // namespace sinew::wrapping::detail
