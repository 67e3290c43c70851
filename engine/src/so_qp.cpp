// Dual semismooth-Newton (primal-dual active-set) solver for the diagonal box QP
// of a p = 2 static-optimization frame; equations (Q1)–(Q6) and references
// (HIK2003, NW2006) in sinew/engine/so_qp.hpp.
#include "sinew/engine/so_qp.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <vector>

namespace sinew::engine {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
// Bounds at or beyond Ipopt's infinity (1e19; models::kUnbounded is 1e300) are infinite.
constexpr double kInfiniteBound = 1e19;
// Farkas certificate: the asymptotic slope θ'(∞) along the step must exceed this
// fraction of the terms it is made of, so that rounding cannot fake one.
constexpr double kCertificateTolerance = 1e-9;

double lowerOf(const BoxQP& qp, Eigen::Index j) { return qp.lower[j] <= -kInfiniteBound ? -kInf : qp.lower[j]; }
double upperOf(const BoxQP& qp, Eigen::Index j) { return qp.upper[j] >= kInfiniteBound ? kInf : qp.upper[j]; }

double cOf(const BoxQP& qp, Eigen::Index j) { return qp.c.size() ? qp.c[j] : 0.0; }

struct Iterate {
  Eigen::VectorXd s;     // (n) Aᵀλ
  Eigen::VectorXd x;     // (n) x(λ), Eq. (Q5)
  std::vector<char> free_;  // (n) l < D⁻¹(s − c) < u strictly
  int num_free = 0;
  Eigen::VectorXd g;     // (m) ∇θ = b − A x, Eq. (Q6)
};

// Eq. (Q5): the inner minimiser of (Q4) and its free set for the given λ.
void evaluate(const BoxQP& qp, const Eigen::VectorXd& lambda, Iterate& it) {
  const Eigen::Index n = qp.d.size();
  it.s.noalias() = qp.A.transpose() * lambda;
  it.x.resize(n);
  it.free_.assign(static_cast<size_t>(n), 0);
  it.num_free = 0;
  for (Eigen::Index j = 0; j < n; ++j) {
    const double xu = (it.s[j] - cOf(qp, j)) / qp.d[j];
    const double l = lowerOf(qp, j), u = upperOf(qp, j);
    if (xu <= l) {
      it.x[j] = l;
    } else if (xu >= u) {
      it.x[j] = u;
    } else {
      it.x[j] = xu;
      it.free_[static_cast<size_t>(j)] = 1;
      ++it.num_free;
    }
  }
  it.g = qp.b;
  it.g.noalias() -= qp.A * it.x;
}

// Largest relative row residual of (Q2): |g_i| / max(1, |b_i|, Σ_j |A_ij x_j|).
double primalResidual(const BoxQP& qp, const Iterate& it) {
  double worst = 0;
  for (Eigen::Index i = 0; i < qp.b.size(); ++i) {
    const double scale = std::max({1.0, std::abs(qp.b[i]), (qp.A.row(i).cwiseAbs() * it.x.cwiseAbs()).value()});
    worst = std::max(worst, std::abs(it.g[i]) / scale);
  }
  return worst;
}

// x_j(t) on the ray s + t·w, Eq. (Q5).
double xOnRay(const BoxQP& qp, Eigen::Index j, double sj, double wj, double t) {
  const double xu = (sj + t * wj - cOf(qp, j)) / qp.d[j];
  return std::clamp(xu, lowerOf(qp, j), upperOf(qp, j));
}

// Asymptotic slope of θ along y, θ'(∞) = bᵀy − Σ_j max(w_j l_j, w_j u_j) with w = Aᵀy:
// positive means θ is unbounded along y, i.e. bᵀy > max over the box of yᵀA x, and
// by Farkas' lemma no x in the box satisfies A x = b.
bool farkasDirection(const BoxQP& qp, const Eigen::VectorXd& y, const Eigen::VectorXd& w) {
  const double by = qp.b.dot(y);
  double asym = by, size = std::abs(by);
  for (Eigen::Index j = 0; j < w.size(); ++j) {
    if (w[j] == 0.0) continue;
    const double lim = w[j] > 0 ? upperOf(qp, j) : lowerOf(qp, j);
    if (!std::isfinite(lim)) return false;
    asym -= w[j] * lim;
    size += std::abs(w[j] * lim);
  }
  return asym > kCertificateTolerance * std::max(size, 1e-300);
}

struct LineSearch {
  double t = 1;              // accepted step
  bool unbounded = false;    // θ'(∞) > 0: Farkas certificate of infeasibility
};

// Exact maximisation of the concave piecewise quadratic θ(λ + tΔ) over t in (0, 1]:
// θ'(t) = Δᵀb − Σ_j w_j x_j(t) with w = AᵀΔ is continuous, piecewise linear and
// non-increasing; its kinks are where an x_j(t) reaches a bound.
LineSearch lineSearch(const BoxQP& qp, const Iterate& it, const Eigen::VectorXd& delta) {
  const Eigen::Index n = qp.d.size();
  const Eigen::VectorXd w = qp.A.transpose() * delta;
  const double bd = qp.b.dot(delta);
  auto slope = [&](double t) {
    double v = bd;
    for (Eigen::Index j = 0; j < n; ++j)
      if (w[j] != 0.0) v -= w[j] * xOnRay(qp, j, it.s[j], w[j], t);
    return v;
  };
  LineSearch ls;
  ls.unbounded = farkasDirection(qp, delta, w);
  if (slope(1.0) >= 0.0) return ls;  // the full Newton step does not overshoot
  // Kinks in (0, 1), then bisection over them for the last one with θ' >= 0.
  std::vector<double> kinks{0.0};
  for (Eigen::Index j = 0; j < n; ++j) {
    if (w[j] == 0.0) continue;
    for (const double bound : {lowerOf(qp, j), upperOf(qp, j)}) {
      if (!std::isfinite(bound)) continue;
      const double t = (qp.d[j] * bound + cOf(qp, j) - it.s[j]) / w[j];
      if (t > 0.0 && t < 1.0) kinks.push_back(t);
    }
  }
  kinks.push_back(1.0);
  std::sort(kinks.begin(), kinks.end());
  size_t lo = 0, hi = kinks.size() - 1;  // slope(kinks[lo]) >= 0 > slope(kinks[hi])
  while (hi - lo > 1) {
    const size_t mid = (lo + hi) / 2;
    (slope(kinks[mid]) >= 0.0 ? lo : hi) = mid;
  }
  // θ' is linear on [kinks[lo], kinks[hi]]: its root there is exact.
  const double s0 = slope(kinks[lo]), s1 = slope(kinks[hi]);
  ls.t = s0 > s1 ? kinks[lo] + (kinks[hi] - kinks[lo]) * (s0 / (s0 - s1)) : kinks[hi];
  return ls;
}

// Newton step on θ: (A_F D_F⁻¹ A_Fᵀ + δI) Δ = g, Eq. (Q6) (NW2006 Eq. (16.16): the
// range-space / Schur-complement solve of the equality QP with the clamped
// variables fixed). With no free variable θ is locally linear: Δ = g.
// `floor`: the largest diagonal S would have with every variable free, so that the
// shift keeps its scale when the free columns are tiny or zero.
Eigen::VectorXd newtonStep(const BoxQP& qp, const Iterate& it, const QPOptions& opt, double floor) {
  const Eigen::Index m = qp.b.size();
  if (m == 0 || it.num_free == 0) return it.g;
  Eigen::MatrixXd AF(m, it.num_free);
  int k = 0;
  for (Eigen::Index j = 0; j < qp.d.size(); ++j)
    if (it.free_[static_cast<size_t>(j)]) AF.col(k++) = qp.A.col(j) / std::sqrt(qp.d[j]);
  Eigen::MatrixXd S = Eigen::MatrixXd::Zero(m, m);
  S.selfadjointView<Eigen::Lower>().rankUpdate(AF);
  const double largest = S.diagonal().maxCoeff();
  if (!(largest > 1e-14 * floor)) return it.g;  // the free columns are (numerically) zero: θ is locally linear
  double shift = opt.schur_regularization * std::max(largest, 1e-300);
  for (int attempt = 0; attempt < 8; ++attempt, shift *= 100.0) {
    Eigen::MatrixXd Sr = S;
    Sr.diagonal().array() += shift;
    Eigen::LLT<Eigen::MatrixXd, Eigen::Lower> llt(Sr);
    if (llt.info() == Eigen::Success) {
      Eigen::VectorXd delta = llt.solve(it.g);
      if (delta.allFinite()) return delta;
    }
  }
  return it.g;
}

// KKT conditions of (Q1)–(Q3) at (x, λ): z = D x + c − Aᵀλ; z_F = 0, z >= 0 at
// lower, z <= 0 at upper (NW2006 Eq. (16.37) with bounds as inequalities).
void kktCheck(const BoxQP& qp, const Iterate& it, const Eigen::VectorXd& lambda, QPResult& r) {
  const Eigen::Index n = qp.d.size();
  r.x = it.x;
  r.lambda = lambda;
  r.z.resize(n);
  r.primal_residual = primalResidual(qp, it);
  r.stationarity = 0;
  r.complementarity = 0;
  r.free_variables = it.num_free;
  for (Eigen::Index j = 0; j < n; ++j) {
    const double zj = qp.d[j] * it.x[j] + cOf(qp, j) - it.s[j];
    const double scale = std::max({1.0, std::abs(qp.d[j] * it.x[j]), std::abs(cOf(qp, j)), std::abs(it.s[j])});
    const double l = lowerOf(qp, j), u = upperOf(qp, j);
    const bool at_l = it.x[j] == l, at_u = it.x[j] == u;
    if (!at_l && !at_u) {
      r.stationarity = std::max(r.stationarity, std::abs(zj) / scale);
      r.z[j] = 0;
      continue;
    }
    r.z[j] = zj;
    if (at_l && !at_u) r.complementarity = std::max(r.complementarity, std::max(0.0, -zj) / scale);
    if (at_u && !at_l) r.complementarity = std::max(r.complementarity, std::max(0.0, zj) / scale);
  }
}

}  // namespace

const char* toString(QPStatus s) {
  switch (s) {
    case QPStatus::Solved: return "solved";
    case QPStatus::Infeasible: return "infeasible";
    case QPStatus::IterationLimit: return "iteration limit";
  }
  return "unknown";
}

QPResult solveBoxQP(const BoxQP& qp, QPWorkspace& ws, const QPOptions& opt) {
  const Eigen::Index m = qp.b.size();
  QPResult r;
  Iterate it;
  Eigen::VectorXd lambda;
  double floor = 0;  // largest diagonal entry of A D⁻¹ Aᵀ
  for (Eigen::Index i = 0; i < m; ++i) floor = std::max(floor, qp.A.row(i).cwiseAbs2().dot(qp.d.cwiseInverse()));
  if (ws.lambda.size() == m && ws.lambda.allFinite()) {
    lambda = ws.lambda;  // warm start: the previous frame's multipliers, hence active set
  } else {
    // Cold start: every variable free (the bound-free minimiser of (Q1)–(Q2)):
    // (A D⁻¹ Aᵀ) λ = b + A D⁻¹ c, the first Newton step from an all-free partition.
    it.free_.assign(static_cast<size_t>(qp.d.size()), 1);
    it.num_free = static_cast<int>(qp.d.size());
    it.g = qp.b;
    if (qp.c.size()) it.g.noalias() += qp.A * qp.c.cwiseQuotient(qp.d);
    lambda = newtonStep(qp, it, opt, floor);
  }
  for (;;) {
    evaluate(qp, lambda, it);
    if (primalResidual(qp, it) <= opt.kkt_tolerance || m == 0) {
      kktCheck(qp, it, lambda, r);
      if (r.stationarity <= opt.kkt_tolerance && r.complementarity <= opt.kkt_tolerance) {
        r.status = QPStatus::Solved;
        ws.lambda = lambda;
        return r;
      }
    }
    if (r.iterations >= opt.max_iterations) break;
    ++r.iterations;
    Eigen::VectorXd delta = newtonStep(qp, it, opt, floor);
    // θ is concave: the Newton step must ascend (gᵀΔ = gᵀS⁻¹g > 0). When rounding in
    // an ill-conditioned S breaks that, take the gradient step instead (gᵀg > 0).
    if (!(it.g.dot(delta) > 0.0)) delta = it.g;
    const LineSearch ls = lineSearch(qp, it, delta);
    if (ls.unbounded) {
      kktCheck(qp, it, lambda, r);
      r.status = QPStatus::Infeasible;
      std::ostringstream os;
      os << "infeasible: the equality rows cannot be met within the bounds (Farkas direction found after "
         << r.iterations << " iterations; largest relative row residual " << r.primal_residual << ")";
      r.message = os.str();
      ws.reset();
      return r;
    }
    const Eigen::VectorXd next = lambda + ls.t * delta;
    if (!next.allFinite()) break;  // the dual ran away without a certificate
    lambda = next;
    // A dual diverging to infinity points, normalised, at a Farkas direction.
    if (farkasDirection(qp, lambda, qp.A.transpose() * lambda) || farkasDirection(qp, it.g, qp.A.transpose() * it.g)) {
      evaluate(qp, lambda, it);
      kktCheck(qp, it, lambda, r);
      r.status = QPStatus::Infeasible;
      r.message = "infeasible: the equality rows cannot be met within the bounds (the multipliers after " +
                  std::to_string(r.iterations) + " iterations are a Farkas direction)";
      ws.reset();
      return r;
    }
  }
  evaluate(qp, lambda, it);
  kktCheck(qp, it, lambda, r);
  r.status = QPStatus::IterationLimit;
  std::ostringstream os;
  os << "no KKT point after " << r.iterations << " iterations (relative row residual " << r.primal_residual
     << ", stationarity " << r.stationarity << ", complementarity " << r.complementarity << ")";
  r.message = os.str();
  ws.reset();
  return r;
}

}  // namespace sinew::engine
