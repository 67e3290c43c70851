// Muscle path description (points, obstacles, segment assignment) and the
// per-frame path solve / kinematics / force application. See muscle_path.hpp.
#include <sinew/engine/errors.hpp>
#include <sinew/engine/muscle_path.hpp>
#include <sinew/wrapping/opensim_cylinder.hpp>
#include <sinew/wrapping/surfaces_shapes.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <sstream>

namespace sinew::engine {

using wrapping::CylinderWrapSide;
using wrapping::offFiniteCylinder;
using wrapping::openSimConstrainedCylinderWraps;
using wrapping::openSimCylinderWrapSide;
using wrapping::windingSense;

namespace {

// Segments shorter than this carry no direction (coincident stations) [m].
constexpr double kMinSegmentLength = 1e-12;

Eigen::Vector3d toEigen(const SimTK::Vec3& v) { return {v[0], v[1], v[2]}; }
SimTK::Vec3 toSimTK(const Eigen::Vector3d& v) { return {v[0], v[1], v[2]}; }

Eigen::Isometry3d toEigen(const SimTK::Transform& X) {
  Eigen::Isometry3d E = Eigen::Isometry3d::Identity();
  const SimTK::Mat33& R = X.R().asMat33();
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) E.linear()(i, j) = R(i, j);
  E.translation() = toEigen(X.p());
  return E;
}

std::string where(const models::Model& m) {
  return m.source_file.empty() ? "model '" + m.name + "'" : m.source_file;
}

// Names the one-sided cylinders of a solved segment whose contact winds the other
// way from OpenSim's choice of side (`sides[j]`: openSimCylinderWrapSide of prob
// obstacle j, decided; empty for the others); "" when none.
std::string wrongWay(const MusclePathDef& def, const SegmentDef& seg, const std::vector<size_t>& used,
                     const std::vector<std::optional<CylinderWrapSide>>& sides, const wrapping::PathProblem& prob,
                     const wrapping::PathSolution& sol) {
  std::string out;
  for (size_t j = 0; j < used.size() && j < sol.obstacles.size(); ++j) {
    const auto& os = sol.obstacles[j];
    if (!sides[j] || !os.in_contact) continue;
    const Eigen::Isometry3d X_SG = prob.obstacles[j].X_GS.inverse();
    if (windingSense(X_SG * os.P_G, X_SG.linear() * os.t_P_G) != sides[j]->sense)
      out += (out.empty() ? "" : ", ") + ("'" + def.obstacles[seg.obstacles[used[j]]].name + "' wraps against its quadrant");
  }
  return out;
}

// Solves `prob` again after a one-sided cylinder wound the wrong way or the solve
// failed: first the forced (one-sided) obstacles alone, started from OpenSim's
// side (`sides[j]->helix`: the closed-form wrap of obstacle j on its side,
// openSimCylinderWrapSide; the exact solution when it is the only one), then the
// whole segment warm from there (the other obstacles touch down as the straight
// line penetrates them). `warm` receives the final warm start.
wrapping::PathSolution solveOneSidedFirst(const wrapping::PathProblem& prob,
                                          const std::vector<std::optional<CylinderWrapSide>>& sides,
                                          wrapping::WarmStart& warm, PathSolverFn solver,
                                          const wrapping::SolverOptions& options) {
  wrapping::PathProblem only = prob;
  only.obstacles.clear();
  std::vector<size_t> where;
  wrapping::WarmStart first;
  first.valid = true;
  for (size_t j = 0; j < prob.obstacles.size(); ++j)
    if (prob.obstacles[j].forced) {
      only.obstacles.push_back(prob.obstacles[j]);
      where.push_back(j);
      first.valid = first.valid && sides[j].has_value();
      first.geodesics.push_back(sides[j] ? sides[j]->helix : wrapping::GeodesicParams{});
      first.in_contact.push_back(true);
    }
  if (!first.valid) first = wrapping::WarmStart{};  // cold, from the hints
  const wrapping::PathSolution alone = solver(only, first, options);
  warm.geodesics.assign(prob.obstacles.size(), wrapping::GeodesicParams{});
  warm.in_contact.assign(prob.obstacles.size(), false);
  if (first.valid)
    for (size_t j = 0; j < where.size(); ++j) {
      warm.geodesics[where[j]] = first.geodesics[j];
      warm.in_contact[where[j]] = first.in_contact[j];
    }
  warm.valid = first.valid;
  wrapping::PathSolution sol = solver(prob, warm, options);
  sol.iterations += alone.iterations;
  return sol;
}

}  // namespace

std::string WrapAssignment::describe() const {
  std::ostringstream os;
  os << muscle << ": " << pathwrap << " (" << wrap_object << ") on segment " << segment + 1 << "-"
     << segment + 2 << (from_range ? " [range]" : " [nearest at default pose, distance ")
     ;
  if (!from_range) os << distance << " m]";
  return os.str();
}

int MusclePathDef::numWrappedSegments() const {
  int n = 0;
  for (const auto& s : segments) n += s.obstacles.empty() ? 0 : 1;
  return n;
}

std::shared_ptr<const wrapping::Surface> makeSurface(const models::WrapObject& w, const std::string& file,
                                                     std::string* why) {
  const std::string who = file + ": wrap object '" + w.name + "'";
  try {
    switch (w.shape) {
      case models::WrapShape::Cylinder:
        return std::make_shared<wrapping::CylinderSurface>(w.radius);
      case models::WrapShape::Sphere:
        return std::make_shared<wrapping::SphereSurface>(w.radius);
      case models::WrapShape::Ellipsoid:
        return std::make_shared<wrapping::EllipsoidSurface>(
            Eigen::Vector3d(w.dimensions[0], w.dimensions[1], w.dimensions[2]));
      case models::WrapShape::Torus:
        // OpenSim WrapTorus: outer_radius = ring (major) radius, inner_radius = tube radius.
        return std::make_shared<wrapping::TorusSurface>(w.outer_radius, w.inner_radius);
    }
  } catch (const std::invalid_argument& e) {
    throw ModelError(who + ": " + e.what());
  }
  if (why) *why = who + ": unknown wrap shape";
  return nullptr;
}

std::optional<SimTK::Vec3> quadrantHint(const models::WrapObject& w, const std::string& file) {
  std::string q = w.quadrant;
  q.erase(std::remove_if(q.begin(), q.end(), [](char c) { return std::isspace(static_cast<unsigned char>(c)); }),
          q.end());
  std::transform(q.begin(), q.end(), q.begin(), [](char c) { return static_cast<char>(std::tolower(c)); });
  if (q.empty() || q == "all") return std::nullopt;
  double sign = 1;
  if (q[0] == '-' || q[0] == '+') {
    sign = q[0] == '-' ? -1 : 1;
    q = q.substr(1);
  }
  int axis = -1;
  if (q == "x") axis = 0;
  if (q == "y") axis = 1;
  if (q == "z") axis = 2;
  if (axis < 0)
    throw ModelError(file + ": wrap object '" + w.name + "': quadrant '" + w.quadrant +
                     "' (expected all, x, -x, y, -y, z or -z)");
  // A point on the surface on the requested side (size along that axis).
  double size = w.radius;
  if (w.shape == models::WrapShape::Ellipsoid) size = w.dimensions[axis];
  if (w.shape == models::WrapShape::Torus) size = w.outer_radius;
  SimTK::Vec3 h(0);
  h[axis] = sign * size;
  return h;
}

namespace {

// The obstacle of PathWrap pw on wrap object w (surface made by makeSurface):
// body, pose, quadrant hint and, for a cylinder, radius, half length and the
// one-sided (quadrant) axis and sign.
ObstacleDef obstacleDef(const Assembly& assembly, const models::WrapObject& w, const models::PathWrap& pw,
                        const std::shared_ptr<const wrapping::Surface>& surface, const std::string& file) {
  ObstacleDef ob;
  ob.name = w.name;
  ob.pathwrap = pw.name;
  ob.body = assembly.bodyIndex(w.body, "wrap object '" + w.name + "'");
  ob.X_BS = SimTK::Transform(bodyFixedXYZ(w.xyz_body_rotation), toVec3(w.translation));
  ob.surface = surface;
  ob.hint_S = quadrantHint(w, file);
  if (w.shape == models::WrapShape::Cylinder) {
    ob.cylinder_radius = w.radius;
    if (w.length > 0) ob.half_length = 0.5 * w.length;
    if (ob.hint_S) {
      const SimTK::Vec3& h = *ob.hint_S;
      for (int a = 0; a < 2; ++a)
        if (h[a] != 0) {
          ob.one_sided_axis = a;
          ob.one_sided_sign = h[a] > 0 ? 1 : -1;
        }
    }
  }
  return ob;
}

// Picks the candidate segment (0-based a-1 .. b-2; a, b: 1-based point indices)
// the obstacle intersects or lies nearest to at the default pose `s`: its index
// (`best`, first candidate: stays valid even if every distance is NaN), distance
// and position along it.
void nearestSegment(const SimTK::SimbodyMatterSubsystem& matter, const SimTK::State& s, const MusclePathDef& def,
                    const ObstacleDef& ob, int a, int b, int& best, double& best_d, double& best_lambda) {
  const SimTK::Transform X_GS = matter.getMobilizedBody(ob.body).getBodyTransform(s) * ob.X_BS;
  best = a - 1;
  best_d = std::numeric_limits<double>::infinity();
  best_lambda = 0;
  for (int k = a - 1; k <= b - 2; ++k) {
    const auto& A = def.points[k];
    const auto& B = def.points[k + 1];
    const SimTK::Vec3 pA = matter.getMobilizedBody(A.body).findStationLocationInGround(s, A.p_B);
    const SimTK::Vec3 pB = matter.getMobilizedBody(B.body).findStationLocationInGround(s, B.p_B);
    double lambda = 0;
    const double d = ob.surface->minDistanceOnSegment(toEigen(~X_GS * pA), toEigen(~X_GS * pB), lambda);
    if (d < best_d) {
      best_d = d;
      best = k;
      best_lambda = lambda;
    }
  }
}

// The coordinate of a conditional / moving point: index into the assembly's
// coordinates; ModelError naming the point when the model has none of that name.
const CoordinateInfo& pointCoordinate(const Assembly& assembly, const std::string& name, const std::string& who) {
  const int c = assembly.findCoordinate(name);
  if (c < 0) throw ModelError(who + ": unknown coordinate '" + name + "'");
  return assembly.coordinates()[static_cast<size_t>(c)];
}

// Condition and location functions of path point `pp`; a function without a
// coordinate is constant (its value at 0, as OpenSim). `st` (the point's station)
// receives the location at the default pose `s`.
PathPointMotion pointMotion(const Assembly& assembly, const SimTK::State& s, const models::PathPoint& pp,
                            const std::string& who, Station& st) {
  PathPointMotion pm;
  if (pp.isConditional()) {
    const CoordinateInfo& c = pointCoordinate(assembly, pp.condition_coordinate, who);
    if (!(pp.condition_min <= pp.condition_max))
      throw ModelError(who + ": conditional range " + std::to_string(pp.condition_min) + " " +
                       std::to_string(pp.condition_max) + " (expected min <= max)");
    pm.condition_q = c.q_index;
    pm.condition_min = pp.condition_min;
    pm.condition_max = pp.condition_max;
  }
  for (size_t k = 0; k < 3; ++k) {
    const models::FunctionPtr& f = pp.location_functions[k];
    if (!f) continue;
    if (pp.location_coordinates[k].empty()) {
      st.p_B[static_cast<int>(k)] = f->value(0.0);
      continue;
    }
    const CoordinateInfo& c = pointCoordinate(assembly, pp.location_coordinates[k], who);
    if (!c.qdot_is_u)  // the point's motion below is dp/dq * u[u_index]
      throw ModelError(who + ": a MovingPathPoint driven by coordinate '" + c.name + "', a rotation of joint '" +
                       c.joint + "' (Ball or Free, whose speeds are not the coordinates' rates): unsupported");
    pm.functions[k] = f;
    pm.q_index[k] = c.q_index;
    pm.u_index[k] = c.u_index;
    pm.q_min[k] = c.range_min;
    pm.q_max[k] = c.range_max;
    st.p_B[static_cast<int>(k)] = f->value(std::clamp(s.getQ()[c.q_index], c.range_min, c.range_max));
  }
  return pm;
}

}  // namespace

std::vector<MusclePathDef> buildMusclePaths(const Assembly& assembly, const SimTK::State& s,
                                            std::vector<WrapAssignment>* assignments,
                                            std::vector<std::string>* warnings, bool strict) {
  const models::Model& model = assembly.model();
  const std::string file = where(model);
  const auto& matter = assembly.matter();
  std::vector<MusclePathDef> defs;
  for (const auto& m : model.muscles) {
    MusclePathDef def;
    def.muscle = m.name;
    const std::string mwhere = "muscle '" + m.name + "'";
    if (m.path.size() < 2)
      throw ModelError(file + ": " + mwhere + ": a path needs at least 2 points, got " +
                       std::to_string(m.path.size()));
    for (size_t i = 0; i < m.path.size(); ++i) {
      const auto& pp = m.path[i];
      const std::string pwhere = "path point " + std::to_string(i + 1) + " ('" + pp.name + "') of " + mwhere;
      Station st;
      st.body = assembly.bodyIndex(pp.body, pwhere);
      st.p_B = toVec3(pp.location);
      def.points.push_back(st);
      if (pp.isConditional() || pp.isMoving()) {
        if (def.motion.empty()) def.motion.resize(m.path.size());
        def.motion[i] = pointMotion(assembly, s, pp, file + ": " + pwhere, def.points.back());
      }
    }
    const int n_seg = static_cast<int>(def.points.size()) - 1;
    def.segments.resize(n_seg);
    for (int k = 0; k < n_seg; ++k) def.segments[k].first_point = k;
    std::vector<double> lambda_of;  // position of each obstacle along its segment

    for (const auto& pw : m.wraps) {
      const std::string wwhere = mwhere + ", PathWrap '" + pw.name + "'";
      const models::WrapObject* w = model.findWrapObject(pw.wrap_object);
      if (!w) throw ModelError(file + ": " + wwhere + ": unknown wrap object '" + pw.wrap_object + "'");
      if (!w->active) {
        if (warnings) warnings->push_back(file + ": " + wwhere + ": wrap object '" + w->name + "' inactive, ignored");
        continue;
      }
      std::string why;
      auto surface = makeSurface(*w, file, &why);
      if (!surface) {
        if (strict) throw ModelError(why + " (" + wwhere + ")");
        if (warnings) warnings->push_back(why + "; " + wwhere + " ignored (straight segment)");
        continue;
      }
      const ObstacleDef ob = obstacleDef(assembly, *w, pw, surface, file);

      // Candidate segments: OpenSim range (1-based point indices, -1 = path end).
      int a = pw.range[0], b = pw.range[1];
      const bool from_range = a > 0 || b > 0;
      if (a <= 0) a = 1;
      if (b <= 0) b = n_seg + 1;
      if (a >= b || b > n_seg + 1)
        throw ModelError(file + ": " + wwhere + ": range " + std::to_string(pw.range[0]) + " " +
                         std::to_string(pw.range[1]) + " (expected 1 <= first < last <= " +
                         std::to_string(n_seg + 1) + ", or -1 -1)");
      int best = a - 1;
      double best_d = 0, best_lambda = 0;
      nearestSegment(matter, s, def, ob, a, b, best, best_d, best_lambda);
      const int idx = static_cast<int>(def.obstacles.size());
      def.obstacles.push_back(ob);
      lambda_of.push_back(best_lambda);
      def.segments[best].obstacles.push_back(idx);
      if (assignments) {
        WrapAssignment wa;
        wa.muscle = m.name;
        wa.pathwrap = pw.name;
        wa.wrap_object = w->name;
        wa.segment = best;
        wa.from_range = from_range && (b - a == 1);
        wa.distance = best_d;
        assignments->push_back(wa);
      }
    }
    // Obstacles on one segment are visited in order along it (origin -> insertion).
    for (auto& seg : def.segments)
      std::stable_sort(seg.obstacles.begin(), seg.obstacles.end(),
                       [&](int i, int j) { return lambda_of[i] < lambda_of[j]; });
    defs.push_back(std::move(def));
  }
  return defs;
}

namespace {

// Clears the per-frame results of `ps` and sizes its per-segment state for `def`.
void resetPathState(const MusclePathDef& def, MusclePathState& ps) {
  ps.stations.clear();
  ps.p_G.clear();
  ps.straight.clear();
  ps.iterations = 0;
  ps.path_error = 0;
  ps.converged = true;
  ps.message.clear();
  ps.geodesic_length = 0;
  if (ps.warm.size() != def.segments.size()) ps.warm.resize(def.segments.size());
  if (ps.problems.size() != def.segments.size()) ps.problems.resize(def.segments.size());
  ps.in_contact.assign(def.obstacles.size(), false);
  ps.wrap_skipped.assign(def.obstacles.size(), 0);
}

void pushStation(MusclePathState& ps, const Station& st, const SimTK::Vec3& p_G, bool straight_to_next) {
  ps.stations.push_back(st);
  ps.p_G.push_back(p_G);
  ps.straight.push_back(straight_to_next ? 1 : 0);
}

SimTK::Vec3 stationG(const SimTK::SimbodyMatterSubsystem& matter, const SimTK::State& s, const Station& st) {
  return matter.getMobilizedBody(st.body).findStationLocationInGround(s, st.p_B);
}

// Fills prob.obstacles with the obstacles of segment k (`seg`) that are in the path
// this frame, posed with their bodies; `used` receives their indices into
// seg.obstacles, `sides` OpenSim's side of each one-sided cylinder whose side is
// decided (per prob obstacle). Returns how many are in the path.
// An obstacle with a segment end point inside it cannot be wrapped (the path
// would start inside the surface): it is skipped for this frame, as OpenSim skips
// such a wrap, and the diagnostics say so (on the first attempt). A one-sided
// (quadrant) cylinder is in the path only where OpenSim's rule wraps it, and is
// then forced onto its side; one flagged in `off_cylinder` (its contact lay wholly
// beyond the cylinder's length in an earlier attempt) is left out.
size_t assembleSegmentProblem(const SimTK::SimbodyMatterSubsystem& matter, const SimTK::State& s,
                              const MusclePathDef& def, const SegmentDef& seg, size_t k, size_t attempt,
                              const std::vector<char>& off_cylinder, wrapping::PathProblem& prob,
                              std::vector<size_t>& used, std::vector<std::optional<CylinderWrapSide>>& sides,
                              std::vector<char>& skipped, std::string& message) {
  used.clear();
  sides.assign(seg.obstacles.size(), std::nullopt);
  prob.obstacles.resize(seg.obstacles.size());
  size_t n_used = 0;
  for (size_t i = 0; i < seg.obstacles.size(); ++i) {
    const ObstacleDef& ob = def.obstacles[seg.obstacles[i]];
    const SimTK::Transform X_GS = matter.getMobilizedBody(ob.body).getBodyTransform(s) * ob.X_BS;
    const Eigen::Isometry3d X_GS_e = toEigen(X_GS);
    const Eigen::Isometry3d X_SG_e = X_GS_e.inverse();
    const Eigen::Vector3d a_S = X_SG_e * prob.origin_G, b_S = X_SG_e * prob.insertion_G;
    if (ob.surface->signedDistance(a_S) <= 0 || ob.surface->signedDistance(b_S) <= 0) {
      skipped[seg.obstacles[i]] = 1;
      if (attempt == 0)
        message += "segment " + std::to_string(k + 1) + ": end point inside wrap object '" + ob.name +
                   "': wrap skipped; ";
      continue;
    }
    if (off_cylinder[i]) continue;
    const bool one_sided = ob.one_sided_axis >= 0;
    if (one_sided &&
        !openSimConstrainedCylinderWraps(a_S, b_S, ob.cylinder_radius, ob.one_sided_axis, ob.one_sided_sign))
      continue;
    wrapping::Obstacle& o = prob.obstacles[n_used++];
    used.push_back(i);
    o.surface = ob.surface;
    o.X_GS = X_GS_e;
    o.name = ob.name;
    o.forced = one_sided;
    o.hint_G.reset();
    if (ob.hint_S) o.hint_G = toEigen(X_GS * *ob.hint_S);
    if (one_sided) {
      // OpenSim's side for this frame: start mid-arc of its wrap.
      const CylinderWrapSide side = openSimCylinderWrapSide(a_S, b_S, ob.cylinder_radius, ob.one_sided_axis,
                                                            ob.one_sided_sign);
      if (side.decided) {
        o.hint_G = X_GS_e * side.mid;
        sides[n_used - 1] = side;
      }
    }
  }
  prob.obstacles.resize(n_used);
  return n_used;
}

// After the first solve of segment k: when a one-sided cylinder wound the other
// way round (a warm start, or Newton from the hint converging to the other side's
// wrap), a decided one-sided contact let go, or the solve failed (Newton from the
// hint can stall at max_iterations on the wrong side of a thin cylinder), `sol` is
// solved again, once, from OpenSim's side in closed form (solveOneSidedFirst).
void resolveOneSided(const MusclePathDef& def, const SegmentDef& seg, size_t k, const std::vector<size_t>& used,
                     const std::vector<std::optional<CylinderWrapSide>>& sides, const wrapping::PathProblem& prob,
                     wrapping::WarmStart& warm, PathSolverFn solver, const wrapping::SolverOptions& options,
                     wrapping::PathSolution& sol, std::string& message) {
  const size_t n_used = prob.obstacles.size();
  bool any_forced = false, released = false;  // released: a decided one-sided contact let go
  for (size_t j = 0; j < n_used; ++j) {
    any_forced = any_forced || prob.obstacles[j].forced;
    released = released || (j < sol.obstacles.size() && sides[j] && !sol.obstacles[j].in_contact);
  }
  if (!(any_forced &&
        (sol.status != wrapping::SolveStatus::Converged || released || !wrongWay(def, seg, used, sides, prob, sol).empty())))
    return;
  const int it = sol.iterations;
  const std::string failed = sol.status != wrapping::SolveStatus::Converged
                                 ? std::string(wrapping::toString(sol.status))
                                 : released ? "one-sided contact released" : "";
  sol = solveOneSidedFirst(prob, sides, warm, solver, options);
  sol.iterations += it;
  if (!failed.empty() && sol.status == wrapping::SolveStatus::Converged)
    message += "segment " + std::to_string(k + 1) + ": " + failed +
               ", solved again from the one-sided cylinders' closed-form wrap; ";
  const std::string still = wrongWay(def, seg, used, sides, prob, sol);
  if (!still.empty()) message += "segment " + std::to_string(k + 1) + ": " + still + "; ";
}

// OpenSim's finite WrapCylinder (opensim_cylinder.hpp): flags in `off_cylinder`
// every used cylinder whose contact lies wholly beyond its length; true when any
// was flagged (the segment is then solved again without them).
bool leaveOutOffCylinder(const MusclePathDef& def, const SegmentDef& seg, const std::vector<size_t>& used,
                         const wrapping::PathProblem& prob, const wrapping::PathSolution& sol,
                         std::vector<char>& off_cylinder) {
  bool left_out = false;
  for (size_t j = 0; j < used.size(); ++j) {
    const ObstacleDef& ob = def.obstacles[seg.obstacles[used[j]]];
    const auto& os = sol.obstacles[j];
    if (!os.in_contact || !std::isfinite(ob.half_length)) continue;
    const Eigen::Isometry3d X_SG_e = prob.obstacles[j].X_GS.inverse();
    if (offFiniteCylinder(X_SG_e * os.P_G, X_SG_e * os.Q_G, ob.half_length)) {
      off_cylinder[used[j]] = 1;
      left_out = true;
    }
  }
  return left_out;
}

// One NGV problem for wrapped segment `seg` (origin pA, insertion pB; k: its first
// full segment, which indexes the warm start); obstacles move with their
// bodies. Attempts: the first solve (then resolveOneSided), and once more each time
// a finite cylinder is left out. Leaves the obstacles of the final problem in
// ps.used_obstacles (empty: none in the path, the segment is straight).
wrapping::PathSolution solveSegment(const SimTK::SimbodyMatterSubsystem& matter, const SimTK::State& s,
                                    const MusclePathDef& def, const SegmentDef& seg, size_t k,
                                    const SimTK::Vec3& pA, const SimTK::Vec3& pB, MusclePathState& ps,
                                    PathSolverFn solver, const wrapping::SolverOptions& options) {
  wrapping::PathProblem& prob = ps.problems[k];
  prob.origin_G = toEigen(pA);
  prob.insertion_G = toEigen(pB);
  std::vector<size_t>& used = ps.used_obstacles;
  // kUnknown: no solve recorded (e.g. a warm start given by the caller): kept.
  static const std::vector<size_t> kUnknown{std::numeric_limits<size_t>::max()};
  if (ps.last_used.size() != def.segments.size()) ps.last_used.assign(def.segments.size(), kUnknown);
  std::vector<char>& off_cylinder = ps.off_cylinder;
  off_cylinder.assign(seg.obstacles.size(), 0);
  std::vector<std::optional<CylinderWrapSide>> sides;  // per prob obstacle: OpenSim's side when one-sided and decided
  wrapping::PathSolution sol;
  for (size_t attempt = 0; attempt <= seg.obstacles.size(); ++attempt) {
    const size_t n_used =
        assembleSegmentProblem(matter, s, def, seg, k, attempt, off_cylinder, prob, used, sides, ps.wrap_skipped,
                               ps.message);
    // The warm start belongs to the last solve's obstacle list.
    if (ps.last_used[k] != kUnknown && used != ps.last_used[k]) ps.warm[k].valid = false;
    ps.last_used[k] = used;
    if (n_used == 0) break;
    sol = solver(prob, ps.warm[k], options);
    if (attempt == 0) resolveOneSided(def, seg, k, used, sides, prob, ps.warm[k], solver, options, sol, ps.message);
    if (!leaveOutOffCylinder(def, seg, used, prob, sol, off_cylinder)) break;
  }
  return sol;
}

// Records the solution of segment k: contacts, iterations, error, status, and the
// interior stations P_i, Q_i (owned by obstacle bodies; the edge P_i -> Q_i is a
// geodesic) appended after the segment's first point.
void recordSegment(const SimTK::SimbodyMatterSubsystem& matter, const SimTK::State& s, const MusclePathDef& def,
                   const SegmentDef& seg, size_t k, const wrapping::PathSolution& sol, MusclePathState& ps) {
  const std::vector<size_t>& used = ps.used_obstacles;
  for (size_t i = 0; i < seg.obstacles.size(); ++i) ps.in_contact[seg.obstacles[i]] = false;
  if (used.empty()) return;
  const size_t n_used = used.size();
  ps.iterations += sol.iterations;
  ps.path_error = std::max(ps.path_error, sol.path_error);
  if (sol.status != wrapping::SolveStatus::Converged) {
    ps.converged = false;
    ps.message += "segment " + std::to_string(k + 1) + ": " + wrapping::toString(sol.status) +
                  (sol.message.empty() ? "" : " (" + sol.message + ")") + "; ";
  }
  for (size_t j = 1; j + 1 < sol.points_G.size(); ++j) {
    const int owner = sol.point_owner[j];
    const ObstacleDef& ob = def.obstacles[seg.obstacles[used[size_t(owner)]]];
    const SimTK::Vec3 p_G = toSimTK(sol.points_G[j]);
    Station st;
    st.body = ob.body;
    st.p_B = ~matter.getMobilizedBody(ob.body).getBodyTransform(s) * p_G;
    const bool next_is_same = j + 2 < sol.points_G.size() && sol.point_owner[j + 1] == owner;
    pushStation(ps, st, p_G, !next_is_same);
  }
  for (size_t i = 0; i < n_used; ++i) {
    const auto& os = sol.obstacles[i];
    ps.in_contact[seg.obstacles[used[i]]] = os.in_contact;
    if (os.in_contact) ps.geodesic_length += os.geodesic_length;
  }
}

// OpenSim ConditionalPathPoint::isActive: the closed range widened by 1e-5.
constexpr double kConditionTolerance = 1e-5;

// Per frame, for a path with coordinate-dependent points: ps.points (each point's
// station, moving points at p_B[k] = f_k(clamp(q_k)) with dp_B_dq[k] = f_k'(q_k),
// 0 while clamped), ps.present / ps.present_points (conditional points present
// while their coordinate lies in the range). No allocation once sized.
void updatePoints(const MusclePathDef& def, const SimTK::State& s, MusclePathState& ps) {
  const SimTK::Vector& q = s.getQ();
  ps.points = def.points;
  ps.present.assign(def.points.size(), 1);
  ps.present_points.clear();
  for (size_t i = 0; i < def.points.size(); ++i) {
    const PathPointMotion& pm = def.motion[i];
    if (pm.isConditional()) {
      const double v = q[pm.condition_q];
      ps.present[i] = v >= pm.condition_min - kConditionTolerance && v <= pm.condition_max + kConditionTolerance;
    }
    if (ps.present[i]) ps.present_points.push_back(static_cast<int>(i));
    if (!pm.isMoving()) continue;
    Station& st = ps.points[i];
    for (size_t k = 0; k < 3; ++k) {
      if (!pm.functions[k]) continue;
      const int c = static_cast<int>(k);
      const double qk = q[pm.q_index[k]];
      const double qc = std::clamp(qk, pm.q_min[k], pm.q_max[k]);
      st.p_B[c] = pm.functions[k]->value(qc);
      st.dp_B_dq[c] = qk == qc ? pm.functions[k]->derivative(qc, 1) : 0.0;
      st.u_index[k] = pm.u_index[k];
    }
  }
}

// Scholz2015 Eq. (74): straight parts plus geodesics.
double pathLength(const MusclePathState& ps) {
  double L = ps.geodesic_length;
  for (size_t k = 0; k + 1 < ps.p_G.size(); ++k)
    if (ps.straight[k]) L += (ps.p_G[k + 1] - ps.p_G[k]).norm();
  return L;
}

}  // namespace

void solveMusclePath(const SimTK::SimbodyMatterSubsystem& matter, const SimTK::State& s,
                     const MusclePathDef& def, MusclePathState& ps, PathSolverFn solver,
                     const wrapping::SolverOptions& options) {
  // OpenSim semantics: each wrap object acts on its own, so a segment may pass through
  // an inactive (e.g. quadrant-limited) wrap object; only the solver's own checks apply.
  wrapping::SolverOptions path_options = options;
  path_options.check_crossing = false;
  resetPathState(def, ps);
  const std::vector<Station>& pts = def.hasVariablePoints() ? ps.points : def.points;
  if (def.hasVariablePoints()) {
    updatePoints(def, s, ps);
  } else {
    ps.present_points.resize(def.points.size());
    for (size_t i = 0; i < def.points.size(); ++i) ps.present_points[i] = static_cast<int>(i);
  }
  const std::vector<int>& P = ps.present_points;
  if (P.size() < 2) {
    // Every conditional point but at most one left the path: no length.
    for (const int i : P) pushStation(ps, pts[i], stationG(matter, s, pts[i]), false);
    ps.message += "fewer than 2 path points in the path at this configuration; ";
    ps.length = 0;
    return;
  }
  const int n_seg = static_cast<int>(def.segments.size());
  for (size_t j = 0; j + 1 < P.size(); ++j) {
    // Present points a -> b carry the obstacles of full segments first .. last
    // (see the header comment); k = first indexes the warm start.
    const int a = P[j], b = P[j + 1];
    const int first = j == 0 ? 0 : a;
    const int last = j + 2 == P.size() ? n_seg - 1 : b - 1;
    const SegmentDef* seg = &def.segments[first];
    if (last > first) {
      ps.merged.first_point = a;
      ps.merged.obstacles.clear();
      for (int k = first; k <= last; ++k)
        ps.merged.obstacles.insert(ps.merged.obstacles.end(), def.segments[k].obstacles.begin(),
                                   def.segments[k].obstacles.end());
      seg = &ps.merged;
    }
    const Station& A = pts[a];
    const SimTK::Vec3 pA = stationG(matter, s, A);
    pushStation(ps, A, pA, true);
    if (seg->obstacles.empty() || !solver) continue;
    const SimTK::Vec3 pB = stationG(matter, s, pts[b]);
    const wrapping::PathSolution sol =
        solveSegment(matter, s, def, *seg, static_cast<size_t>(first), pA, pB, ps, solver, path_options);
    recordSegment(matter, s, def, *seg, static_cast<size_t>(first), sol, ps);
  }
  const Station& I = pts[P.back()];
  pushStation(ps, I, stationG(matter, s, I), false);
  ps.length = pathLength(ps);
}

namespace {

// Ground velocity of a station: the body's motion, plus a moving point's own
// motion in the body, R_GB (dp_B/dq_k qdot_k e_k) (qdot = u for the coordinate).
SimTK::Vec3 stationVelocity(const SimTK::SimbodyMatterSubsystem& matter, const SimTK::State& s, const Station& st) {
  const SimTK::MobilizedBody& mb = matter.getMobilizedBody(st.body);
  SimTK::Vec3 v = mb.findStationVelocityInGround(s, st.p_B);
  if (st.moves()) {
    const SimTK::Vector& u = s.getU();
    SimTK::Vec3 w(0);
    for (int k = 0; k < 3; ++k)
      if (st.u_index[k] >= 0) w[k] = st.dp_B_dq[k] * u[st.u_index[k]];
    v += mb.getBodyRotation(s) * w;
  }
  return v;
}

// Adds T_e . (R_GB dp_B/dq_k) * sign to the mobility force of each coordinate
// station `st` moves with.
void addMovingPointForce(const SimTK::SimbodyMatterSubsystem& matter, const SimTK::State& s, const Station& st,
                         const SimTK::Vec3& f, SimTK::Vector& mobility) {
  if (!st.moves()) return;
  const SimTK::Rotation& R_GB = matter.getMobilizedBody(st.body).getBodyRotation(s);
  for (int k = 0; k < 3; ++k)
    if (st.u_index[k] >= 0) mobility[st.u_index[k]] += st.dp_B_dq[k] * (~R_GB.col(k) * f);
}

}  // namespace

namespace {
// Scholz2015 Eq. (81): sum over straight segments of e . (v_B - v_A), with
// `velocity(station)` the station's ground velocity.
template <class StationVelocity>
double lengtheningSpeed(const MusclePathState& ps, const StationVelocity& velocity) {
  double Ldot = 0;
  for (size_t k = 0; k + 1 < ps.p_G.size(); ++k) {
    if (!ps.straight[k]) continue;
    const SimTK::Vec3 d = ps.p_G[k + 1] - ps.p_G[k];
    const double len = d.norm();
    if (len < kMinSegmentLength) continue;
    const SimTK::Vec3 e = d / len;
    Ldot += ~e * (velocity(ps.stations[k + 1]) - velocity(ps.stations[k]));
  }
  return Ldot;
}
}  // namespace

double calcLengtheningSpeed(const SimTK::SimbodyMatterSubsystem& matter, const SimTK::State& s,
                            const MusclePathState& ps) {
  return lengtheningSpeed(ps, [&](const Station& st) { return stationVelocity(matter, s, st); });
}

void BodyKinematics::read(const SimTK::SimbodyMatterSubsystem& matter, const SimTK::State& s) {
  const int nb = matter.getNumBodies();
  R_GB.resize(size_t(nb));
  V_GB.resize(size_t(nb));
  for (SimTK::MobilizedBodyIndex b(0); b < nb; ++b) {
    const SimTK::MobilizedBody& mb = matter.getMobilizedBody(b);
    R_GB[size_t(b)] = mb.getBodyRotation(s);
    V_GB[size_t(b)] = mb.getBodyVelocity(s);
  }
  u = &s.getU();
}

namespace {
SimTK::Vec3 stationVelocity(const BodyKinematics& bk, const Station& st) {
  const size_t b = size_t(st.body);
  const SimTK::Vec3 r = bk.R_GB[b] * st.p_B;  // findStationVelocityInGround: v + w x (R p)
  SimTK::Vec3 v = bk.V_GB[b][1] + bk.V_GB[b][0] % r;
  if (st.moves()) {
    SimTK::Vec3 w(0);
    for (int k = 0; k < 3; ++k)
      if (st.u_index[k] >= 0) w[k] = st.dp_B_dq[k] * (*bk.u)[st.u_index[k]];
    v += bk.R_GB[b] * w;
  }
  return v;
}
}  // namespace

double calcLengtheningSpeed(const BodyKinematics& bk, const MusclePathState& ps) {
  return lengtheningSpeed(ps, [&](const Station& st) { return stationVelocity(bk, st); });
}

void applyMuscleTension(const SimTK::SimbodyMatterSubsystem& matter, const SimTK::State& s,
                        const MusclePathState& ps, double T, SimTK::Vector_<SimTK::SpatialVec>& F) {
  if (T == 0) return;
  for (size_t k = 0; k + 1 < ps.p_G.size(); ++k) {
    if (!ps.straight[k]) continue;
    const SimTK::Vec3 d = ps.p_G[k + 1] - ps.p_G[k];
    const double len = d.norm();
    if (len < kMinSegmentLength) continue;
    const SimTK::Vec3 f = (T / len) * d;  // T e
    const Station& A = ps.stations[k];
    const Station& B = ps.stations[k + 1];
    if (A.body == B.body) continue;  // equal and opposite on one body: no net load
    matter.getMobilizedBody(A.body).applyForceToBodyPoint(s, A.p_B, f, F);
    matter.getMobilizedBody(B.body).applyForceToBodyPoint(s, B.p_B, -f, F);
  }
}

void applyMuscleMobilityForces(const SimTK::SimbodyMatterSubsystem& matter, const SimTK::State& s,
                               const MusclePathState& ps, double T, SimTK::Vector& mobility) {
  if (T == 0) return;
  for (size_t k = 0; k + 1 < ps.p_G.size(); ++k) {
    if (!ps.straight[k]) continue;
    const Station& A = ps.stations[k];
    const Station& B = ps.stations[k + 1];
    if (!A.moves() && !B.moves()) continue;
    const SimTK::Vec3 d = ps.p_G[k + 1] - ps.p_G[k];
    const double len = d.norm();
    if (len < kMinSegmentLength) continue;
    const SimTK::Vec3 f = (T / len) * d;  // T e, pulling A towards B
    // Virtual work: tau_k = -T dL/dq_k, dL/dq_k = e . (dB/dq_k - dA/dq_k).
    addMovingPointForce(matter, s, A, f, mobility);
    addMovingPointForce(matter, s, B, -f, mobility);
  }
}

}  // namespace sinew::engine
