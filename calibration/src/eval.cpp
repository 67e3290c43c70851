// Moment arms, residuals and the exact Jacobian (Chen2025 Eqs. 1-4) of one muscle.
#include <sinew/calibration/calibrate.hpp>
#include <sinew/calibration/obstacle_set.hpp>

#include <stdexcept>
#include <vector>

namespace sinew::calibration {

namespace {

template <class T>
void residualsT(const MuscleProblem& prob, const T* p, T* res, const Smoothing& sm) {
  const MusclePath& mp = *prob.path;
  const size_t nc = mp.coordinates.size();
  std::vector<T> r(nc);
  for (size_t n = 0; n < prob.poses.size(); ++n) {
    evalPath<T>(mp, *prob.chain, prob.poses[n], p, sm, r.data(), nullptr);
    for (size_t k = 0; k < nc; ++k)
      res[n * nc + k] = T(1e3) * r[k] - T(prob.target_mm(static_cast<Eigen::Index>(n), static_cast<Eigen::Index>(k)));
  }
}

// Eq. (2)-(4) by forward-mode chain rule: one Jet pass gives dr/dp exactly.
template <int N>
void jetResiduals(const MuscleProblem& prob, const double* p, double* res, double* jac) {
  using J = ceres::Jet<double, N>;
  const int dim = prob.path->dim;
  std::vector<J> pj(dim);
  for (int i = 0; i < dim; ++i) pj[i] = J(p[i], i);
  const size_t m = prob.poses.size() * prob.path->coordinates.size();
  std::vector<J> rj(m);
  residualsT<J>(prob, pj.data(), rj.data(), prob.smoothing);
  for (size_t i = 0; i < m; ++i) {
    res[i] = rj[i].a;
    for (int j = 0; j < dim; ++j) jac[i * dim + j] = rj[i].v[j];
  }
}

constexpr int kJetSizes[] = {6, 12, 18, 24, 30, 36, 48, 64};

}  // namespace

int maxExactDim() { return 64; }

void evalResiduals(const MuscleProblem& prob, const double* p, double* res, double* jac) {
  if (!jac) {
    residualsT<double>(prob, p, res, prob.smoothing);
    return;
  }
  const int dim = prob.path->dim;
  if (dim <= 6) return jetResiduals<6>(prob, p, res, jac);
  if (dim <= 12) return jetResiduals<12>(prob, p, res, jac);
  if (dim <= 18) return jetResiduals<18>(prob, p, res, jac);
  if (dim <= 24) return jetResiduals<24>(prob, p, res, jac);
  if (dim <= 30) return jetResiduals<30>(prob, p, res, jac);
  if (dim <= 36) return jetResiduals<36>(prob, p, res, jac);
  if (dim <= 48) return jetResiduals<48>(prob, p, res, jac);
  if (dim <= 64) return jetResiduals<64>(prob, p, res, jac);
  (void)kJetSizes;
  throw std::invalid_argument("muscle '" + prob.path->muscle + "': dim(p) = " + std::to_string(dim) +
                              " exceeds the exact-Jacobian limit of " + std::to_string(maxExactDim()));
}

Eigen::MatrixXd evalMomentArmsMm(const MuscleProblem& prob, const Eigen::VectorXd& p, const Smoothing& sm) {
  const MusclePath& mp = *prob.path;
  const Eigen::Index nc = static_cast<Eigen::Index>(mp.coordinates.size());
  Eigen::MatrixXd out(static_cast<Eigen::Index>(prob.poses.size()), nc);
  std::vector<double> r(static_cast<size_t>(nc));
  for (size_t n = 0; n < prob.poses.size(); ++n) {
    evalPath<double>(mp, *prob.chain, prob.poses[n], p.data(), sm, r.data(), nullptr);
    for (Eigen::Index k = 0; k < nc; ++k) out(static_cast<Eigen::Index>(n), k) = 1e3 * r[static_cast<size_t>(k)];
  }
  return out;
}

Eigen::VectorXd evalLengths(const MuscleProblem& prob, const Eigen::VectorXd& p, const Smoothing& sm) {
  const MusclePath& mp = *prob.path;
  Eigen::VectorXd out(static_cast<Eigen::Index>(prob.poses.size()));
  std::vector<double> r(mp.coordinates.size());
  for (size_t n = 0; n < prob.poses.size(); ++n) {
    double L = 0;
    evalPath<double>(mp, *prob.chain, prob.poses[n], p.data(), sm, r.data(), &L);
    out[static_cast<Eigen::Index>(n)] = L;
  }
  return out;
}

double costJ(const MuscleProblem& prob, const Eigen::VectorXd& p, const Smoothing& sm) {
  const Eigen::MatrixXd r = evalMomentArmsMm(prob, p, sm);
  return (r - prob.target_mm).squaredNorm();  // Eq. (1)
}

ValidationResult validate(const MuscleProblem& prob, const Eigen::VectorXd& p) {
  Smoothing hard = prob.smoothing;
  hard.smooth = false;  // Chen2025 Eq. (17): validated with the non-smooth method
  const Eigen::MatrixXd err = (evalMomentArmsMm(prob, p, hard) - prob.target_mm).cwiseAbs();
  ValidationResult v;
  v.mean_abs_mm = err.colwise().mean().transpose();
  v.max_abs_mm = err.size() ? err.maxCoeff() : 0.0;
  return v;
}

}  // namespace sinew::calibration
