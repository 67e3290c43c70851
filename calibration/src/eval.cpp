// Moment arms, residuals and the exact Jacobian (Chen2025 Eqs. 1-4) of one muscle.
#include <sinew/calibration/errors.hpp>
#include <sinew/calibration/calibrate.hpp>
#include <sinew/calibration/obstacle_set.hpp>

#include "jet_pass.hpp"

#include <algorithm>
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

// Jet sized to the path's dim rounded up to a multiple of 6 (parameter blocks are 3 and 6).
void jetPassSized(const MuscleProblem& prob, const MusclePath& mp, const double* p, const std::vector<int>* global,
                  int stride, double* res, double* jac) {
  const int dim = mp.dim;
  if (dim <= 6) return detail::jetPass<6>(prob, mp, p, global, stride, res, jac);
  if (dim <= 12) return detail::jetPass<12>(prob, mp, p, global, stride, res, jac);
  if (dim <= 18) return detail::jetPass<18>(prob, mp, p, global, stride, res, jac);
  if (dim <= 24) return detail::jetPass<24>(prob, mp, p, global, stride, res, jac);
  if (dim <= 30) return detail::jetPass<30>(prob, mp, p, global, stride, res, jac);
  if (dim <= 36) return detail::jetPass<36>(prob, mp, p, global, stride, res, jac);
  if (dim <= 48) return detail::jetPass<48>(prob, mp, p, global, stride, res, jac);
  if (dim <= 64) return detail::jetPass<64>(prob, mp, p, global, stride, res, jac);
  throw CalibrationError("muscle '" + prob.path->muscle + "': dim(p) = " + std::to_string(dim) +
                              " exceeds the exact-Jacobian limit of " + std::to_string(maxExactDim()));
}

// One segment of a multi-segment path as a path of its own (anchors, then its
// cylinders, numbered locally); `global` maps back to the muscle's p. The moment
// arm is a sum over segments (Chen2025 Eq. 3), so each segment's Jets carry only
// its own 6-18 parameters instead of dim(p).
struct SegmentPath {
  MusclePath path;
  std::vector<int> global;
};

std::vector<SegmentPath> splitSegments(const MusclePath& mp) {
  std::vector<SegmentPath> out;
  for (const SegmentDef& sd : mp.segments) {
    SegmentPath sp;
    MusclePath& s = sp.path;
    s.muscle = mp.muscle;
    s.kind = mp.kind;
    s.coordinates = mp.coordinates;
    auto take = [&](int from, int count) {
      for (int k = 0; k < count; ++k) sp.global.push_back(from + k);
      s.dim += count;
    };
    SegmentDef local;
    for (int a : {sd.anchor_a, sd.anchor_b}) {
      AnchorDef ad = mp.anchors[static_cast<size_t>(a)];
      ad.name.clear();
      ad.param = s.dim;
      take(mp.anchors[static_cast<size_t>(a)].param, 3);
      s.anchors.push_back(ad);
    }
    local.anchor_a = 0;
    local.anchor_b = 1;
    for (int c : sd.cylinders) {
      CylinderDef cd = mp.cylinders[static_cast<size_t>(c)];
      cd.name.clear();
      cd.source.clear();
      cd.param = s.dim;
      take(mp.cylinders[static_cast<size_t>(c)].param, 6);
      local.cylinders.push_back(static_cast<int>(s.cylinders.size()));
      s.cylinders.push_back(cd);
    }
    s.segments.push_back(local);
    out.push_back(std::move(sp));
  }
  return out;
}

void jetResiduals(const MuscleProblem& prob, const double* p, double* res, double* jac) {
  const MusclePath& mp = *prob.path;
  const int dim = mp.dim;
  const size_t nc = mp.coordinates.size();
  const size_t m = prob.poses.size() * nc;
  std::fill(res, res + m, 0.0);
  std::fill(jac, jac + m * static_cast<size_t>(dim), 0.0);
  if (mp.segments.size() <= 1 || !prob.smoothing.segment_jets) {
    jetPassSized(prob, mp, p, nullptr, dim, res, jac);
  } else {
    for (const SegmentPath& sp : splitSegments(mp)) jetPassSized(prob, sp.path, p, &sp.global, dim, res, jac);
  }
  for (size_t n = 0; n < prob.poses.size(); ++n)
    for (size_t k = 0; k < nc; ++k)
      res[n * nc + k] -= prob.target_mm(static_cast<Eigen::Index>(n), static_cast<Eigen::Index>(k));
}

}  // namespace

int maxExactDim() { return 64; }

void evalResiduals(const MuscleProblem& prob, const double* p, double* res, double* jac) {
  if (!jac) {
    residualsT<double>(prob, p, res, prob.smoothing);
    return;
  }
  jetResiduals(prob, p, res, jac);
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

void evalClearanceResiduals(const MuscleProblem& prob, const double* p, double* res, double* jac) {
  const MusclePath& mp = *prob.path;
  const size_t m = static_cast<size_t>(clearanceCount(mp)), dim = static_cast<size_t>(mp.dim);
  for (size_t n = 0; n < prob.poses.size(); ++n)
    clearanceResiduals<double>(mp, prob.poses[n], p, prob.anchor_clearance_mm, prob.clearance_weight, res + n * m);
  if (!jac) return;
  std::fill(jac, jac + prob.poses.size() * m * dim, 0.0);  // max(0, .) is flat where inactive
  // Each active residual depends on its anchor's 3 and its cylinder's 6
  // parameters only: one Jet<9> each, scattered into the row.
  using J = ceres::Jet<double, 9>;
  for (size_t n = 0; n < prob.poses.size(); ++n)
    forEachClearance(mp, [&](int i, const AnchorDef& anchor, const CylinderDef& cylinder) {
      const size_t row = n * m + static_cast<size_t>(i);
      if (res[row] == 0.0) return;
      AnchorDef a = anchor;
      CylinderDef c = cylinder;
      const int ga = a.param, gc = c.param;
      a.param = 0;
      c.param = 3;
      J pj[9];
      for (int k = 0; k < 3; ++k) pj[k] = J(p[ga + k], k);
      for (int k = 0; k < 6; ++k) pj[3 + k] = J(p[gc + k], 3 + k);
      const J r = clearanceResidual<J>(prob.poses[n], a, c, pj, prob.anchor_clearance_mm, prob.clearance_weight);
      for (int k = 0; k < 3; ++k) jac[row * dim + static_cast<size_t>(ga + k)] += r.v[k];
      for (int k = 0; k < 6; ++k) jac[row * dim + static_cast<size_t>(gc + k)] += r.v[3 + k];
    });
}

Eigen::MatrixXd evalClearance(const MuscleProblem& prob, const Eigen::VectorXd& p) {
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> out(
      static_cast<Eigen::Index>(prob.poses.size()), clearanceCount(*prob.path));
  evalClearanceResiduals(prob, p.data(), out.data(), nullptr);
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
