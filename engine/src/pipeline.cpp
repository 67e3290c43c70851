// `sinew id` pipeline: kinematics -> paths/ID per frame -> SO -> reactions.
//
// runPipeline() is a list of phases, each a function below in the order it runs:
//   engineOptions / recordEngineSetUp   engine, its warnings, reactions, reserves
//   trajectories / frameTimes           kinematics and the frames to analyse
//   addOutputTables                     the empty OpenSim-style result tables
//   soProblem                           static optimization problem (frames filled by pass 1)
//   analyzeFrames                       pass 1 per frame: pathsAndInverseDynamics, muscleAnalysis
//   staticOptimization                  SO over all frames -> muscle forces
//   jointReactions                      pass 2 per frame: reactions with those forces
#include <sinew/engine/errors.hpp>
#include <sinew/engine/kinematics.hpp>
#include <sinew/engine/pipeline.hpp>
#include <sinew/engine/static_optimization.hpp>
#include <sinew/muscles/rigid_tendon_muscle.hpp>

#include <algorithm>
#include <chrono>
#include <functional>
#include <cmath>
#include <sstream>

namespace sinew::engine {

namespace {

using Clock = std::chrono::steady_clock;
double since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

models::Storage table(const std::string& name, std::vector<std::string> labels, size_t rows,
                      const std::optional<double>& lowpass) {
  models::Storage s;
  s.name = name;
  s.labels = std::move(labels);
  s.in_degrees = false;
  s.time.reserve(rows);
  s.data.reserve(rows);
  s.header.push_back({"lowpass_cutoff_hz", lowpass ? std::to_string(*lowpass) : std::string("none")});
  s.header.push_back({"producer", "sinew id"});
  return s;
}

void addRow(models::Storage& s, double t, const Eigen::VectorXd& v) {
  s.time.push_back(t);
  s.data.emplace_back(v.data(), v.data() + v.size());
}

// ---------------------------------------------------------------------------
// Engine set-up
// ---------------------------------------------------------------------------

EngineOptions engineOptions(const PipelineOptions& opt) {
  EngineOptions eo;
  eo.one_sided_cylinders = eo.finite_cylinders = opt.opensim_cylinders;
  return eo;
}

// Wrap assignments and the model's and engine's warnings, into the result.
void recordEngineSetUp(const models::Model& model, const Engine& e, PipelineResult& r) {
  r.assignments = e.wrapAssignments();
  r.warnings = model.warnings;
  r.warnings.insert(r.warnings.end(), e.warnings().begin(), e.warnings().end());
}

// ---------------------------------------------------------------------------
// Kinematics
// ---------------------------------------------------------------------------

// The motion's coordinate trajectories (throws KinematicsError naming the motion
// file and column).
CoordinateTrajectories trajectories(const Engine& e, const models::Storage& motion, bool in_degrees,
                                    const PipelineOptions& opt) {
  return motionTrajectories(e, motion, in_degrees, opt.lowpass_hz);
}

// The analysed frames: the motion's sample times, within [start_time, end_time]
// when given (throws InputError when that range is empty or outside the motion).
std::vector<double> frameTimes(const CoordinateTrajectories& kin, const models::Storage& motion,
                               const PipelineOptions& opt) {
  const std::string mname = motion.source_file.empty() ? "motion" : motion.source_file;
  if (opt.start_time || opt.end_time) {
    const double a = opt.start_time.value_or(kin.startTime()), b = opt.end_time.value_or(kin.endTime());
    constexpr double kSlack = 1e-9;  // [s] tolerance on printed time stamps
    if (a > b) throw InputError("time range: start " + std::to_string(a) + " s is after end " + std::to_string(b) + " s");
    if (a < kin.startTime() - kSlack || b > kin.endTime() + kSlack) {
      std::ostringstream os;
      os << mname << ": requested time range [" << a << ", " << b << "] s lies outside the motion's ["
         << kin.startTime() << ", " << kin.endTime() << "] s";
      throw InputError(os.str());
    }
  }
  return (opt.start_time || opt.end_time)
             ? kin.sampleTimes(opt.start_time.value_or(kin.startTime()), opt.end_time.value_or(kin.endTime()))
             : kin.sampleTimes();
}

// ---------------------------------------------------------------------------
// Output tables
// ---------------------------------------------------------------------------

// Per muscle: <m>_iterations, <m>_path_error, <m>_converged, <m>_contact_<obstacle>...,
// <m>_skipped_<obstacle>... (1: a segment end point lay inside it, wrap skipped).
std::vector<std::string> diagnosticLabels(const Engine& e) {
  const std::vector<std::string>& muscles = e.muscleNames();
  std::vector<std::string> diag_labels;
  for (int i = 0; i < e.numMuscles(); ++i) {
    diag_labels.push_back(muscles[i] + "_iterations");
    diag_labels.push_back(muscles[i] + "_path_error");
    diag_labels.push_back(muscles[i] + "_converged");
    for (const auto& ob : e.paths()[i].obstacles) diag_labels.push_back(muscles[i] + "_contact_" + ob.name);
    for (const auto& ob : e.paths()[i].obstacles) diag_labels.push_back(muscles[i] + "_skipped_" + ob.name);
  }
  return diag_labels;
}

// Inverse dynamics, muscle analysis and wrapping diagnostics tables, labelled and
// reserved for nf rows (SO and reaction tables are made by their phases).
void addOutputTables(const Engine& e, size_t nf, const std::optional<double>& lowpass, PipelineResult& r) {
  std::vector<std::string> id_labels, muscles = e.muscleNames();
  for (const auto& c : e.assembly().coordinates()) id_labels.push_back(c.name + (c.rotational ? "_moment" : "_force"));
  r.inverse_dynamics = table("Inverse Dynamics", id_labels, nf, lowpass);
  r.length = table("Length", muscles, nf, lowpass);
  r.lengthening_speed = table("LengtheningSpeed", muscles, nf, lowpass);
  r.fiber_length = table("FiberLength", muscles, nf, lowpass);
  r.pennation_angle = table("PennationAngle", muscles, nf, lowpass);
  for (const auto& c : e.coordinateNames()) r.moment_arms.push_back(table("MomentArm_" + c, muscles, nf, lowpass));
  r.wrapping_diagnostics = table("Wrapping_diagnostics", diagnosticLabels(e), nf, lowpass);
}

// ---------------------------------------------------------------------------
// Static optimization problem
// ---------------------------------------------------------------------------

// The model's body actuators (PointActuator / TorqueActuator) that apply force:
// SO reserves with a per-frame generalized-force column (in this order) and body
// forces in the reactions.
std::vector<models::BodyActuator> activeBodyActuators(const models::Model& model) {
  std::vector<models::BodyActuator> out;
  for (const auto& a : model.body_actuators)
    if (a.applies_force) out.push_back(a);
  return out;
}

// OpenSim StaticOptimizationTarget: acceleration constraints only for the coordinates
// that are not constrained (Coordinate::isConstrained: locked, prescribed or a
// coupler's dependent). Returns the equation
// rows (empty when every coordinate is unconstrained).
std::vector<int> unconstrainedRows(const models::Model& model, const std::vector<std::string>& names) {
  std::vector<bool> constrained(names.size(), false);
  auto index = [&](const std::string& n) {
    for (size_t j = 0; j < names.size(); ++j)
      if (names[j] == n) return static_cast<int>(j);
    return -1;
  };
  bool any = false;
  for (const models::Coordinate* c : model.coordinates())
    if ((c->locked || c->prescribed_function) && index(c->name) >= 0) constrained[index(c->name)] = any = true;
  for (const auto& cp : model.couplers)
    if (index(cp.dependent) >= 0) constrained[index(cp.dependent)] = any = true;
  std::vector<int> rows;
  if (!any) return rows;
  for (size_t j = 0; j < names.size(); ++j)
    if (!constrained[j]) rows.push_back(static_cast<int>(j));
  return rows;
}

}  // namespace

// Per frame: each coupler q_d = f(q_1, ..., q_n) folds row d into each row i_k with
// factor ∂f/∂q_{i_k} (generalized forces on the constraint manifold: the virtual
// work τ_d δq_d = τ_d Σ_k ∂f/∂q_{i_k} δq_{i_k}). Chains (an independent itself
// dependent) are ordered outermost dependent first, so its rows reach the final
// independents.
std::vector<SOFrame::Fold> couplerFolds(const models::Model& model, const std::vector<std::string>& names,
                                        const Eigen::VectorXd& q) {
  auto index = [&](const std::string& n) {
    for (size_t j = 0; j < names.size(); ++j)
      if (names[j] == n) return static_cast<int>(j);
    return -1;
  };
  // how many couplers lie below coordinate `n` (longest chain; guarded against cycles)
  std::function<int(const std::string&, size_t)> depthBelow = [&](const std::string& n, size_t guard) -> int {
    if (guard > model.couplers.size()) return 0;
    for (const auto& c2 : model.couplers)
      if (c2.dependent == n) {
        int d = 0;
        for (const std::string& m : c2.independentNames()) d = std::max(d, depthBelow(m, guard + 1));
        return 1 + d;
      }
    return 0;
  };
  struct Item { int depth; SOFrame::Fold fold; };
  std::vector<Item> items;
  for (const auto& cp : model.couplers) {
    const std::vector<std::string> ind = cp.independentNames();
    const int d = index(cp.dependent);
    std::vector<int> cols;
    std::vector<double> x;
    for (const std::string& n : ind) {
      cols.push_back(index(n));
      if (cols.back() >= 0) x.push_back(q[cols.back()]);
    }
    if (d < 0 || x.size() != ind.size() || (!cp.function && !cp.multivariate)) continue;
    int depth = 0;
    for (const std::string& n : ind) depth = std::max(depth, depthBelow(n, 0));
    for (size_t k = 0; k < ind.size(); ++k)
      items.push_back({depth, {d, cols[k], cp.partial(x, static_cast<int>(k))}});
  }
  std::stable_sort(items.begin(), items.end(), [](const Item& a, const Item& b) { return a.depth > b.depth; });
  std::vector<SOFrame::Fold> folds;
  for (const auto& it : items) folds.push_back(it.fold);
  return folds;
}

namespace {

// Names, activation bounds, reserves (coordinate reserves, then the body actuators),
// equation rows and exponent; nf frames, filled by pass 1.
SOProblem soProblem(const models::Model& model, const Engine& e, const std::vector<Reserve>& reserves,
                    const PipelineOptions& opt, size_t nf) {
  const int nm = e.numMuscles();
  SOProblem so;
  so.muscle_names = e.muscleNames();
  so.coordinate_names = e.coordinateNames();
  so.a_min.resize(nm);
  so.a_max.resize(nm);
  for (int i = 0; i < nm; ++i) {
    so.a_min[i] = model.muscles[i].min_control;
    so.a_max[i] = model.muscles[i].max_control;
  }
  so.reserves = reserves;
  int column = 0;
  for (const auto& a : activeBodyActuators(model)) {
    Reserve r;
    r.name = a.name;
    r.column = column++;
    r.optimal_force = a.optimal_force;
    r.min_control = a.min_control;
    r.max_control = a.max_control;
    so.reserves.push_back(r);
  }
  so.equation_rows = unconstrainedRows(model, so.coordinate_names);
  so.exponent = opt.exponent;
  so.frames.resize(nf);
  return so;
}

// ---------------------------------------------------------------------------
// Pass 1: paths, muscle analysis, inverse dynamics, SO frames
// ---------------------------------------------------------------------------

// q, qd, qdd of every frame (pass 2 sets the same frames again).
struct FrameStates {
  std::vector<Eigen::VectorXd> q, qd, qdd;
};

// Work vectors of pass 1, sized once: ID forces, fibre lengths, pennation angles,
// one wrapping-diagnostics row.
struct FrameWork {
  Eigen::VectorXd tau, fl, pen, diag;
};

// Solves every muscle path at (t, q, qd), then the inverse dynamics tau for qdd.
void pathsAndInverseDynamics(Engine& e, double t, const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                             const Eigen::VectorXd& qdd, Eigen::VectorXd& tau, PipelineResult& r) {
  auto tp = Clock::now();
  e.setFrame(t, q, qd);
  r.timing.paths += since(tp);
  auto ti = Clock::now();
  e.calcInverseDynamics(qdd, tau);
  r.timing.inverse_dynamics += since(ti);
  addRow(r.inverse_dynamics, t, tau);
}

// One more frame in which `muscle` skipped `wrap_object` (README: "skipped for
// that frame, with a diagnostic"; counted so that sinew id reports it).
void countWrapSkip(const std::string& muscle, const std::string& wrap_object, double t, PipelineResult& r) {
  for (WrapSkip& s : r.wrap_skips)
    if (s.muscle == muscle && s.wrap_object == wrap_object) {
      ++s.frames;
      return;
    }
  r.wrap_skips.push_back({muscle, wrap_object, 1, t});
}

// Rigid-tendon muscle analysis of the frame just set: fills the SO frame f and
// the muscle-analysis and wrapping-diagnostics rows.
void muscleAnalysis(const Engine& e, const std::vector<muscles::RigidTendonMuscle>& params, const PipelineOptions& opt,
                    double t, FrameWork& w, SOFrame& f, PipelineResult& r) {
  const int nc = e.numCoordinates(), nm = e.numMuscles();
  const Eigen::VectorXd& L = e.muscleLengths();
  const Eigen::VectorXd& Ld = e.muscleLengtheningSpeeds();
  f.time = t;
  f.tau = w.tau;
  f.R = e.momentArms();
  f.f_active.resize(nm);
  f.f_passive.resize(nm);
  bool failed = false;
  int d = 0;
  for (int i = 0; i < nm; ++i) {
    const auto kinm = params[i].calcRigidTendonKinematics(L[i], Ld[i]);  // Thelen or Millard curves
    w.fl[i] = kinm.fiber_length;
    w.pen[i] = kinm.pennation_angle;
    const auto forces = params[i].calcRigidTendonForces(L[i], Ld[i], opt.physiological);
    f.f_active[i] = forces.active_per_activation;
    f.f_passive[i] = opt.passive ? forces.passive : 0.0;
    const PathDiagnostics& pd = e.pathDiagnostics(i);
    w.diag[d++] = pd.iterations;
    w.diag[d++] = pd.path_error;
    w.diag[d++] = pd.converged ? 1 : 0;
    for (bool c : pd.in_contact) w.diag[d++] = c ? 1 : 0;
    for (size_t j = 0; j < pd.wrap_skipped.size(); ++j) {
      w.diag[d++] = pd.wrap_skipped[j];
      if (pd.wrap_skipped[j]) countWrapSkip(e.muscleNames()[size_t(i)], e.paths()[size_t(i)].obstacles[j].name, t, r);
    }
    failed = failed || !pd.converged;
    r.max_path_error = std::max(r.max_path_error, pd.path_error);
    r.max_newton_iterations = std::max(r.max_newton_iterations, pd.iterations);
  }
  if (failed) r.path_failure_times.push_back(t);
  addRow(r.length, t, L);
  addRow(r.lengthening_speed, t, Ld);
  addRow(r.fiber_length, t, w.fl);
  addRow(r.pennation_angle, t, w.pen);
  const Eigen::VectorXd none;  // a model without muscles: .row() of an n x 0 matrix offsets a null pointer (UB)
  for (int j = 0; j < nc; ++j)
    addRow(r.moment_arms[j], t, e.numMuscles() > 0 ? Eigen::VectorXd(e.momentArms().row(j).transpose()) : none);
  addRow(r.wrapping_diagnostics, t, w.diag);
}

// OpenSim's MomentArmSolver on a coupled independent coordinate i: the coupling
// vector C = u/u_i after projectU of u = e_i onto the couplers' velocity
// constraints u_d = Σ_k g_k u_k (g_k = ∂f/∂q_k; least squares, unit weights), and
// r = Cᵀ r_raw. For one independent C_d = g_i exactly (any weights): r_i + g_i r_d,
// -dL/dq_i along the constraint. With several: C_d = g_i/(1 + Σ_{k≠i} g_k²),
// C_k = -g_k g_i/(1 + Σ_{k≠i} g_k²). Replaces the independents' rows of the frame
// just added to r.moment_arms; the dependent's row stays -∂L/∂q_d.
void coupledMomentArms(const std::vector<SOFrame::Fold>& folds, PipelineResult& r) {
  if (folds.empty() || r.moment_arms.empty() || r.moment_arms[0].data.empty()) return;
  auto row = [&](int c) -> std::vector<double>& { return r.moment_arms[size_t(c)].data.back(); };
  std::vector<std::vector<double>> raw;
  for (const auto& t : r.moment_arms) raw.push_back(t.data.back());
  // folds of one coupler share `from` (its dependent)
  for (size_t a = 0; a < folds.size();) {
    size_t b = a;
    while (b < folds.size() && folds[b].from == folds[a].from) ++b;
    double sum_g2 = 0;
    for (size_t k = a; k < b; ++k) sum_g2 += folds[k].factor * folds[k].factor;
    for (size_t i = a; i < b; ++i) {
      const double gi = folds[i].factor, den = 1 + sum_g2 - gi * gi;
      std::vector<double>& out = row(folds[i].to);
      for (size_t m = 0; m < out.size(); ++m) {
        double v = out[m] + gi / den * raw[size_t(folds[i].from)][m];
        for (size_t k = a; k < b; ++k)
          if (k != i) v -= folds[k].factor * gi / den * raw[size_t(folds[k].to)][m];
        out[m] = v;
      }
    }
    a = b;
  }
}

FrameStates analyzeFrames(Engine& e, const CoordinateTrajectories& kin, const std::vector<double>& times,
                          const std::vector<muscles::RigidTendonMuscle>& params, const PipelineOptions& opt,
                          SOProblem& so, PipelineResult& r) {
  const size_t nf = times.size();
  const int nc = e.numCoordinates(), nm = e.numMuscles();
  FrameStates x{std::vector<Eigen::VectorXd>(nf), std::vector<Eigen::VectorXd>(nf),
                std::vector<Eigen::VectorXd>(nf)};
  FrameWork w{Eigen::VectorXd(nc), Eigen::VectorXd(nm), Eigen::VectorXd(nm),
              Eigen::VectorXd(r.wrapping_diagnostics.labels.size())};
  const std::vector<models::BodyActuator> body_actuators = activeBodyActuators(e.model());
  for (size_t k = 0; k < nf; ++k) {
    const double t = times[k];
    kin.eval(t, x.q[k], x.qd[k], x.qdd[k]);
    pathsAndInverseDynamics(e, t, x.q[k], x.qd[k], x.qdd[k], w.tau, r);
    muscleAnalysis(e, params, opt, t, w, so.frames[k], r);
    // Body actuators' generalized forces per unit actuation, couplers' row folds.
    if (!body_actuators.empty()) {
      so.frames[k].actuator_columns.resize(nc, static_cast<Eigen::Index>(body_actuators.size()));
      for (size_t b = 0; b < body_actuators.size(); ++b)
        so.frames[k].actuator_columns.col(static_cast<Eigen::Index>(b)) =
            e.bodyActuatorGeneralizedForce(body_actuators[b]);
    }
    if (!e.model().couplers.empty()) {
      so.frames[k].folds = couplerFolds(e.model(), so.coordinate_names, x.q[k]);
      coupledMomentArms(so.frames[k].folds, r);
    }
  }
  return x;
}

// ---------------------------------------------------------------------------
// Static optimization over all frames
// ---------------------------------------------------------------------------

// Solves `so` (when asked and there are muscles) into the SO tables; returns per
// frame the muscle forces (nm) followed by the body actuators' actuations
// optimal_force·u (the column reserves, in column order); zero where SO did not
// run or a frame failed.
std::vector<Eigen::VectorXd> staticOptimization(const Engine& e, const SOProblem& so,
                                                const std::vector<Reserve>& reserves, const PipelineOptions& opt,
                                                PipelineResult& r) {
  const size_t nf = so.frames.size();
  const int nm = e.numMuscles();
  const int nb = so.numColumnReserves();
  std::vector<Eigen::VectorXd> muscle_force(nf, Eigen::VectorXd::Zero(nm + nb));
  if (opt.run_static_optimization && nm == 0) {
    r.warnings.push_back("static optimization not run: the model has no muscles" +
                         std::string(so.reserves.empty() && nb == 0 ? "" : " (its reserve/residual actuators are not used)"));
  }
  if (!(opt.run_static_optimization && nm > 0)) return muscle_force;
  auto ts = Clock::now();
  SOOptions so_options;
  if (opt.so_ipopt_only) so_options.solver = SOSolver::Ipopt;
  const SOResult res = solveStaticOptimization(so, so_options);
  r.timing.static_optimization = since(ts);
  r.timing.ipopt = res.ipopt_seconds;
  r.timing.so_qp = res.qp_seconds;
  r.so_qp_frames = res.qp_frames;
  r.so_ran = true;
  std::vector<std::string> labels = e.muscleNames();
  (void)reserves;  // so.reserves: these, then the body actuators
  for (const auto& rs : so.reserves) labels.push_back(rs.name);
  r.so_activation = table("Static Optimization", labels, nf, opt.lowpass_hz);
  r.so_force = table("Static Optimization", labels, nf, opt.lowpass_hz);
  Eigen::VectorXd act(labels.size()), frc(labels.size());
  for (size_t k = 0; k < nf; ++k) {
    const SOFrameResult& fr = res.frames[k];
    if (!fr.ok) {
      r.so_failure_times.push_back(fr.time);
      r.so_failure_messages.push_back(fr.message);
      continue;  // listed, never silently written
    }
    act << fr.activation, fr.reserve_control;
    frc << fr.force, fr.reserve_force;
    addRow(r.so_activation, fr.time, act);
    addRow(r.so_force, fr.time, frc);
    muscle_force[k].head(nm) = fr.force;
    for (size_t j = 0; j < so.reserves.size(); ++j)
      if (so.reserves[j].column >= 0) muscle_force[k][nm + so.reserves[j].column] = fr.reserve_force[j];
  }
  return muscle_force;
}

// ---------------------------------------------------------------------------
// Pass 2: joint reactions
// ---------------------------------------------------------------------------

// Joint reactions with the muscle forces and the body actuators' forces (as body
// forces); the rest of the ID forces (coordinate reserves and any residual,
// tau - R f - sum_b column_b·actuation_b, on every coordinate) are applied as
// mobility forces and reported apart.
void jointReactions(Engine& e, const std::vector<ResolvedReaction>& reactions, const std::vector<double>& times,
                    const FrameStates& x, const SOProblem& so, const std::vector<Eigen::VectorXd>& muscle_force,
                    const PipelineOptions& opt, PipelineResult& r) {
  const size_t nf = times.size();
  auto tr = Clock::now();
  r.reactions = table("Joint Reaction Loads", reactionLabels(reactions), nf, opt.lowpass_hz);
  Eigen::VectorXd loads, residual(e.numCoordinates());
  const std::vector<models::BodyActuator> body_actuators = activeBodyActuators(e.model());
  const int nm = e.numMuscles(), nb = static_cast<int>(body_actuators.size());
  for (size_t k = 0; k < nf; ++k) {
    e.setFrame(times[k], x.q[k], x.qd[k], /*with_kinematics=*/false);  // R of this frame is in so.frames[k]
    const Eigen::VectorXd f = muscle_force[k].head(nm);
    e.setMuscleTensions(f);
    residual = so.frames[k].tau - so.frames[k].R * f;
    if (nb > 0) {
      const Eigen::VectorXd actuation = muscle_force[k].tail(nb);
      residual -= so.frames[k].actuator_columns * actuation;
      e.setBodyActuatorForces(body_actuators, actuation);
    }
    e.setMobilityForces(residual);
    calcJointReactions(e, reactions, loads);
    addRow(r.reactions, times[k], loads);
  }
  r.timing.reactions = since(tr);
}

}  // namespace

PipelineResult runPipeline(const models::Model& model, const models::Storage& motion, bool in_degrees,
                           const PipelineOptions& opt) {
  const auto t_total = Clock::now();
  PipelineResult r;
  r.model_name = model.name;
  r.lowpass_hz = opt.lowpass_hz;

  // Engine set-up; requested reactions and reserves are checked before any computation.
  Engine e(model, engineOptions(opt));
  if (opt.external_loads) e.setExternalLoads(*opt.external_loads);
  recordEngineSetUp(model, e, r);
  const std::vector<ResolvedReaction> reactions = resolveReactions(e, opt.reactions);
  // Reserves must act on model coordinates (throws SOInputError, an InputError, naming them).
  // The model's own CoordinateActuators take part first, as in OpenSim's SO
  // (use_model_force_set), then the --reserves file's.
  std::vector<models::CoordinateActuator> actuators;
  for (const auto& a : model.actuators)
    if (a.applies_force) actuators.push_back(a);
  actuators.insert(actuators.end(), opt.reserves.begin(), opt.reserves.end());
  const std::vector<Reserve> reserves = resolveReserves(actuators, e.coordinateNames(), false);

  // Kinematics (throws KinematicsError naming the motion file and column).
  auto t0 = Clock::now();
  const CoordinateTrajectories kin = trajectories(e, motion, in_degrees, opt);
  if (!kin.missingCoordinates().empty()) {
    std::string names;
    for (const auto& n : kin.missingCoordinates()) names += (names.empty() ? "" : ", ") + n;
    r.warnings.push_back("the motion has no column for coordinate(s) " + names +
                         ": held at their default values, as OpenSim's inverse dynamics tool does");
  }
  if (!kin.ignoredColumns().empty()) {
    std::string cols, coords;
    for (const auto& n : kin.ignoredColumns()) cols += (cols.empty() ? "" : ", ") + n;
    for (const auto& n : kin.derivedCoordinates()) coords += (coords.empty() ? "" : ", ") + n;
    r.warnings.push_back("coordinate(s) " + coords +
                         " are set by their CoordinateCouplerConstraint (f of the independent coordinates) or "
                         "prescribed function, as OpenSim assembles them: the motion's column(s) " + cols +
                         " are ignored");
  }
  if (!kin.unusedColumns().empty()) {
    const auto& u = kin.unusedColumns();
    std::string names;
    for (size_t i = 0; i < u.size() && i < 6; ++i) names += (names.empty() ? "" : ", ") + u[i];
    if (u.size() > 6) names += ", ...";
    r.warnings.push_back(std::to_string(u.size()) + " motion column(s) are not coordinates of the model and are not "
                         "used: " + names);
  }
  const std::vector<double> times = frameTimes(kin, motion, opt);
  const size_t nf = times.size();
  r.frames = static_cast<int>(nf);
  r.timing.kinematics = since(t0);

  addOutputTables(e, nf, opt.lowpass_hz, r);
  const std::vector<muscles::RigidTendonMuscle> params = rigidTendonMuscles(model);  // per muscle type
  SOProblem so = soProblem(model, e, reserves, opt, nf);

  const FrameStates x = analyzeFrames(e, kin, times, params, opt, so, r);   // pass 1
  const std::vector<Eigen::VectorXd> muscle_force = staticOptimization(e, so, reserves, opt, r);
  jointReactions(e, reactions, times, x, so, muscle_force, opt, r);        // pass 2
  r.timing.total = since(t_total);
  return r;
}

CoordinateTrajectories motionTrajectories(const Engine& e, const models::Storage& motion, bool in_degrees,
                                          std::optional<double> lowpass_hz) {
  std::vector<bool> rotational;
  for (const auto& c : e.assembly().coordinates()) rotational.push_back(c.rotational);
  KinematicsOptions kopt;
  kopt.lowpass_hz = lowpass_hz;
  // A states file's speeds of Ball / Free rotations are OpenSim's u (angular
  // velocity), not q̇: differentiate the coordinates instead (Engine maps q̇ to u).
  kopt.use_speed_columns = e.assembly().qdotIsU();
  for (const auto& c : e.assembly().coordinates()) {
    kopt.default_values.push_back(c.default_value);
    kopt.ranges.emplace_back(c.range_min, c.range_max);
  }
  // Couplers' dependents and prescribed coordinates follow f (OpenSim's
  // Model::assemble in AnalyzeTool), not the motion's columns.
  kopt.couplers = e.model().couplers;
  bool any_prescribed = false;
  std::vector<models::FunctionPtr> prescribed;
  for (const auto& c : e.assembly().coordinates()) {
    models::FunctionPtr f;
    for (const models::Coordinate* mc : e.model().coordinates())
      if (mc->name == c.name) f = mc->prescribed_function;
    any_prescribed |= static_cast<bool>(f);
    prescribed.push_back(f);
  }
  if (any_prescribed) kopt.prescribed = std::move(prescribed);
  return CoordinateTrajectories(motion, e.coordinateNames(), rotational, in_degrees, kopt);
}

}  // namespace sinew::engine
