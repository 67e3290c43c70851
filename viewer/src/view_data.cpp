// The frames of an id / batch-trial / simulate-model folder, recomputed on the
// engine: q per frame (motion preprocessing or states.sto), then body poses and
// NGV muscle paths (Scholz2015: straight segments + geodesics, Eq. 74 lengths),
// plus activations, forces and joint reactions read from the folder's tables.
#include <sinew/engine/engine.hpp>
#include <sinew/engine/kinematics.hpp>
#include <sinew/models/io.hpp>
#include <sinew/models/storage.hpp>
#include <sinew/viewer/view.hpp>
#include <sinew/wrapping/path.hpp>

#include "view_internal.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>

namespace sinew::viewer {

namespace fs = std::filesystem;

namespace {

// Geodesic end points of the solver and of its samples agree to rounding; this
// accepts them and no other station (stations are millimetres apart).
constexpr double kSameStation = 1e-9;  // [m]
constexpr int kSamplesPerGeodesic = 24;

Point toPoint(const SimTK::Vec3& v) { return {v[0], v[1], v[2]}; }

Pose toPose(const SimTK::Transform& X) {
  const SimTK::Mat33& R = X.R().asMat33();
  return {R(0, 0), R(0, 1), R(0, 2), R(1, 0), R(1, 1), R(1, 2), R(2, 0), R(2, 1), R(2, 2), X.p()[0], X.p()[1], X.p()[2]};
}

// Bodies as capsules from their origin to each child body's origin (its joint
// centre) at the default pose, in the parent's frame (a Custom joint may place
// the child by its translation functions, e.g. gait2392's knee, so the parent
// offset frame alone can be the origin); a body without children: to twice its
// mass centre, or a sphere when that lies at the origin.
std::vector<ViewBody> skeleton(const engine::Engine& e) {
  const engine::Assembly& as = e.assembly();
  SimTK::State s0 = as.defaultState();
  as.system().realize(s0, SimTK::Stage::Position);
  std::vector<ViewBody> bodies(static_cast<size_t>(std::max(0, as.numBodies() - 1)));
  std::vector<double> longest(bodies.size(), 0);
  for (int b = 1; b < as.numBodies(); ++b) bodies[size_t(b - 1)].name = as.bodyName(SimTK::MobilizedBodyIndex(b));
  for (const engine::JointInfo& j : as.joints()) {
    const int p = int(j.parent_mobod);
    if (p < 1) continue;
    const SimTK::Transform& X_GP = as.matter().getMobilizedBody(j.parent_mobod).getBodyTransform(s0);
    const SimTK::Transform& X_GC = as.matter().getMobilizedBody(j.mobod).getBodyTransform(s0);
    const SimTK::Vec3 c = ~X_GP * X_GC.p();
    Solid s;
    s.b = toPoint(c);
    bodies[size_t(p - 1)].solids.push_back(s);
    longest[size_t(p - 1)] = std::max(longest[size_t(p - 1)], c.norm());
  }
  for (size_t i = 0; i < bodies.size(); ++i) {
    ViewBody& vb = bodies[i];
    if (vb.solids.empty()) {
      const models::Body* mb = e.model().findBody(vb.name);
      const Point com = mb ? mb->com : Point{0, 0, 0};
      const double n = std::sqrt(com[0] * com[0] + com[1] * com[1] + com[2] * com[2]);
      Solid s;
      if (n > 1e-3) {
        s.b = {2 * com[0], 2 * com[1], 2 * com[2]};
        longest[i] = 2 * n;
      } else {
        s.type = "sphere";
      }
      vb.solids.push_back(s);
    }
    // Radius: 4 % of the body's longest capsule, within [3, 12] mm.
    const double r = std::clamp(0.04 * longest[i], 0.003, 0.012);
    for (Solid& s : vb.solids) s.radius = s.type == "sphere" ? 1.5 * r : r;
  }
  return bodies;
}

// One entry per wrap object used by some muscle path.
std::vector<ViewSurface> surfaces(const engine::Engine& e) {
  std::vector<ViewSurface> out;
  std::map<std::string, bool> seen;
  for (const engine::MusclePathDef& d : e.paths())
    for (const engine::ObstacleDef& ob : d.obstacles) {
      if (seen[ob.name]) continue;
      seen[ob.name] = true;
      const models::WrapObject* w = e.model().findWrapObject(ob.name);
      if (!w) continue;
      ViewSurface s;
      s.name = ob.name;
      s.body = e.assembly().bodyName(ob.body);
      s.X_BS = toPose(ob.X_BS);
      switch (w->shape) {
        case models::WrapShape::Cylinder:
          s.shape = "cylinder";
          s.params = {{"radius", w->radius}, {"length", w->length}};
          break;
        case models::WrapShape::Sphere:
          s.shape = "sphere";
          s.params = {{"radius", w->radius}};
          break;
        case models::WrapShape::Ellipsoid:
          s.shape = "ellipsoid";
          s.params = {{"radii", w->dimensions}};
          break;
        case models::WrapShape::Torus:
          s.shape = "torus";
          s.params = {{"major_radius", 0.5 * (w->inner_radius + w->outer_radius)},
                      {"minor_radius", 0.5 * (w->outer_radius - w->inner_radius)}};
          break;
      }
      out.push_back(s);
    }
  return out;
}

// The geodesic samples from P to Q among the sampled wrapped segments.
std::vector<Point> geodesicSamples(const std::vector<std::vector<Eigen::Vector3d>>& sampled, const SimTK::Vec3& P,
                                   const SimTK::Vec3& Q) {
  const Eigen::Vector3d p(P[0], P[1], P[2]), q(Q[0], Q[1], Q[2]);
  for (const auto& pts : sampled)
    for (size_t j = 0; j < pts.size(); ++j) {
      if ((pts[j] - p).norm() > kSameStation) continue;
      std::vector<Point> g;
      for (size_t k = j; k < pts.size(); ++k) {
        g.push_back({pts[k][0], pts[k][1], pts[k][2]});
        if ((pts[k] - q).norm() <= kSameStation) return g;
      }
    }
  return {toPoint(P), toPoint(Q)};  // not found: the chord
}

}  // namespace

MuscleFrame musclePathFrame(const engine::MusclePathState& ps) {
  std::vector<std::vector<Eigen::Vector3d>> sampled;
  for (size_t k = 0; k < ps.problems.size() && k < ps.warm.size(); ++k)
    if (!ps.problems[k].obstacles.empty() && ps.warm[k].valid)
      sampled.push_back(wrapping::samplePath(ps.problems[k], ps.warm[k], kSamplesPerGeodesic));
  MuscleFrame m;
  std::vector<Point> line;
  if (!ps.p_G.empty()) line.push_back(toPoint(ps.p_G[0]));
  for (size_t k = 0; k + 1 < ps.p_G.size(); ++k) {
    if (ps.straight[k]) {
      m.straight_length += (ps.p_G[k + 1] - ps.p_G[k]).norm();
      line.push_back(toPoint(ps.p_G[k + 1]));
      continue;
    }
    std::vector<Point> g = geodesicSamples(sampled, ps.p_G[k], ps.p_G[k + 1]);
    line.insert(line.end(), g.begin() + 1, g.end());
    m.geodesics.push_back(std::move(g));
  }
  m.geodesic_length = ps.geodesic_length;
  m.lines.push_back(std::move(line));
  return m;
}

namespace {

// Column index of a state variable: `name` itself or a path ending in "/name/<what>".
int stateColumn(const models::Storage& s, const std::string& name, const std::string& what) {
  const int direct = what == "value" ? s.columnIndex(name) : -1;
  if (direct >= 0) return direct;
  const std::string tail = "/" + name + "/" + what;
  for (size_t c = 0; c < s.labels.size(); ++c) {
    const std::string& l = s.labels[c];
    if (l.size() >= tail.size() && l.compare(l.size() - tail.size(), tail.size(), tail) == 0) return int(c);
  }
  return -1;
}

// q, u per frame of a states.sto (OpenSim 4 state paths or plain coordinate names).
void statesKinematics(const engine::Engine& e, const models::Storage& st, std::vector<double>& times,
                      std::vector<Eigen::VectorXd>& q, std::vector<Eigen::VectorXd>& u) {
  const int nc = e.numCoordinates();
  std::vector<int> qc(static_cast<size_t>(nc)), uc(static_cast<size_t>(nc));
  for (int j = 0; j < nc; ++j) {
    const std::string& name = e.coordinateNames()[size_t(j)];
    qc[size_t(j)] = stateColumn(st, name, "value");
    uc[size_t(j)] = stateColumn(st, name, "speed");
    if (qc[size_t(j)] < 0)
      throw ViewerError(st.source_file + ": expected a column for coordinate '" + name + "' (/jointset/<joint>/" +
                        name + "/value)");
  }
  times = st.time;
  for (const auto& row : st.data) {
    Eigen::VectorXd qk(nc), uk = Eigen::VectorXd::Zero(nc);
    for (int j = 0; j < nc; ++j) {
      qk[j] = row[size_t(qc[size_t(j)])];
      if (uc[size_t(j)] >= 0) uk[j] = row[size_t(uc[size_t(j)])];
    }
    q.push_back(qk);
    u.push_back(uk);
  }
}

// q, u at the id folder's frame times (inverse_dynamics.sto) through the
// preprocessing sinew id applied (its summary's low-pass and degrees flag).
void idKinematics(const engine::Engine& e, const ResultFolder& f, std::vector<double>& times,
                  std::vector<Eigen::VectorXd>& q, std::vector<Eigen::VectorXd>& u) {
  const nlohmann::json& s = f.summary;
  const std::optional<bool> deg =
      s.contains("in_degrees") && s["in_degrees"].is_boolean() ? std::optional<bool>(s["in_degrees"].get<bool>())
                                                               : std::nullopt;
  const models::Motion m = models::readMotion(f.motion_file, deg);
  const nlohmann::json lp = s.value("lowpass_hz", nlohmann::json(6.0));
  // The preprocessing of sinew id itself (couplers, prescribed coordinates, ...).
  const engine::CoordinateTrajectories kin = engine::motionTrajectories(
      e, m.table, m.in_degrees, lp.is_number() ? std::optional<double>(lp.get<double>()) : std::nullopt);
  times = models::readStorage((fs::path(f.dir) / "inverse_dynamics.sto").string()).time;
  Eigen::VectorXd qk, uk, ak;
  for (double t : times) {
    kin.eval(t, qk, uk, ak);
    q.push_back(qk);
    u.push_back(uk);
  }
}

// Per frame, per muscle: column `suffix`-free muscle values of a table (rows = frames).
bool muscleValues(const models::Storage& t, const std::vector<std::string>& muscles, const std::string& fmt,
                  size_t frames, std::vector<std::vector<double>>& out) {
  if (t.data.size() != frames) return false;
  std::vector<int> cols;
  for (const auto& m : muscles) {
    const int c = fmt.empty() ? t.columnIndex(m) : stateColumn(t, m, fmt);
    cols.push_back(c);
  }
  if (std::all_of(cols.begin(), cols.end(), [](int c) { return c < 0; })) return false;
  out.assign(frames, std::vector<double>(muscles.size(), 0.0));
  for (size_t k = 0; k < frames; ++k)
    for (size_t i = 0; i < muscles.size(); ++i)
      if (cols[i] >= 0) out[k][i] = t.data[k][size_t(cols[i])];
  return true;
}

std::optional<models::Storage> readIf(const fs::path& p) {
  if (!fs::is_regular_file(p)) return std::nullopt;
  return models::readStorage(p.string());
}

// Reactions expressed in ground: label groups <name>_fx .. _pz (9 columns).
void reactions(const models::Storage& t, ViewData& d) {
  const std::vector<std::string> suffix{"_fx", "_fy", "_fz", "_mx", "_my", "_mz", "_px", "_py", "_pz"};
  for (size_t c = 0; c + 8 < t.labels.size(); c += 9) {
    const std::string& l = t.labels[c];
    const std::string name = l.size() > 3 ? l.substr(0, l.size() - 3) : l;
    bool group = true;
    for (size_t k = 0; k < 9; ++k) group = group && t.labels[c + k] == name + suffix[k];
    if (!group) continue;
    if (name.size() < 10 || name.compare(name.size() - 10, 10, "_in_ground") != 0) {
      d.notes.push_back("reaction " + name + " not drawn: not expressed in ground");
      continue;
    }
    d.reactions.push_back(name);
    for (size_t k = 0; k < d.frames.size() && k < t.data.size(); ++k) {
      const auto& row = t.data[k];
      d.frames[k].reactions.push_back({{row[c + 6], row[c + 7], row[c + 8]}, {row[c], row[c + 1], row[c + 2]}});
    }
  }
}

void colours(const ResultFolder& f, const engine::Engine& e, const models::Storage* states, ViewData& d) {
  std::vector<std::vector<double>> act, force;
  const size_t nf = d.frames.size();
  bool has_act = false, has_force = false;
  if (states) {
    has_act = muscleValues(*states, d.muscles, "activation", nf, act);
  } else {
    const std::string stem = e.model().name + "_StaticOptimization_";
    if (auto t = readIf(fs::path(f.dir) / (stem + "activation.sto"))) has_act = muscleValues(*t, d.muscles, "", nf, act);
    if (auto t = readIf(fs::path(f.dir) / (stem + "force.sto"))) has_force = muscleValues(*t, d.muscles, "", nf, force);
  }
  double fmax = 0;
  for (size_t k = 0; k < nf; ++k)
    for (size_t i = 0; i < d.muscles.size(); ++i) {
      MuscleFrame& m = d.frames[k].muscles[i];
      if (has_act) m.value = act[k][i];
      if (has_force) m.force = force[k][i];
      fmax = std::max(fmax, std::abs(m.force));
    }
  d.force_max = fmax;
  d.colour_by = has_act ? "activation" : has_force ? "force" : "none";
  d.colour_max = has_act ? 1.0 : has_force ? fmax : 1.0;
  if (!has_act && !has_force && !d.muscles.empty())
    d.notes.push_back("no activations or forces in the folder: muscles drawn grey");
}

}  // namespace

ViewData extractViewData(const ResultFolder& f) {
  if (f.kind == ResultKind::SimulateScene) return sceneViewData(f);
  const models::Model model = models::readOsim(f.model_file);
  engine::EngineOptions eo;
  eo.one_sided_cylinders = eo.finite_cylinders = f.summary.value("opensim_cylinders", false);
  engine::Engine e(model, eo);
  ViewData d;
  d.kind = f.kind;
  d.title = model.name + " - " + fs::path(f.dir).filename().string() + " (" + toString(f.kind) + ")";
  d.gravity = model.gravity;
  d.bodies = skeleton(e);
  d.surfaces = surfaces(e);
  d.muscles = e.muscleNames();

  std::vector<double> times;
  std::vector<Eigen::VectorXd> q, u;
  std::optional<models::Storage> states;
  if (f.kind == ResultKind::SimulateModel) {
    states = models::readStorage(f.states_file);
    statesKinematics(e, *states, times, q, u);
  } else {
    idKinematics(e, f, times, q, u);
  }
  if (times.empty()) throw ViewerError(f.dir + ": the result has no frames");

  const int nb = e.assembly().numBodies();
  for (size_t k = 0; k < times.size(); ++k) {
    e.setFrame(times[k], q[k], u[k], false);
    ViewFrame fr;
    fr.time = times[k];
    for (int b = 1; b < nb; ++b)
      fr.bodies.push_back(toPose(e.matter().getMobilizedBody(SimTK::MobilizedBodyIndex(b)).getBodyTransform(e.state())));
    for (int i = 0; i < e.numMuscles(); ++i) fr.muscles.push_back(musclePathFrame(e.pathState(i)));
    d.frames.push_back(std::move(fr));
  }
  colours(f, e, states ? &*states : nullptr, d);
  if (auto t = readIf(fs::path(f.dir) / "JointReaction_ReactionLoads.sto")) reactions(*t, d);
  if (f.summary.contains("external_loads") && f.summary["external_loads"].is_string() &&
      !f.summary["external_loads"].get<std::string>().empty())
    d.notes.push_back("external loads (" + f.summary["external_loads"].get<std::string>() + ") are not drawn");
  return d;
}

}  // namespace sinew::viewer
