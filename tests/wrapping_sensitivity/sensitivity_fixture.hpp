// Shared fixture of the NGV sensitivity tests: a parameterised scene that can be
// rebuilt at perturbed parameters and re-solved, and the finite-difference oracle
// (central differences of fully re-solved paths, via the one shared FD helper).
#pragma once

#include "../common/finite_difference.hpp"

#include <sinew/wrapping/path.hpp>
#include <sinew/wrapping/sensitivity.hpp>
#include <sinew/wrapping/surface.hpp>

#include <Eigen/Geometry>

#include <cmath>
#include <functional>
#include <memory>
#include <random>
#include <vector>

namespace sinew::wrapping::testing {

/// Builds the surface of obstacle i with its size `index` changed by `delta`
/// (Radius = index 0).
using SurfaceFactory = std::function<std::shared_ptr<const Surface>(int index, double delta)>;

struct SensScene {
  PathProblem base;
  std::vector<SurfaceFactory> make;   // per obstacle
  std::vector<CoordinateRates> coords;
  std::vector<PathParameter> params;
};

/// The problem at parameters theta0 + delta e_p (exact finite perturbation).
inline PathProblem perturbed(const SensScene& sc, int p, double delta) {
  PathProblem pb = sc.base;
  const PathParameter& par = sc.params[std::size_t(p)];
  switch (par.kind) {
    case ParameterKind::OriginPosition: pb.origin_G += delta * par.direction_G; break;
    case ParameterKind::InsertionPosition: pb.insertion_G += delta * par.direction_G; break;
    case ParameterKind::ObstacleTranslation:
      pb.obstacles[std::size_t(par.obstacle)].X_GS.translation() += delta * par.direction_G;
      break;
    case ParameterKind::ObstacleRotation: {
      Obstacle& o = pb.obstacles[std::size_t(par.obstacle)];
      const double a = par.direction_G.norm();
      const Eigen::Matrix3d R = Eigen::AngleAxisd(delta * a, par.direction_G / a).toRotationMatrix();
      o.X_GS.linear() = R * o.X_GS.linear();
      break;
    }
    case ParameterKind::Radius:
    case ParameterKind::Dimension: {
      const std::size_t i = std::size_t(par.obstacle);
      pb.obstacles[i].surface = sc.make[i](par.kind == ParameterKind::Radius ? 0 : par.index, delta);
      break;
    }
  }
  return pb;
}

inline SolverOptions tightOptions() {
  SolverOptions o;
  o.tolerance = 1e-13;
  o.max_iterations = 60;
  return o;
}

/// [L, r_1..r_nq] of the path re-solved for pb from `warm` (copied); r_j from
/// solvePath's own Eq. (81) with the velocities of coordinate j (independent of
/// calcPathSensitivity).
inline Eigen::VectorXd resolvedOutputs(const PathProblem& pb, const std::vector<CoordinateRates>& coords,
                                       const WarmStart& warm, std::vector<bool>* contact = nullptr) {
  Eigen::VectorXd y(1 + coords.size());
  for (std::size_t j = 0; j <= coords.size(); ++j) {
    PathProblem q = pb;
    if (j > 0) {
      const CoordinateRates& c = coords[j - 1];
      q.v_origin_G = c.origin.at(q.origin_G);
      q.v_insertion_G = c.insertion.at(q.insertion_G);
      for (std::size_t i = 0; i < q.obstacles.size(); ++i) {
        q.obstacles[i].w_GS = c.obstacles[i].w;
        q.obstacles[i].v_GS = c.obstacles[i].at(q.obstacles[i].X_GS.translation());
      }
    }
    WarmStart w = warm;
    // A changed radius leaves the warm start off the surface: project it back.
    for (std::size_t i = 0; i < q.obstacles.size(); ++i) {
      GeodesicParams& g = w.geodesics[i];
      if (!w.in_contact[i]) continue;
      const Surface& srf = *q.obstacles[i].surface;
      g.p_S = srf.projectToSurface(g.p_S);
      const Eigen::Vector3d N = srf.normal(g.p_S);
      g.t_S = (g.t_S - g.t_S.dot(N) * N).normalized();
    }
    const PathSolution s = solvePath(q, w, tightOptions());
    EXPECT_EQ(s.status, SolveStatus::Converged) << s.message;
    y[Eigen::Index(j)] = j == 0 ? s.length : -s.length_dot;
    if (contact && j == 0) *contact = w.in_contact;
  }
  return y;
}

inline RigidVelocity randomField(std::mt19937& rng) {
  std::normal_distribution<double> n(0, 1);
  RigidVelocity f;
  f.w = Eigen::Vector3d(n(rng), n(rng), n(rng));
  f.v_ref = Eigen::Vector3d(n(rng), n(rng), n(rng));
  f.p_ref = Eigen::Vector3d(n(rng), n(rng), n(rng));
  return f;
}

/// Random coordinates: every body gets a random rigid field (or zero with `ground_origin`).
inline std::vector<CoordinateRates> randomCoordinates(std::mt19937& rng, int nq, std::size_t nobst) {
  std::vector<CoordinateRates> cs;
  for (int j = 0; j < nq; ++j) {
    CoordinateRates c;
    c.name = "q" + std::to_string(j);
    c.origin = randomField(rng);
    c.insertion = randomField(rng);
    for (std::size_t i = 0; i < nobst; ++i) c.obstacles.push_back(randomField(rng));
    cs.push_back(c);
  }
  return cs;
}

/// All parameters of a scene: end points (3 + 3), per obstacle translation (3),
/// rotation (3) and, with radius_too, the radius.
inline std::vector<PathParameter> allParameters(std::size_t nobst, bool radius_too) {
  std::vector<PathParameter> ps;
  for (int k = 0; k < 3; ++k) ps.push_back(PathParameter::origin(Eigen::Vector3d::Unit(k)));
  for (int k = 0; k < 3; ++k) ps.push_back(PathParameter::insertion(Eigen::Vector3d::Unit(k)));
  for (std::size_t i = 0; i < nobst; ++i) {
    for (int k = 0; k < 3; ++k) ps.push_back(PathParameter::translation(int(i), Eigen::Vector3d::Unit(k)));
    for (int k = 0; k < 3; ++k) ps.push_back(PathParameter::rotation(int(i), Eigen::Vector3d::Unit(k)));
    if (radius_too) ps.push_back(PathParameter::radius(int(i)));
  }
  return ps;
}

/// Solve the base scene, compute the analytic sensitivities and compare every
/// column [dL; dr] with central differences of re-solved paths. Returns the worst
/// relative error (entry error over the column's inf-norm).
inline double checkAgainstFd(const SensScene& sc, double h, double tol, const char* what,
                             PathSensitivity* out = nullptr) {
  WarmStart warm;
  const PathSolution sol = solvePath(sc.base, warm, tightOptions());
  EXPECT_EQ(sol.status, SolveStatus::Converged) << what << ": " << sol.message;
  const PathSensitivity s = calcPathSensitivity(sc.base, warm, sc.coords, sc.params);
  EXPECT_TRUE(s.ok) << s.message;
  EXPECT_NEAR(s.length, sol.length, 1e-12 * (1 + sol.length)) << what;
  const Eigen::VectorXd y0 = resolvedOutputs(sc.base, sc.coords, warm);
  for (std::size_t j = 0; j < sc.coords.size(); ++j)
    EXPECT_NEAR(s.moment_arm[Eigen::Index(j)], y0[Eigen::Index(j + 1)], 1e-11) << what << ": moment arm " << j;
  Eigen::MatrixXd A(1 + sc.coords.size(), sc.params.size());
  A.row(0) = s.dlength;
  A.bottomRows(Eigen::Index(sc.coords.size())) = s.dmoment_arm;
  std::vector<bool> c0 = warm.in_contact;
  const Residual f = [&](int p, double d) {
    std::vector<bool> c;
    const Eigen::VectorXd y = resolvedOutputs(perturbed(sc, p, d), sc.coords, warm, &c);
    EXPECT_EQ(c, c0) << what << ": contact set changed under the FD step";
    return y;
  };
  expectMatchesFiniteDifference(A, f, h, tol, what);
  const Eigen::MatrixXd fd = finiteDifference(f, int(A.cols()), h);
  double worst = 0;
  for (Eigen::Index j = 0; j < A.cols(); ++j) {
    // Relative to the column (or, for a near-zero column, to 1e-3 of the whole matrix).
    const double scale = std::max(A.col(j).lpNorm<Eigen::Infinity>(), 1e-3 * A.lpNorm<Eigen::Infinity>());
    worst = std::max(worst, (A.col(j) - fd.col(j)).lpNorm<Eigen::Infinity>() / scale);
  }
  if (out) *out = s;
  return worst;
}

}  // namespace sinew::wrapping::testing
