// Parameter structures per muscle (see path_structure.hpp).
#include <sinew/calibration/errors.hpp>
#include <sinew/calibration/path_structure.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>
#include <stdexcept>

namespace sinew::calibration {

namespace {

constexpr double kAnchorBoundMm = 30.0;   // Chen2025 §II-C: origin/insertion within +-30 mm
constexpr double kMinRadiusMm = 0.5;      // R in R+ (Chen2025 §II-A); keeps the tangent formulas regular
constexpr double kMaxRadiusMm = 500.0;
constexpr double kInf = std::numeric_limits<double>::infinity();

Eigen::Vector3d toE(const models::Vec3& v) { return {v[0], v[1], v[2]}; }

void addAnchorParams(MusclePath& mp, AnchorDef& a, const Eigen::Vector3d& loc_m) {
  a.param = mp.dim;
  const char* ax[3] = {".x", ".y", ".z"};
  for (int k = 0; k < 3; ++k) {
    mp.param_names.push_back(a.name + ax[k]);
    mp.p_initial[mp.dim + k] = 1e3 * loc_m[k];
    mp.lower.push_back(a.bounded ? 1e3 * loc_m[k] - kAnchorBoundMm : -kInf);
    mp.upper.push_back(a.bounded ? 1e3 * loc_m[k] + kAnchorBoundMm : kInf);
  }
  mp.dim += 3;
}

void addCylinderParams(MusclePath& mp, CylinderDef& c, double R_m, const Eigen::Vector3d& centre_m, double alpha,
                       double beta) {
  c.param = mp.dim;
  const char* nm[6] = {".R", ".cx", ".cy", ".cz", ".alpha", ".beta"};
  const double v[6] = {1e3 * R_m, 1e3 * centre_m[0], 1e3 * centre_m[1], 1e3 * centre_m[2], alpha, beta};
  for (int k = 0; k < 6; ++k) {
    mp.param_names.push_back(c.name + nm[k]);
    mp.p_initial[mp.dim + k] = v[k];
    mp.lower.push_back(k == 0 ? kMinRadiusMm : -kInf);
    mp.upper.push_back(k == 0 ? kMaxRadiusMm : kInf);
  }
  mp.dim += 6;
}

// Distance from x to the segment a-b.
double pointSegmentDistance(const Eigen::Vector3d& x, const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  const Eigen::Vector3d d = b - a;
  const double t = std::clamp(d.squaredNorm() > 0 ? (x - a).dot(d) / d.squaredNorm() : 0.0, 0.0, 1.0);
  return (a + t * d - x).norm();
}

}  // namespace

StructureKind parseStructureKind(const std::string& s) {
  if (s == "original") return StructureKind::Original;
  if (s == "modified") return StructureKind::Modified;
  if (s == "single-cylinder") return StructureKind::SingleCylinder;
  if (s == "double-cylinder") return StructureKind::DoubleCylinder;
  throw CalibrationError("--structure: expected original, modified, single-cylinder or double-cylinder, got '" +
                              s + "'");
}

const char* toString(StructureKind k) {
  switch (k) {
    case StructureKind::Original: return "original";
    case StructureKind::Modified: return "modified";
    case StructureKind::SingleCylinder: return "single-cylinder";
    case StructureKind::DoubleCylinder: return "double-cylinder";
  }
  return "?";
}

Eigen::Vector3d cylinderAxis(double alpha, double beta) {
  return {std::sin(beta), -std::sin(alpha) * std::cos(beta), std::cos(alpha) * std::cos(beta)};
}

namespace {

// The muscle being built: its model path, the body of each path point and the
// default pose at which the initial parameters are placed.
struct MuscleContext {
  const models::Model& model;
  const Chain& chain;
  const models::Muscle& m;
  const std::string& name;
  const std::string& who;  ///< prefix of every error message
  int np = 0, nseg = 0;
  std::vector<int> body;  ///< chain body of each path point
  ChainPose pose0;

  Eigen::Vector3d pointG(int b, const Eigen::Vector3d& p) const { return pose0.R_GB[b] * p + pose0.p_GB[b]; }
  Eigen::Vector3d toBody(int b, const Eigen::Vector3d& pG) const {
    return pose0.R_GB[b].transpose() * (pG - pose0.p_GB[b]);
  }
};

std::vector<int> pathPointBodies(const Chain& chain, const models::Muscle& m, const std::string& who) {
  const int np = static_cast<int>(m.path.size());
  std::vector<int> body(np);
  for (int i = 0; i < np; ++i) {
    body[i] = chain.bodyIndex(m.path[i].body);
    if (body[i] < 0) throw CalibrationError(who + ": path point " + std::to_string(i + 1) + ": unknown body '" +
                                                 m.path[i].body + "'");
  }
  return body;
}

// Segment of one PathWrap: engine assignment, else range, else nearest at the default pose.
int segmentOfPathWrap(const MuscleContext& ctx, const models::PathWrap& pw, const models::WrapObject& w,
                      const std::map<std::string, int>& segment_of_wrap) {
  int seg = -1;
  if (auto it = segment_of_wrap.find(pw.name); it != segment_of_wrap.end()) seg = it->second;
  else if (pw.range[0] > 0 && pw.range[1] == pw.range[0] + 1) seg = pw.range[0] - 1;
  else {
    const int wb = ctx.chain.bodyIndex(w.body);
    if (wb < 0) throw CalibrationError(ctx.who + ": wrap object '" + w.name + "': unknown body '" + w.body + "'");
    const Eigen::Vector3d c = ctx.pointG(wb, toE(w.translation));
    double best = kInf;
    for (int k = 0; k < ctx.nseg; ++k) {
      const double d = pointSegmentDistance(c, ctx.pointG(ctx.body[k], toE(ctx.m.path[k].location)),
                                            ctx.pointG(ctx.body[k + 1], toE(ctx.m.path[k + 1].location)));
      if (d < best) best = d, seg = k;
    }
  }
  return seg;
}

// Active, non-idle wrap objects of the muscle's path, per segment.
std::vector<std::vector<const models::WrapObject*>> obstaclesPerSegment(
    const MuscleContext& ctx, const std::map<std::string, int>& segment_of_wrap,
    const std::set<std::string>& idle_wrap_objects, MusclePath& mp) {
  std::vector<std::vector<const models::WrapObject*>> seg_obst(ctx.nseg);
  for (const auto& pw : ctx.m.wraps) {
    const models::WrapObject* w = ctx.model.findWrapObject(pw.wrap_object);
    if (!w)
      throw CalibrationError(ctx.who + ": PathWrap '" + pw.name + "': unknown wrap object '" + pw.wrap_object + "'");
    if (!w->active) continue;
    if (idle_wrap_objects.count(w->name)) {
      mp.notes.push_back("wrap object '" + w->name + "' never touches the model's path at the calibration "
                         "configurations: not calibrated, and left out of the written path");
      mp.idle_wrap_objects.push_back(w->name);
      continue;
    }
    const int seg = segmentOfPathWrap(ctx, pw, *w, segment_of_wrap);
    if (seg < 0 || seg >= ctx.nseg) throw CalibrationError(ctx.who + ": PathWrap '" + pw.name + "': bad segment");
    if (w->shape == models::WrapShape::Torus)
      throw CalibrationError(ctx.who + ": wrap object '" + w->name + "': WrapTorus has no obstacle-set form");
    seg_obst[seg].push_back(w);
  }
  return seg_obst;
}

// A segment whose end points and obstacles are rigidly connected has a constant
// length: it adds nothing to any moment arm and its points are left fixed.
bool segmentIsActive(const MuscleContext& ctx, int k, const std::vector<const models::WrapObject*>& obstacles,
                     MusclePath& mp) {
  bool active = !ctx.chain.rigidlyConnected(ctx.body[k], ctx.body[k + 1]);
  for (const auto* w : obstacles)
    active = active || !ctx.chain.rigidlyConnected(ctx.body[k], ctx.chain.bodyIndex(w->body));
  if (!active && !obstacles.empty())
    mp.notes.push_back("segment " + std::to_string(k + 1) + "-" + std::to_string(k + 2) +
                       " is rigid (constant length): its wrap objects are not calibrated");
  return active;
}

// Anchors at the end points of segment k (shared with the previous segment).
void addSegmentAnchors(const MuscleContext& ctx, int k, std::vector<int>& anchor_of, SegmentDef& sd, MusclePath& mp) {
  for (int e : {k, k + 1}) {
    if (anchor_of[e] < 0) {
      AnchorDef a;
      a.name = ctx.name + "-P" + std::to_string(e + 1);
      a.body = ctx.body[e];
      a.model_point = e;
      a.bounded = (e == 0 || e == ctx.np - 1);
      anchor_of[e] = static_cast<int>(mp.anchors.size());
      addAnchorParams(mp, a, toE(ctx.m.path[e].location));
      mp.anchors.push_back(a);
    }
  }
  sd.anchor_a = anchor_of[k];
  sd.anchor_b = anchor_of[k + 1];
}

// The cylinder standing for model wrap object w on segment k.
void addObstacleCylinder(const MuscleContext& ctx, int k, const models::WrapObject& w, SegmentDef& sd,
                         MusclePath& mp) {
  CylinderDef c;
  c.name = w.name + "_" + ctx.name;
  c.body = ctx.chain.bodyIndex(w.body);
  c.source = w.name;
  c.segment_first_point = k + 1;
  const Eigen::Matrix3d Rw = bodyFixedXYZ(toE(w.xyz_body_rotation));
  Eigen::Vector3d axis = Rw.col(2);
  double R = w.radius;
  if (w.shape == models::WrapShape::Ellipsoid) {
    int big = 0;
    for (int i = 1; i < 3; ++i)
      if (w.dimensions[i] > w.dimensions[big]) big = i;
    axis = Rw.col(big);
    R = 0.5 * (w.dimensions[(big + 1) % 3] + w.dimensions[(big + 2) % 3]);
    mp.notes.push_back("WrapEllipsoid '" + w.name + "' replaced by a cylinder along its longest semi-axis "
                       "(the obstacle-set forms are cylinders): the reference path is not reproducible exactly");
  } else if (w.shape == models::WrapShape::Sphere) {
    mp.notes.push_back("WrapSphere '" + w.name + "' replaced by a cylinder of the same radius");
  }
  const double beta = std::asin(std::clamp(axis[0], -1.0, 1.0));
  const double alpha = std::atan2(-axis[1], axis[2]);
  if (c.body < 0) throw CalibrationError(ctx.who + ": wrap object '" + w.name + "': unknown body '" + w.body + "'");
  addCylinderParams(mp, c, R, toE(w.translation), alpha, beta);
  sd.cylinders.push_back(static_cast<int>(mp.cylinders.size()));
  mp.cylinders.push_back(c);
}

// Obstacles of one segment in their order along it at the default pose.
void orderCylindersAlongSegment(const MuscleContext& ctx, int k, SegmentDef& sd, const MusclePath& mp) {
  if (sd.cylinders.size() != 2) return;
  const Eigen::Vector3d a = ctx.pointG(ctx.body[k], toE(ctx.m.path[k].location));
  auto along = [&](int ci) {
    const auto& c = mp.cylinders[ci];
    return (ctx.pointG(c.body, mp.p_initial.segment<3>(c.param + 1) * 1e-3) - a).norm();
  };
  if (along(sd.cylinders[1]) < along(sd.cylinders[0])) std::swap(sd.cylinders[0], sd.cylinders[1]);
}

// --structure original: the model's via points and wrap objects, segment by segment.
void buildOriginalStructure(const MuscleContext& ctx, const std::map<std::string, int>& segment_of_wrap,
                            const std::set<std::string>& idle_wrap_objects, MusclePath& mp) {
  const auto seg_obst = obstaclesPerSegment(ctx, segment_of_wrap, idle_wrap_objects, mp);
  std::vector<int> anchor_of(ctx.np, -1);
  for (int k = 0; k < ctx.nseg; ++k) {
    if (!segmentIsActive(ctx, k, seg_obst[k], mp)) continue;
    if (seg_obst[k].size() > 2)
      throw CalibrationError(ctx.who + ": segment " + std::to_string(k + 1) + "-" + std::to_string(k + 2) + " has " +
                             std::to_string(seg_obst[k].size()) + " obstacles (the obstacle-set forms take 1 or 2)");
    SegmentDef sd;
    addSegmentAnchors(ctx, k, anchor_of, sd, mp);
    for (const auto* w : seg_obst[k]) addObstacleCylinder(ctx, k, *w, sd, mp);
    orderCylindersAlongSegment(ctx, k, sd, mp);
    mp.segments.push_back(sd);
  }
  mp.has_reference = true;
  for (int i = 0; i < ctx.np; ++i)
    if (anchor_of[i] < 0 && i > 0 && i < ctx.np - 1)
      mp.notes.push_back("path point " + std::to_string(i + 1) + " only joins rigidly connected points: kept fixed");
}

// Bodies of the cylinders at the joints crossed between origin and insertion.
std::vector<int> crossedJointCylinderBodies(const MuscleContext& ctx, StructureKind kind,
                                            const std::vector<int>& crossed, MusclePath& mp) {
  std::vector<int> cyl_bodies;
  if (kind == StructureKind::Modified)
    for (int c : crossed) cyl_bodies.push_back(ctx.chain.parentBodyOf(c));
  else if (kind == StructureKind::SingleCylinder)
    cyl_bodies.push_back(ctx.chain.parentBodyOf(crossed.back()));
  else
    cyl_bodies = {ctx.chain.parentBodyOf(crossed.front()), ctx.chain.parentBodyOf(crossed.back())};
  if (cyl_bodies.size() > 2) {
    cyl_bodies = {cyl_bodies.front(), cyl_bodies.back()};
    mp.notes.push_back("more than two crossed joints: cylinders at the first and last only");
  }
  return cyl_bodies;
}

// Origin, insertion, cylinders at the crossed joints (Chen2025 §II-C, modified structure).
void buildCrossedJointStructure(const MuscleContext& ctx, StructureKind kind, MusclePath& mp) {
  const int np = ctx.np;
  AnchorDef o, s;
  o.name = ctx.name + "-origin";
  o.body = ctx.body[0];
  o.model_point = 0;
  o.bounded = true;
  s.name = ctx.name + "-insertion";
  s.body = ctx.body[np - 1];
  s.model_point = np - 1;
  s.bounded = true;
  addAnchorParams(mp, o, toE(ctx.m.path[0].location));
  addAnchorParams(mp, s, toE(ctx.m.path[np - 1].location));
  mp.anchors = {o, s};
  const std::vector<int> crossed = ctx.chain.coordinatesBetween(ctx.body[0], ctx.body[np - 1]);
  if (crossed.empty())
    throw CalibrationError(ctx.who + ": origin and insertion are rigidly connected (no moment arm)");
  const std::vector<int> cyl_bodies = crossedJointCylinderBodies(ctx, kind, crossed, mp);
  SegmentDef sd;
  sd.anchor_a = 0;
  sd.anchor_b = 1;
  const Eigen::Vector3d a = ctx.pointG(o.body, toE(ctx.m.path[0].location));
  const Eigen::Vector3d b = ctx.pointG(s.body, toE(ctx.m.path[np - 1].location));
  for (size_t i = 0; i < cyl_bodies.size(); ++i) {
    CylinderDef c;
    c.body = cyl_bodies[i];
    c.name = "cyl" + std::to_string(i + 1) + "_" + ctx.name;
    c.segment_first_point = 1;
    const double lambda = (i + 1.0) / (cyl_bodies.size() + 1.0);
    addCylinderParams(mp, c, 0.015, ctx.toBody(c.body, a + lambda * (b - a)), 0, 0);
    sd.cylinders.push_back(static_cast<int>(mp.cylinders.size()));
    mp.cylinders.push_back(c);
  }
  mp.segments.push_back(sd);
}

// Coordinates the path depends on; trims the parameter vector to its dimension.
void finishMusclePath(const Chain& chain, MusclePath& mp) {
  std::set<int> coords;
  for (const auto& sd : mp.segments) {
    for (int c : chain.coordinatesBetween(mp.anchors[sd.anchor_a].body, mp.anchors[sd.anchor_b].body)) coords.insert(c);
    for (int ci : sd.cylinders)
      for (int c : chain.coordinatesBetween(mp.anchors[sd.anchor_a].body, mp.cylinders[ci].body)) coords.insert(c);
  }
  mp.coordinates.assign(coords.begin(), coords.end());
  mp.p_initial.conservativeResize(mp.dim);
  if (mp.has_reference) mp.p_reference = mp.p_initial;
}

}  // namespace

MusclePath buildMusclePath(const models::Model& model, const Chain& chain, const std::string& name,
                           StructureKind kind, const std::map<std::string, int>& segment_of_wrap,
                           const std::set<std::string>& idle_wrap_objects) {
  const models::Muscle* m = model.findMuscle(name);
  const std::string who = (model.source_file.empty() ? model.name : model.source_file) + ": muscle '" + name + "'";
  if (!m) throw CalibrationError(who + ": not in the model");
  if (m->path.size() < 2) throw CalibrationError(who + ": a path needs at least 2 points");
  const int np = static_cast<int>(m->path.size());
  // Braced initialisers run in order: the bodies are checked before the pose is computed.
  const MuscleContext ctx{model, chain, *m, name, who, np, np - 1, pathPointBodies(chain, *m, who),
                          chain.calcPose(chain.defaultQ())};

  MusclePath mp;
  mp.muscle = name;
  mp.kind = kind;
  mp.p_initial = Eigen::VectorXd::Zero(np * 3 + 6 * (static_cast<int>(m->wraps.size()) + 2));
  if (kind == StructureKind::Original) buildOriginalStructure(ctx, segment_of_wrap, idle_wrap_objects, mp);
  else buildCrossedJointStructure(ctx, kind, mp);
  finishMusclePath(chain, mp);
  return mp;
}

std::vector<SeparableBlock> separableBlocks(const MusclePath& mp, const Chain& chain) {
  const size_t ns = mp.segments.size();
  std::vector<std::set<int>> params(ns), cols(ns);
  auto column = [&](int c) {
    return static_cast<int>(std::find(mp.coordinates.begin(), mp.coordinates.end(), c) - mp.coordinates.begin());
  };
  for (size_t k = 0; k < ns; ++k) {
    const SegmentDef& sd = mp.segments[k];
    const AnchorDef& a = mp.anchors[static_cast<size_t>(sd.anchor_a)];
    const AnchorDef& b = mp.anchors[static_cast<size_t>(sd.anchor_b)];
    for (int i = 0; i < 3; ++i) params[k].insert({a.param + i, b.param + i});
    for (int c : chain.coordinatesBetween(a.body, b.body)) cols[k].insert(column(c));
    for (int ci : sd.cylinders) {
      const CylinderDef& cd = mp.cylinders[static_cast<size_t>(ci)];
      for (int i = 0; i < 6; ++i) params[k].insert(cd.param + i);
      for (int c : chain.coordinatesBetween(a.body, cd.body)) cols[k].insert(column(c));
    }
  }
  auto meets = [](const std::set<int>& x, const std::set<int>& y) {
    return std::any_of(x.begin(), x.end(), [&](int v) { return y.count(v) > 0; });
  };
  // Union of segments (connected components; ns is a handful).
  std::vector<size_t> root(ns);
  for (size_t k = 0; k < ns; ++k) root[k] = k;
  auto find = [&](size_t k) {
    while (root[k] != k) k = root[k];
    return k;
  };
  for (size_t i = 0; i < ns; ++i)
    for (size_t j = i + 1; j < ns; ++j)
      if (meets(params[i], params[j]) || meets(cols[i], cols[j])) root[find(j)] = find(i);
  std::map<size_t, std::pair<std::set<int>, std::set<int>>> groups;
  for (size_t k = 0; k < ns; ++k) {
    auto& g = groups[find(k)];
    g.first.insert(params[k].begin(), params[k].end());
    g.second.insert(cols[k].begin(), cols[k].end());
  }
  std::vector<SeparableBlock> out;
  std::set<int> covered;
  for (auto& [r, g] : groups) {
    out.push_back({{g.first.begin(), g.first.end()}, {g.second.begin(), g.second.end()}});
    covered.insert(g.first.begin(), g.first.end());
  }
  // Anything not on a segment (none in the structures built here) joins the first block.
  if (out.empty()) out.push_back({});
  for (int i = 0; i < mp.dim; ++i)
    if (!covered.count(i)) out.front().params.push_back(i);
  std::sort(out.front().params.begin(), out.front().params.end());
  std::sort(out.begin(), out.end(), [](const SeparableBlock& x, const SeparableBlock& y) {
    return (x.params.empty() ? 1 << 30 : x.params.front()) < (y.params.empty() ? 1 << 30 : y.params.front());
  });
  return out;
}

}  // namespace sinew::calibration
