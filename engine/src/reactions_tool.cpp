// `sinew reactions` core (see reactions_tool.hpp).
#include <sinew/engine/errors.hpp>
#include <sinew/engine/kinematics.hpp>
#include <sinew/engine/reactions_tool.hpp>
#include <sinew/muscles/millard2012.hpp>
#include <sinew/muscles/thelen2003_deprecated.hpp>
#include <sinew/muscles/thelen2003_elastic.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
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
  // Fibre-length states (OpenSim 4 paths, 3.x dotted names); absent = the default.
  std::vector<int> fc;
  bool any_fiber = false;
  for (const auto& m : engine.muscleNames()) {
    fc.push_back(firstColumn(states, {"/forceset/" + m + "/fiber_length", m + ".fiber_length"}));
    any_fiber |= fc.back() >= 0;
  }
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
    k.row.push_back(static_cast<int>(r));
    if (any_fiber) {
      Eigen::VectorXd lf(static_cast<Eigen::Index>(fc.size()));
      for (size_t i = 0; i < fc.size(); ++i)
        lf[static_cast<Eigen::Index>(i)] = fc[i] >= 0 ? states.data[r][fc[i]] : std::numeric_limits<double>::quiet_NaN();
      k.fiber_length.push_back(lf);
    }
  }
  return k;
}

FrameKinematics kinematicsFromMotion(const Engine& engine, const models::Storage& motion, bool in_degrees,
                                     std::optional<double> lowpass_hz) {
  // Throws KinematicsError naming the motion file and the missing column.
  const CoordinateTrajectories kin = motionTrajectories(engine, motion, in_degrees, lowpass_hz);
  FrameKinematics k;
  Eigen::VectorXd q, qd, qdd;
  // The processed rows inside the motion, as OpenSim's AnalyzeTool steps through the
  // (filtered, and then resampled when non-uniform) coordinates: the motion's rows
  // for uniformly sampled or unfiltered motions.
  // Each frame's row in the processed (padded) storage is Analysis::proceed's step number.
  const std::vector<double>& rows = kin.processedTimes();
  for (double t : kin.sampleTimes()) {
    kin.eval(t, q, qd, qdd);
    k.time.push_back(t);
    k.q.push_back(q);
    k.u.push_back(qd);
    const auto it = std::lower_bound(rows.begin(), rows.end(), t - 1e-12);
    k.row.push_back(static_cast<int>(it - rows.begin()));
  }
  return k;
}

std::vector<size_t> analysisFrameIndices(const std::vector<double>& time, const std::vector<int>& row,
                                         std::optional<double> t0, std::optional<double> t1, int step_interval) {
  if (step_interval < 1)
    throw InputError("step_interval: expected a positive integer, got " + std::to_string(step_interval));
  std::vector<size_t> out;
  const size_t n = time.size();
  if (n == 0) return out;
  // Storage::findIndex: the last frame at or before t (the first if t is before every frame).
  auto findIndex = [&](std::optional<double> t, size_t none) {
    if (!t) return none;
    size_t i = 0;
    while (i + 1 < n && !(*t < time[i + 1])) ++i;
    return i;
  };
  const size_t i0 = findIndex(t0, 0), i1 = std::max(i0, findIndex(t1, n - 1));
  // AnalyzeTool::run: begin() at i0, step(s, row) between (Analysis::proceed), end() at i1.
  out.push_back(i0);
  for (size_t i = i0 + 1; i < i1; ++i)
    if ((row.empty() ? static_cast<int>(i) : row[i]) % step_interval == 0) out.push_back(i);
  if (i1 > i0) out.push_back(i1);
  return out;
}

FrameKinematics selectAnalysisFrames(const FrameKinematics& all, std::optional<double> t0,
                                     std::optional<double> t1, int step_interval) {
  FrameKinematics out;
  for (size_t i : analysisFrameIndices(all.time, all.row, t0, t1, step_interval)) {
    out.time.push_back(all.time[i]);
    out.q.push_back(all.q[i]);
    out.u.push_back(all.u[i]);
    if (!all.row.empty()) out.row.push_back(all.row[i]);
    if (!all.fiber_length.empty()) out.fiber_length.push_back(all.fiber_length[i]);
  }
  return out;
}

Eigen::VectorXd defaultFiberLengths(const models::Model& model) {
  Eigen::VectorXd lf(static_cast<Eigen::Index>(model.muscles.size()));
  for (size_t i = 0; i < model.muscles.size(); ++i) {
    const auto& m = model.muscles[i];
    lf[static_cast<Eigen::Index>(i)] =
        m.type == models::MuscleType::Thelen2003Deprecated ? 0.0 : m.params.default_fiber_length;
  }
  return lf;
}

std::vector<std::string> musclesWithoutStateForce(const models::Model& model) {
  std::vector<std::string> out;
  for (const auto& m : model.muscles) {
    if (!m.applies_force) continue;
    if (m.type != models::MuscleType::Thelen2003Deprecated && m.params.ignore_tendon_compliance)
      out.push_back(m.name + " (" + models::muscleTypeName(m.type) + " with ignore_tendon_compliance)");
  }
  return out;
}

Eigen::VectorXd calcStateTensions(const Engine& engine, const Eigen::VectorXd& fiber_length) {
  const auto& model_muscles = engine.model().muscles;
  const Eigen::VectorXd& L = engine.muscleLengths();
  const Eigen::VectorXd defaults = defaultFiberLengths(engine.model());
  Eigen::VectorXd T = Eigen::VectorXd::Zero(engine.numMuscles());
  for (int i = 0; i < engine.numMuscles(); ++i) {
    const auto& m = model_muscles[static_cast<size_t>(i)];
    if (!m.applies_force) continue;
    const double lf = i < fiber_length.size() && std::isfinite(fiber_length[i]) ? fiber_length[i] : defaults[i];
    if (m.type == models::MuscleType::Thelen2003 && !m.params.ignore_tendon_compliance) {
      // Thelen2003Muscle::calcMuscleDynamicsInfo: tendonForce = fse * fiso.
      T[i] = muscles::calcElasticTendonState(muscles::thelenParamsFrom(m.params), L[i], lf,
                                             m.params.default_activation)
                 .tendon_force;
    } else if (m.type == models::MuscleType::Millard2012Equilibrium && !m.params.ignore_tendon_compliance) {
      // Millard2012EquilibriumMuscle::calcMuscleDynamicsInfo: tendonForce = fse(l_t / l_ts) * fiso with
      // l_t = L − l_f cos φ, l_f clamped at the minimum fibre length, fixed-width pennation.
      const muscles::Millard2012Muscle mm(muscles::millardParamsFrom(m.params), m.name);
      const double l = std::max(lf, mm.minimumFiberLength());
      const double h = m.params.optimal_fiber_length * std::sin(m.params.pennation_angle_at_optimal);
      const double sin_phi = std::min(h / l, std::sin(m.params.maximum_pennation_angle));
      const double l_t = L[i] - l * std::sqrt(1 - sin_phi * sin_phi);
      T[i] = m.params.max_isometric_force * mm.tendonForceLength().value(l_t / m.params.tendon_slack_length);
    } else if (m.type == models::MuscleType::Thelen2003Deprecated) {
      // Thelen2003Muscle_Deprecated::computeActuation: tendonForce = F_iso f_T(ε).
      T[i] = muscles::deprecated::calcState(muscles::thelenDeprecatedParamsFrom(m.params), L[i], 0.0, lf, 0.0)
                 .tendon_force;
    }
  }
  return T;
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
                             const std::vector<ResolvedReaction>& reactions, MuscleForces without_forces) {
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
      // OpenSim JointReaction without forces_file: the model's forces at the state.
      const Eigen::VectorXd none;
      T = without_forces == MuscleForces::States
              ? calcStateTensions(engine, k < kin.fiber_length.size() ? kin.fiber_length[k] : none)
              : Eigen::VectorXd::Zero(engine.numMuscles());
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
