// Muscle-level moment arms and their parameter derivatives from an engine-free
// description (muscle_sensitivity.hpp): tree kinematics, one NGV problem per path
// segment, calcPathSensitivity per segment, sums over segments.
#include <sinew/wrapping/errors.hpp>
#include <sinew/wrapping/muscle_sensitivity.hpp>
#include <sinew/wrapping/surfaces_shapes.hpp>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace sinew::wrapping {

using Eigen::Isometry3d;
using Eigen::Matrix3d;
using Eigen::Vector3d;

Matrix3d bodyFixedXYZ(const Vector3d& a) {
  return (Eigen::AngleAxisd(a[0], Vector3d::UnitX()) * Eigen::AngleAxisd(a[1], Vector3d::UnitY()) *
          Eigen::AngleAxisd(a[2], Vector3d::UnitZ()))
      .toRotationMatrix();
}

namespace {

int sizeCount(const Surface& s) {
  if (dynamic_cast<const CylinderSurface*>(&s) || dynamic_cast<const SphereSurface*>(&s)) return 1;
  if (dynamic_cast<const EllipsoidSurface*>(&s)) return 3;
  if (dynamic_cast<const TorusSurface*>(&s)) return 2;
  return 0;
}

Isometry3d obstaclePose_B(const MuscleObstacle& o) {
  Isometry3d X = Isometry3d::Identity();
  X.linear() = bodyFixedXYZ(o.euler_xyz);
  X.translation() = o.translation_B;
  return X;
}

// Angular displacement of S per unit Euler angle c, in B: dR/da_c = [w_c]x R for
// R = Rx(a0) Ry(a1) Rz(a2): w_0 = x, w_1 = Rx(a0) y, w_2 = Rx(a0) Ry(a1) z.
Vector3d eulerAxis_B(const Vector3d& a, int c) {
  const Matrix3d Rx = Eigen::AngleAxisd(a[0], Vector3d::UnitX()).toRotationMatrix();
  if (c == 0) return Vector3d::UnitX();
  if (c == 1) return Rx * Vector3d::UnitY();
  return Rx * Eigen::AngleAxisd(a[1], Vector3d::UnitY()).toRotationMatrix() * Vector3d::UnitZ();
}

void validate(const MuscleDescription& d) {
  const std::string who = "muscle '" + d.muscle + "'";
  const int nb = int(d.bodies.size());
  if (nb == 0 || d.bodies[0].parent != -1) throw WrappingError(who + ": body 0 must be ground (parent -1)");
  for (int b = 1; b < nb; ++b) {
    const TreeBody& tb = d.bodies[std::size_t(b)];
    if (tb.parent < 0 || tb.parent >= b)
      throw WrappingError(who + ": body " + std::to_string(b) + " ('" + tb.name + "') has parent " +
                                  std::to_string(tb.parent) + ", expected 0.." + std::to_string(b - 1));
    if (tb.coordinate >= d.num_coordinates)
      throw WrappingError(who + ": body '" + tb.name + "' has coordinate " + std::to_string(tb.coordinate) +
                                  ", expected < " + std::to_string(d.num_coordinates));
  }
  if (d.points.size() < 2) throw WrappingError(who + ": a path needs at least 2 points");
  for (std::size_t i = 0; i < d.points.size(); ++i)
    if (d.points[i].body < 0 || d.points[i].body >= nb)
      throw WrappingError(who + ": path point " + std::to_string(i + 1) + " on body " +
                                  std::to_string(d.points[i].body) + ", expected 0.." + std::to_string(nb - 1));
  for (const MuscleObstacle& o : d.obstacles)
    if (!o.surface || o.body < 0 || o.body >= nb)
      throw WrappingError(who + ": obstacle '" + o.name + "' has no surface or a bad body index");
  if (d.segment_obstacles.size() != d.points.size() - 1)
    throw WrappingError(who + ": " + std::to_string(d.segment_obstacles.size()) +
                                " segment obstacle lists, expected " + std::to_string(d.points.size() - 1));
  for (const auto& seg : d.segment_obstacles)
    for (int i : seg)
      if (i < 0 || i >= int(d.obstacles.size()))
        throw WrappingError(who + ": segment obstacle index " + std::to_string(i) + " out of range");
}

}  // namespace

std::vector<MuscleParameter> allMuscleParameters(const MuscleDescription& d) {
  using K = MuscleParameter::Kind;
  std::vector<MuscleParameter> ps;
  const char* xyz[3] = {"x", "y", "z"};
  for (int i = 0; i < int(d.points.size()); ++i)
    for (int c = 0; c < 3; ++c) ps.push_back({K::PointLocation, i, c, "p" + std::to_string(i + 1) + "." + xyz[c]});
  for (int i = 0; i < int(d.obstacles.size()); ++i) {
    const MuscleObstacle& o = d.obstacles[std::size_t(i)];
    for (int c = 0; c < 3; ++c) ps.push_back({K::ObstacleTranslation, i, c, o.name + ".t" + xyz[c]});
    for (int c = 0; c < 3; ++c) ps.push_back({K::ObstacleEulerXYZ, i, c, o.name + ".rot_" + xyz[c]});
    const int ns = o.surface ? sizeCount(*o.surface) : 0;
    for (int c = 0; c < ns; ++c) ps.push_back({K::ObstacleDimension, i, c, o.name + ".size" + std::to_string(c)});
  }
  return ps;
}

namespace {
double getSize(const Surface& s, int c) {
  if (const auto* x = dynamic_cast<const CylinderSurface*>(&s)) return x->radius();
  if (const auto* x = dynamic_cast<const SphereSurface*>(&s)) return x->radius();
  if (const auto* x = dynamic_cast<const EllipsoidSurface*>(&s)) return x->radii()[c];
  if (const auto* x = dynamic_cast<const TorusSurface*>(&s)) return c == 0 ? x->majorRadius() : x->minorRadius();
  throw WrappingError("surface '" + s.typeName() + "' has no size parameters");
}

std::shared_ptr<const Surface> withSize(const Surface& s, int c, double v) {
  if (dynamic_cast<const CylinderSurface*>(&s)) return std::make_shared<CylinderSurface>(v);
  if (dynamic_cast<const SphereSurface*>(&s)) return std::make_shared<SphereSurface>(v);
  if (const auto* x = dynamic_cast<const EllipsoidSurface*>(&s)) {
    Vector3d r = x->radii();
    r[c] = v;
    return std::make_shared<EllipsoidSurface>(r, x->options());
  }
  if (const auto* x = dynamic_cast<const TorusSurface*>(&s))
    return std::make_shared<TorusSurface>(c == 0 ? v : x->majorRadius(), c == 1 ? v : x->minorRadius(), x->options());
  throw WrappingError("surface '" + s.typeName() + "' has no size parameters");
}
}  // namespace

Eigen::VectorXd getMuscleParameterValues(const MuscleDescription& d, const std::vector<MuscleParameter>& params) {
  using K = MuscleParameter::Kind;
  Eigen::VectorXd v(params.size());
  for (std::size_t p = 0; p < params.size(); ++p) {
    const MuscleParameter& mp = params[p];
    if (mp.kind == K::PointLocation) {
      v[Eigen::Index(p)] = d.points.at(std::size_t(mp.index)).p_B[mp.component];
      continue;
    }
    const MuscleObstacle& o = d.obstacles.at(std::size_t(mp.index));
    if (mp.kind == K::ObstacleTranslation) v[Eigen::Index(p)] = o.translation_B[mp.component];
    if (mp.kind == K::ObstacleEulerXYZ) v[Eigen::Index(p)] = o.euler_xyz[mp.component];
    if (mp.kind == K::ObstacleDimension) v[Eigen::Index(p)] = getSize(*o.surface, mp.component);
  }
  return v;
}

MuscleDescription withMuscleParameterValues(const MuscleDescription& d0, const std::vector<MuscleParameter>& params,
                                            const Eigen::VectorXd& values) {
  using K = MuscleParameter::Kind;
  if (values.size() != Eigen::Index(params.size()))
    throw WrappingError("muscle '" + d0.muscle + "': " + std::to_string(values.size()) +
                                " parameter values, expected " + std::to_string(params.size()));
  MuscleDescription d = d0;
  for (std::size_t p = 0; p < params.size(); ++p) {
    const MuscleParameter& mp = params[p];
    const double x = values[Eigen::Index(p)];
    if (mp.kind == K::PointLocation) {
      d.points.at(std::size_t(mp.index)).p_B[mp.component] = x;
      continue;
    }
    MuscleObstacle& o = d.obstacles.at(std::size_t(mp.index));
    if (mp.kind == K::ObstacleTranslation) o.translation_B[mp.component] = x;
    if (mp.kind == K::ObstacleEulerXYZ) o.euler_xyz[mp.component] = x;
    if (mp.kind == K::ObstacleDimension) o.surface = withSize(*o.surface, mp.component, x);
  }
  return d;
}

SolverOptions MuscleSensitivityEvaluator::defaultOptions() {
  SolverOptions o;
  o.tolerance = 1e-12;  // derivatives assume eps = 0; far below any FD step
  o.check_crossing = false;  // as the engine's muscle paths (engine/src/muscle_path.cpp)
  return o;
}

MuscleSensitivityEvaluator::MuscleSensitivityEvaluator(MuscleDescription d, const SolverOptions& options)
    : options_(options) {
  setDescription(std::move(d));
}

void MuscleSensitivityEvaluator::setDescription(MuscleDescription d) {
  validate(d);
  const bool same_shape = d.points.size() == d_.points.size();
  d_ = std::move(d);
  if (!same_shape) warm_.assign(d_.points.size() - 1, WarmStart{});
  reproject_ = true;
}

std::vector<Isometry3d> MuscleSensitivityEvaluator::bodyPoses(const Eigen::VectorXd& q) const {
  std::vector<Isometry3d> X(d_.bodies.size(), Isometry3d::Identity());
  for (std::size_t b = 1; b < d_.bodies.size(); ++b) {
    const TreeBody& tb = d_.bodies[b];
    Isometry3d X_FM = Isometry3d::Identity();
    if (tb.coordinate >= 0) {
      const double qc = q[tb.coordinate];
      if (tb.slider)
        X_FM.translation() = qc * tb.axis_F;
      else
        X_FM.linear() = Eigen::AngleAxisd(qc, tb.axis_F).toRotationMatrix();
    }
    X[b] = X[std::size_t(tb.parent)] * tb.X_PF * X_FM * tb.X_BM.inverse();
  }
  return X;
}

namespace {

using Field = std::vector<std::vector<RigidVelocity>>;  // [coordinate][body]

void checkEvaluateArgs(const MuscleDescription& d, const Eigen::VectorXd& q,
                       const std::vector<MuscleParameter>& params) {
  using K = MuscleParameter::Kind;
  const int nq = d.num_coordinates;
  if (q.size() != nq)
    throw WrappingError("muscle '" + d.muscle + "': q has " + std::to_string(q.size()) +
                                " entries, expected " + std::to_string(nq));
  for (const MuscleParameter& p : params) {
    const int limit = p.kind == K::PointLocation ? int(d.points.size()) : int(d.obstacles.size());
    if (p.index < 0 || p.index >= limit || p.component < 0 || p.component > 2)
      throw WrappingError("muscle '" + d.muscle + "': parameter '" + p.name + "' has a bad index");
  }
}

// Velocity field of every body per unit qdot_j: the subtree below coordinate j's
// joint turns about (or slides along) the joint axis.
Field coordinateVelocityFields(const MuscleDescription& d, const std::vector<Isometry3d>& X) {
  const int nq = d.num_coordinates, nb = int(d.bodies.size());
  Field field(static_cast<std::size_t>(nq), std::vector<RigidVelocity>(static_cast<std::size_t>(nb)));
  for (int b = 1; b < nb; ++b) {
    const TreeBody& tb = d.bodies[std::size_t(b)];
    if (tb.coordinate < 0) continue;
    const Isometry3d X_GF = X[std::size_t(tb.parent)] * tb.X_PF;
    const Vector3d axis_G = X_GF.linear() * tb.axis_F;
    RigidVelocity f;
    if (tb.slider) {
      f.v_ref = axis_G;
    } else {
      f.w = axis_G;
      f.p_ref = X_GF.translation();
    }
    for (int c = b; c < nb; ++c) {  // descendants of b (parents precede children)
      int a = c;
      while (a > b) a = d.bodies[std::size_t(a)].parent;
      if (a != b) continue;
      RigidVelocity& g = field[std::size_t(tb.coordinate)][std::size_t(c)];
      g.w += f.w;
      g.v_ref += f.v_ref + f.w.cross(g.p_ref - f.p_ref);
    }
  }
  return field;
}

// NGV problem of segment k (points k, k+1); `used` gets the obstacle indices in it.
PathProblem segmentProblem(const MuscleDescription& d, const std::vector<Isometry3d>& X, std::size_t k,
                           std::vector<int>& used, MuscleSensitivity& out) {
  const MusclePoint &A = d.points[k], &B = d.points[k + 1];
  PathProblem pb;
  pb.origin_G = X[std::size_t(A.body)] * A.p_B;
  pb.insertion_G = X[std::size_t(B.body)] * B.p_B;
  for (int oi : d.segment_obstacles[k]) {
    const MuscleObstacle& mo = d.obstacles[std::size_t(oi)];
    Obstacle o;
    o.surface = mo.surface;
    o.X_GS = X[std::size_t(mo.body)] * obstaclePose_B(mo);
    o.name = mo.name;
    if (mo.hint_S) o.hint_G = o.X_GS * *mo.hint_S;
    const Isometry3d X_SG = o.X_GS.inverse();
    // As the engine: an end point inside the obstacle skips it for this frame.
    if (o.surface->signedDistance(X_SG * pb.origin_G) <= 0 || o.surface->signedDistance(X_SG * pb.insertion_G) <= 0) {
      out.message += "segment " + std::to_string(k + 1) + ": end point inside '" + mo.name + "', skipped; ";
      continue;
    }
    pb.obstacles.push_back(o);
    used.push_back(oi);
  }
  return pb;
}

// After setDescription: the warm start's contact points back onto the (new) surfaces.
void reprojectWarmStart(const PathProblem& pb, WarmStart& warm) {
  if (!(warm.valid && warm.geodesics.size() == pb.obstacles.size())) return;
  for (std::size_t l = 0; l < pb.obstacles.size(); ++l) {
    if (!warm.in_contact[l]) continue;
    const Surface& srf = *pb.obstacles[l].surface;
    GeodesicParams& g = warm.geodesics[l];
    g.p_S = srf.projectToSurface(g.p_S);
    const Vector3d N = srf.normal(g.p_S);
    g.t_S = (g.t_S - g.t_S.dot(N) * N).normalized();
  }
}

// Velocities of segment k's end points and obstacles per unit qdot_j.
std::vector<CoordinateRates> segmentRates(const MuscleDescription& d, const Field& field, std::size_t k,
                                          const std::vector<int>& used) {
  const int nq = d.num_coordinates;
  const MusclePoint &A = d.points[k], &B = d.points[k + 1];
  std::vector<CoordinateRates> rates(static_cast<std::size_t>(nq));
  for (int j = 0; j < nq; ++j) {
    rates[std::size_t(j)].origin = field[std::size_t(j)][std::size_t(A.body)];
    rates[std::size_t(j)].insertion = field[std::size_t(j)][std::size_t(B.body)];
    for (int oi : used)
      rates[std::size_t(j)].obstacles.push_back(field[std::size_t(j)][std::size_t(d.obstacles[std::size_t(oi)].body)]);
  }
  return rates;
}

// The parameters that touch segment k, as path parameters; `from` gets their indices in params.
std::vector<PathParameter> segmentParameters(const MuscleDescription& d, const std::vector<Isometry3d>& X,
                                             const std::vector<MuscleParameter>& params, std::size_t k,
                                             const std::vector<int>& used, std::vector<int>& from) {
  using K = MuscleParameter::Kind;
  std::vector<PathParameter> sp;
  for (int p = 0; p < int(params.size()); ++p) {
    const MuscleParameter& mp = params[std::size_t(p)];
    if (mp.kind == K::PointLocation) {
      const Matrix3d& R = X[std::size_t(d.points[std::size_t(mp.index)].body)].linear();
      if (std::size_t(mp.index) == k) sp.push_back(PathParameter::origin(R.col(mp.component), mp.name));
      else if (std::size_t(mp.index) == k + 1) sp.push_back(PathParameter::insertion(R.col(mp.component), mp.name));
      else continue;
      from.push_back(p);
      continue;
    }
    const auto it = std::find(used.begin(), used.end(), mp.index);
    if (it == used.end()) continue;
    const int l = int(it - used.begin());
    const MuscleObstacle& mo = d.obstacles[std::size_t(mp.index)];
    const Matrix3d& R = X[std::size_t(mo.body)].linear();
    if (mp.kind == K::ObstacleTranslation) sp.push_back(PathParameter::translation(l, R.col(mp.component), mp.name));
    if (mp.kind == K::ObstacleEulerXYZ)
      sp.push_back(PathParameter::rotation(l, R * eulerAxis_B(mo.euler_xyz, mp.component), mp.name));
    if (mp.kind == K::ObstacleDimension) sp.push_back(PathParameter::dimension(l, mp.component, mp.name));
    from.push_back(p);
  }
  return sp;
}

// Sums segment k's sensitivities into the muscle's.
void addSegment(std::size_t k, const PathSensitivity& s, const std::vector<int>& from, const std::vector<int>& used,
                const WarmStart& warm, MuscleSensitivity& out) {
  if (!s.ok) {
    out.ok = false;
    out.message += "segment " + std::to_string(k + 1) + ": " + s.message + "; ";
  }
  out.length += s.length;
  out.moment_arm += s.moment_arm;
  out.path_error = std::max(out.path_error, s.path_error);
  for (std::size_t c = 0; c < from.size(); ++c) {
    out.dlength[from[c]] += s.dlength[Eigen::Index(c)];
    out.dmoment_arm.col(from[c]) += s.dmoment_arm.col(Eigen::Index(c));
  }
  for (std::size_t l = 0; l < used.size(); ++l)
    out.in_contact[std::size_t(used[l])] = warm.in_contact.size() > l && warm.in_contact[l];
}

}  // namespace

MuscleSensitivity MuscleSensitivityEvaluator::evaluate(const Eigen::VectorXd& q,
                                                       const std::vector<MuscleParameter>& params) {
  const int nq = d_.num_coordinates, np = int(params.size());
  checkEvaluateArgs(d_, q, params);
  const std::vector<Isometry3d> X = bodyPoses(q);
  const Field field = coordinateVelocityFields(d_, X);

  MuscleSensitivity out;
  out.moment_arm = Eigen::VectorXd::Zero(nq);
  out.dlength = Eigen::RowVectorXd::Zero(np);
  out.dmoment_arm = Eigen::MatrixXd::Zero(nq, np);
  out.in_contact.assign(d_.obstacles.size(), false);
  for (std::size_t k = 0; k + 1 < d_.points.size(); ++k) {
    std::vector<int> used;  // obstacle indices in this segment's problem
    const PathProblem pb = segmentProblem(d_, X, k, used, out);
    WarmStart& warm = warm_[k];
    if (reproject_) reprojectWarmStart(pb, warm);
    const PathSolution sol = solvePath(pb, warm, options_);
    if (sol.status != SolveStatus::Converged) {
      out.ok = false;
      out.message += "segment " + std::to_string(k + 1) + ": " + toString(sol.status) + " " + sol.message + "; ";
    }
    const std::vector<CoordinateRates> rates = segmentRates(d_, field, k, used);
    std::vector<int> from;
    const std::vector<PathParameter> sp = segmentParameters(d_, X, params, k, used, from);
    const PathSensitivity s = calcPathSensitivity(pb, warm, rates, sp);
    addSegment(k, s, from, used, warm, out);
  }
  reproject_ = false;
  return out;
}

MomentArmFit calcMomentArmFit(MuscleSensitivityEvaluator& ev, const Eigen::MatrixXd& Q,
                              const Eigen::MatrixXd& r_target, const std::vector<MuscleParameter>& params) {
  const MuscleDescription& d = ev.description();
  const Eigen::Index N = Q.rows(), nq = d.num_coordinates, np = Eigen::Index(params.size());
  if (Q.cols() != nq || r_target.rows() != N || r_target.cols() != nq)
    throw WrappingError("muscle '" + d.muscle + "': configurations " + std::to_string(Q.rows()) + "x" +
                                std::to_string(Q.cols()) + " and targets " + std::to_string(r_target.rows()) + "x" +
                                std::to_string(r_target.cols()) + ", expected N x " + std::to_string(nq) + " both");
  MomentArmFit fit;
  fit.residual = Eigen::VectorXd::Zero(N * nq);
  fit.jacobian = Eigen::MatrixXd::Zero(N * nq, np);
  for (Eigen::Index n = 0; n < N; ++n) {
    const MuscleSensitivity s = ev.evaluate(Q.row(n).transpose(), params);
    if (!s.ok && fit.ok) {
      fit.ok = false;
      fit.message = "configuration " + std::to_string(n) + ": " + s.message;
    }
    for (Eigen::Index j = 0; j < nq; ++j) {
      if (std::isnan(r_target(n, j))) continue;
      fit.residual[n * nq + j] = r_target(n, j) - s.moment_arm[j];
      // np == 0 (residuals only): no row to copy; row() of a 0-column matrix offsets a null pointer (UB).
      if (np > 0) fit.jacobian.row(n * nq + j) = -s.dmoment_arm.row(j);
    }
  }
  fit.cost = fit.residual.squaredNorm();
  return fit;
}

}  // namespace sinew::wrapping
