// `sinew reactions` core (see reactions_tool.hpp).
#include <sinew/engine/errors.hpp>
#include <sinew/engine/kinematics.hpp>
#include <sinew/engine/reactions_tool.hpp>

#include <algorithm>
#include <cmath>
#include <sstream>

namespace sinew::engine {

namespace {

std::string fileName(const models::Storage& s, const char* fallback) {
  return s.source_file.empty() ? std::string(fallback) : s.source_file;
}

std::vector<std::string> splitList(const std::string& s) {
  std::vector<std::string> out;
  for (size_t p = 0; p <= s.size();) {
    const size_t q = std::min(s.find(',', p), s.size());
    if (q > p) out.push_back(s.substr(p, q - p));
    p = q + 1;
  }
  return out;
}

int firstColumn(const models::Storage& s, std::initializer_list<std::string> names) {
  for (const auto& n : names)
    if (const int c = s.columnIndex(n); c >= 0) return c;
  return -1;
}

}  // namespace

FrameKinematics kinematicsFromStates(const Engine& engine, const models::Storage& states) {
  const std::string file = fileName(states, "states");
  const auto& coords = engine.assembly().coordinates();
  std::vector<int> qc, uc;
  for (const auto& c : coords) {
    const std::string base = "/jointset/" + c.joint + "/" + c.name + "/";
    const int iq = firstColumn(states, {base + "value", c.name});
    if (iq < 0)
      throw InputError(file + ": no column for coordinate '" + c.name + "' (expected '" + base + "value' or '" +
                       c.name + "')");
    const int iu = firstColumn(states, {base + "speed", c.name + "_u", c.name + "_speed"});
    if (iu < 0)
      throw InputError(file + ": no speed column for coordinate '" + c.name + "' (expected '" + base + "speed', '" +
                       c.name + "_u' or '" + c.name + "_speed')");
    qc.push_back(iq);
    uc.push_back(iu);
  }
  if (states.rows() == 0) throw InputError(file + ": no data rows");
  const bool deg = states.in_degrees.value_or(false);
  FrameKinematics k;
  const int nc = static_cast<int>(coords.size());
  for (size_t r = 0; r < states.rows(); ++r) {
    Eigen::VectorXd q(nc), u(nc);
    for (int j = 0; j < nc; ++j) {
      const double f = deg && coords[j].rotational ? M_PI / 180 : 1.0;
      q[j] = f * states.data[r][qc[j]];
      u[j] = f * states.data[r][uc[j]];
      if (!std::isfinite(q[j]) || !std::isfinite(u[j])) {
        std::ostringstream os;
        os << file << ": non-finite value for coordinate '" << coords[j].name << "' at t = " << states.time[r];
        throw InputError(os.str());
      }
    }
    k.time.push_back(states.time[r]);
    k.q.push_back(q);
    k.u.push_back(u);
  }
  return k;
}

FrameKinematics kinematicsFromMotion(const Engine& engine, const models::Storage& motion, bool in_degrees,
                                     std::optional<double> lowpass_hz) {
  std::vector<bool> rotational;
  for (const auto& c : engine.assembly().coordinates()) rotational.push_back(c.rotational);
  KinematicsOptions opt;
  opt.lowpass_hz = lowpass_hz;
  for (const auto& c : engine.assembly().coordinates()) opt.ranges.emplace_back(c.range_min, c.range_max);
  // Throws KinematicsError naming the motion file and the missing column.
  const CoordinateTrajectories kin(motion, engine.coordinateNames(), rotational, in_degrees, opt);
  FrameKinematics k;
  Eigen::VectorXd q, qd, qdd;
  // The processed rows inside the motion, as OpenSim's AnalyzeTool steps through the
  // (filtered, and then resampled when non-uniform) coordinates: the motion's rows
  // for uniformly sampled or unfiltered motions.
  for (double t : kin.sampleTimes()) {
    kin.eval(t, q, qd, qdd);
    k.time.push_back(t);
    k.q.push_back(q);
    k.u.push_back(qd);
  }
  return k;
}

ActuatorForces::ActuatorForces(const Engine& engine, const models::Storage& forces,
                               const std::vector<models::CoordinateActuator>& extra_actuators)
    : source_(fileName(forces, "forces")),
      nm_(engine.numMuscles()),
      nc_(engine.numCoordinates()),
      time_(forces.time),
      rows_(forces.data) {
  const auto& muscles = engine.muscleNames();
  std::vector<models::CoordinateActuator> acts = engine.model().actuators;
  acts.insert(acts.end(), extra_actuators.begin(), extra_actuators.end());
  for (const auto& label : forces.labels) {
    int m = -1, c = -1;
    if (auto it = std::find(muscles.begin(), muscles.end(), label); it != muscles.end())
      m = static_cast<int>(it - muscles.begin());
    if (m < 0)
      for (const auto& a : acts)
        if (a.name == label) {
          c = engine.assembly().findCoordinate(a.coordinate);
          if (c < 0)
            throw InputError(source_ + ": column '" + label + "': actuator's coordinate '" + a.coordinate +
                             "' is not in the model");
          break;
        }
    if (m < 0 && c < 0) {
      c = engine.assembly().findCoordinate(label);
      for (const char* suffix : {"_moment", "_force"}) {
        const std::string s(suffix);
        if (c < 0 && label.size() > s.size() && label.compare(label.size() - s.size(), s.size(), s) == 0)
          c = engine.assembly().findCoordinate(label.substr(0, label.size() - s.size()));
      }
    }
    int b = -1;
    if (m < 0 && c < 0) {
      const auto& ba = engine.model().body_actuators;
      for (size_t i = 0; i < ba.size() && b < 0; ++i)
        if (ba[i].name == label) b = static_cast<int>(i);
    }
    if (m < 0 && c < 0 && b < 0) {
      std::string known;
      for (const auto& n : muscles) known += (known.empty() ? "" : ", ") + n;
      for (const auto& a : acts) known += ", " + a.name;
      for (const auto& a : engine.model().body_actuators) known += ", " + a.name;
      throw InputError(source_ + ": column '" + label +
                       "' is neither a muscle, an actuator nor a coordinate of the model (known: " + known +
                       "; coordinates as <coord>, <coord>_moment, <coord>_force)");
    }
    muscle_of_col_.push_back(m);
    coord_of_col_.push_back(c);
    body_of_col_.push_back(b);
  }
  nb_ = static_cast<int>(engine.model().body_actuators.size());
  if (std::none_of(body_of_col_.begin(), body_of_col_.end(), [](int b) { return b >= 0; })) nb_ = 0;
  if (rows_.empty()) throw InputError(source_ + ": no data rows");
  for (size_t r = 0; r < rows_.size(); ++r)
    for (size_t j = 0; j < rows_[r].size(); ++j)
      if (!std::isfinite(rows_[r][j])) {
        std::ostringstream os;
        os << source_ << ": non-finite value in column '" << forces.labels[j] << "' at t = " << time_[r];
        throw InputError(os.str());
      }
}

void ActuatorForces::rowAt(size_t k, Eigen::VectorXd& tension, Eigen::VectorXd& generalized,
                           Eigen::VectorXd& body) const {
  for (size_t j = 0; j < muscle_of_col_.size(); ++j) {
    if (muscle_of_col_[j] >= 0) tension[muscle_of_col_[j]] += rows_[k][j];
    if (coord_of_col_[j] >= 0) generalized[coord_of_col_[j]] += rows_[k][j];
    if (body_of_col_[j] >= 0 && body_of_col_[j] < body.size()) body[body_of_col_[j]] += rows_[k][j];
  }
}

void ActuatorForces::at(double t, Eigen::VectorXd& tension, Eigen::VectorXd& generalized) const {
  Eigen::VectorXd body;
  at(t, tension, generalized, body);
}

void ActuatorForces::at(double t, Eigen::VectorXd& tension, Eigen::VectorXd& generalized,
                        Eigen::VectorXd& body) const {
  tension.setZero(nm_);
  generalized.setZero(nc_);
  body.setZero(nb_);
  if (rows_.empty()) return;
  const size_t n = time_.size();
  const double slack0 = n > 1 ? 0.5 * (time_[1] - time_[0]) : 1e-9;
  const double slack1 = n > 1 ? 0.5 * (time_[n - 1] - time_[n - 2]) : 1e-9;
  if (t < time_.front() - slack0 || t > time_.back() + slack1) {
    std::ostringstream os;
    os << source_ << ": no forces at t = " << t << " s (rows cover [" << time_.front() << ", " << time_.back()
       << "] s)";
    throw InputError(os.str());
  }
  if (t <= time_.front()) return rowAt(0, tension, generalized, body);
  if (t >= time_.back()) return rowAt(n - 1, tension, generalized, body);
  const size_t hi = static_cast<size_t>(std::lower_bound(time_.begin(), time_.end(), t) - time_.begin());
  if (time_[hi] == t) return rowAt(hi, tension, generalized, body);
  // Linear interpolation between rows (as OpenSim's Storage::getDataAtTime).
  Eigen::VectorXd t0 = tension, g0 = generalized, b0 = body, t1 = tension, g1 = generalized, b1 = body;
  rowAt(hi - 1, t0, g0, b0);
  rowAt(hi, t1, g1, b1);
  const double w = (t - time_[hi - 1]) / (time_[hi] - time_[hi - 1]);
  tension = (1 - w) * t0 + w * t1;
  generalized = (1 - w) * g0 + w * g1;
  body = (1 - w) * b0 + w * b1;
}

ReactionsResult runReactions(Engine& engine, const FrameKinematics& kin, const ActuatorForces& forces,
                             const std::vector<ResolvedReaction>& reactions) {
  ReactionsResult r;
  models::Storage& s = r.reactions;
  s.name = "Joint Reaction Loads";
  s.labels = reactionLabels(reactions);
  s.in_degrees = false;
  s.header.push_back({"producer", "sinew reactions"});
  Eigen::VectorXd T, tau, body, udot, loads;
  for (size_t k = 0; k < kin.time.size(); ++k) {
    const double t = kin.time[k];
    engine.setFrame(t, kin.q[k], kin.u[k], /*with_kinematics=*/false);
    if (forces.empty()) {
      T.setZero(engine.numMuscles());
      tau.setZero(engine.numCoordinates());
      body.resize(0);
    } else {
      forces.at(t, T, tau, body);
    }
    engine.setMuscleTensions(T);
    engine.setMobilityForces(tau);
    if (body.size() > 0) engine.setBodyActuatorForces(engine.model().body_actuators, body);  // residuals
    engine.calcForwardAccelerations(udot);  // gravity + muscles + generalized forces
    calcJointReactions(engine, reactions, loads);
    for (Eigen::Index i = 0; i < loads.size(); ++i)
      if (!std::isfinite(loads[i])) {
        std::ostringstream os;
        os << "joint reactions: non-finite '" << s.labels[i] << "' at t = " << t;
        throw InputError(os.str());
      }
    s.time.push_back(t);
    s.data.emplace_back(loads.data(), loads.data() + loads.size());
    r.udot.push_back(udot);
  }
  return r;
}

std::vector<ReactionRequest> parseReactionRequests(const Engine& engine, const std::string& joints,
                                                   const std::string& on, const std::string& in) {
  std::vector<std::string> names = splitList(joints);
  if (names.size() == 1 && names[0] == "all") {
    names.clear();
    for (const auto& J : engine.assembly().joints()) names.push_back(J.name);
  }
  if (names.empty()) throw InputError("--joints: expected 'all' or a comma-separated list of joints");
  const auto ons = splitList(on), ins = splitList(in);
  auto pick = [&](const std::vector<std::string>& v, size_t k, const char* opt) -> const std::string& {
    if (v.size() == 1) return v[0];
    if (v.size() != names.size())
      throw InputError(std::string(opt) + ": expected one value or one per joint (" + std::to_string(names.size()) +
                       "), got " + std::to_string(v.size()));
    return v[k];
  };
  std::vector<ReactionRequest> out;
  for (size_t k = 0; k < names.size(); ++k) {
    ReactionRequest r;
    r.joint = names[k];
    const std::string& o = pick(ons, k, "--on");
    const std::string& f = pick(ins, k, "--in");
    if (o == "child") r.on = ReactionBody::Child;
    else if (o == "parent") r.on = ReactionBody::Parent;
    else throw InputError("--on: expected child or parent, got '" + o + "'");
    // OpenSim's order: a frame of that name first, then the keywords child / parent.
    const bool is_frame = engine.assembly().findBody(f) >= 0 || f.find('/') != std::string::npos;
    if (f == "ground") r.in = ReactionFrame::Ground;
    else if (!is_frame && (f == "child" || f == "parent" || f == "Child" || f == "Parent"))
      r.in = (f == "child" || f == "Child") ? ReactionFrame::Child : ReactionFrame::Parent;
    else {
      r.in = ReactionFrame::Named;
      r.frame = f;
    }
    out.push_back(r);
  }
  return out;
}

}  // namespace sinew::engine
