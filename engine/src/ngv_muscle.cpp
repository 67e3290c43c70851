// models::Model -> engine-free NGV muscle description (ngv_muscle.hpp).
#include <sinew/engine/assembly.hpp>
#include <sinew/engine/errors.hpp>
#include <sinew/engine/muscle_path.hpp>
#include <sinew/engine/ngv_muscle.hpp>
#include <sinew/wrapping/surfaces_shapes.hpp>

#include <algorithm>
#include <limits>
#include <map>

namespace sinew::engine {

namespace {

Eigen::Vector3d vec(const models::Vec3& v) { return {v[0], v[1], v[2]}; }
models::Vec3 arr(const Eigen::Vector3d& v) { return {v[0], v[1], v[2]}; }

Eigen::Isometry3d offset(const models::OffsetFrame& f) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = wrapping::bodyFixedXYZ(vec(f.orientation));
  X.translation() = vec(f.translation);
  return X;
}

std::string where(const models::Model& m) {
  return m.source_file.empty() ? "model '" + m.name + "'" : m.source_file;
}

}  // namespace

wrapping::MuscleDescription describeNgvMuscle(const models::Model& model, const std::string& name,
                                              std::vector<std::string>* coordinate_names) {
  const std::string file = where(model);
  const models::Muscle* m = model.findMuscle(name);
  if (!m) throw ModelError(file + ": no muscle '" + name + "'");
  const std::string who = file + ": muscle '" + name + "'";
  wrapping::MuscleDescription d;
  d.muscle = name;
  // Tree: ground, then joint children in joint (tree) order.
  std::map<std::string, int> body_index{{model.ground_name, 0}};
  wrapping::TreeBody ground;
  ground.name = model.ground_name;
  d.bodies.push_back(ground);
  if (coordinate_names) coordinate_names->clear();
  for (const models::Joint& j : model.joints) {
    const auto pit = body_index.find(j.parent_frame.body);
    if (pit == body_index.end())
      throw ModelError(file + ": joint '" + j.name + "': parent body '" + j.parent_frame.body +
                       "' is not connected to ground before it");
    wrapping::TreeBody tb;
    tb.name = j.child_frame.body;
    tb.parent = pit->second;
    tb.X_PF = offset(j.parent_frame);
    tb.X_BM = offset(j.child_frame);
    tb.axis_F = vec(j.axis).normalized();
    tb.slider = j.type == models::JointType::Slider;
    if (j.type != models::JointType::Weld && j.coordinate) {
      tb.coordinate = d.num_coordinates++;
      if (coordinate_names) coordinate_names->push_back(j.coordinate->name);
    }
    body_index[tb.name] = int(d.bodies.size());
    d.bodies.push_back(tb);
  }
  auto bodyOf = [&](const std::string& b, const std::string& what) {
    const auto it = body_index.find(b);
    if (it == body_index.end()) throw ModelError(who + ": " + what + " on unknown body '" + b + "'");
    return it->second;
  };
  if (m->path.size() < 2) throw ModelError(who + ": a path needs at least 2 points");
  // The NGV description (wrapping::MuscleDescription) has fixed points only.
  for (std::size_t i = 0; i < m->path.size(); ++i) {
    const models::PathPoint& p = m->path[i];
    if (p.isConditional() || p.isMoving())
      throw ModelError(who + ": path point " + std::to_string(i + 1) + " ('" + p.name + "') is a " +
                       (p.isConditional() ? "ConditionalPathPoint" : "MovingPathPoint") +
                       ": coordinate-dependent path points are not supported by the NGV calibration description");
  }
  for (std::size_t i = 0; i < m->path.size(); ++i)
    d.points.push_back({bodyOf(m->path[i].body, "path point " + std::to_string(i + 1)), vec(m->path[i].location)});
  const int n_seg = int(d.points.size()) - 1;
  d.segment_obstacles.assign(std::size_t(n_seg), {});

  // Default pose (for the nearest-segment rule).
  Eigen::VectorXd q0(d.num_coordinates);
  {
    int c = 0;
    for (const models::Coordinate* qc : model.coordinates()) q0[c++] = qc->default_value;
  }
  const wrapping::MuscleSensitivityEvaluator probe(d);  // validates the tree and points
  const std::vector<Eigen::Isometry3d> X = probe.bodyPoses(q0);
  std::vector<double> lambda_of;
  for (const models::PathWrap& pw : m->wraps) {
    const std::string wwho = who + ", PathWrap '" + pw.name + "'";
    const models::WrapObject* w = model.findWrapObject(pw.wrap_object);
    if (!w) throw ModelError(wwho + ": unknown wrap object '" + pw.wrap_object + "'");
    if (!w->active) continue;
    std::string why;
    wrapping::MuscleObstacle o;
    o.name = w->name;
    o.body = bodyOf(w->body, "wrap object '" + w->name + "'");
    o.translation_B = vec(w->translation);
    o.euler_xyz = vec(w->xyz_body_rotation);
    o.surface = makeSurface(*w, file, &why);
    if (!o.surface) throw ModelError(why + " (" + wwho + ")");
    if (const auto h = quadrantHint(*w, file)) o.hint_S = Eigen::Vector3d((*h)[0], (*h)[1], (*h)[2]);
    // Candidate segments: OpenSim range (1-based point indices), else all.
    int a = pw.range[0], b = pw.range[1];
    if (a <= 0) a = 1;
    if (b <= 0) b = n_seg + 1;
    if (a >= b || b > n_seg + 1)
      throw ModelError(wwho + ": range " + std::to_string(pw.range[0]) + " " + std::to_string(pw.range[1]) +
                       " (expected 1 <= first < last <= " + std::to_string(n_seg + 1) + ", or -1 -1)");
    Eigen::Isometry3d X_BS = Eigen::Isometry3d::Identity();
    X_BS.linear() = wrapping::bodyFixedXYZ(o.euler_xyz);
    X_BS.translation() = o.translation_B;
    const Eigen::Isometry3d X_SG = (X[std::size_t(o.body)] * X_BS).inverse();
    int best = a - 1;
    double best_d = std::numeric_limits<double>::infinity(), best_lambda = 0;
    for (int k = a - 1; k <= b - 2; ++k) {
      const auto& A = d.points[std::size_t(k)];
      const auto& B = d.points[std::size_t(k) + 1];
      double lambda = 0;
      const double dist = o.surface->minDistanceOnSegment(X_SG * (X[std::size_t(A.body)] * A.p_B),
                                                          X_SG * (X[std::size_t(B.body)] * B.p_B), lambda);
      if (dist < best_d) {
        best_d = dist;
        best = k;
        best_lambda = lambda;
      }
    }
    d.segment_obstacles[std::size_t(best)].push_back(int(d.obstacles.size()));
    d.obstacles.push_back(o);
    lambda_of.push_back(best_lambda);
  }
  for (auto& seg : d.segment_obstacles)
    std::stable_sort(seg.begin(), seg.end(), [&](int i, int j) { return lambda_of[std::size_t(i)] < lambda_of[std::size_t(j)]; });
  return d;
}

void applyNgvMuscle(const wrapping::MuscleDescription& d, const std::string& name, models::Model& model) {
  const std::string who = where(model) + ": muscle '" + name + "'";
  models::Muscle* m = nullptr;
  for (auto& mm : model.muscles)
    if (mm.name == name) m = &mm;
  if (!m) throw ModelError(who + ": not in the model");
  if (m->path.size() != d.points.size())
    throw ModelError(who + ": description has " + std::to_string(d.points.size()) + " points, model " +
                     std::to_string(m->path.size()));
  for (std::size_t i = 0; i < d.points.size(); ++i)
    if (m->path[i].isConditional() || m->path[i].isMoving())
      throw ModelError(who + ": path point " + std::to_string(i + 1) + " ('" + m->path[i].name +
                       "') is coordinate-dependent (ConditionalPathPoint / MovingPathPoint): not supported by the "
                       "NGV calibration description");
  for (std::size_t i = 0; i < d.points.size(); ++i) m->path[i].location = arr(d.points[i].p_B);
  for (const wrapping::MuscleObstacle& o : d.obstacles) {
    models::WrapObject* w = nullptr;
    for (auto& ww : model.wrap_objects)
      if (ww.name == o.name) w = &ww;
    if (!w) throw ModelError(who + ": no wrap object '" + o.name + "'");
    w->translation = arr(o.translation_B);
    w->xyz_body_rotation = arr(o.euler_xyz);
    if (const auto* c = dynamic_cast<const wrapping::CylinderSurface*>(o.surface.get())) w->radius = c->radius();
    if (const auto* s = dynamic_cast<const wrapping::SphereSurface*>(o.surface.get())) w->radius = s->radius();
    if (const auto* e = dynamic_cast<const wrapping::EllipsoidSurface*>(o.surface.get())) w->dimensions = arr(e->radii());
    if (const auto* t = dynamic_cast<const wrapping::TorusSurface*>(o.surface.get())) {
      w->outer_radius = t->majorRadius();
      w->inner_radius = t->minorRadius();
    }
  }
}

}  // namespace sinew::engine
