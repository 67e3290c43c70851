// `sinew id` pipeline: kinematics -> paths/ID per frame -> SO -> reactions.
#include <sinew/engine/errors.hpp>
#include <sinew/engine/kinematics.hpp>
#include <sinew/engine/pipeline.hpp>
#include <sinew/engine/static_optimization.hpp>
#include <sinew/muscles/thelen2003.hpp>

#include <chrono>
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

}  // namespace

PipelineResult runPipeline(const models::Model& model, const models::Storage& motion, bool in_degrees,
                           const PipelineOptions& opt) {
  const auto t_total = Clock::now();
  PipelineResult r;
  r.model_name = model.name;
  r.lowpass_hz = opt.lowpass_hz;

  EngineOptions eo;
  eo.one_sided_cylinders = eo.finite_cylinders = opt.opensim_cylinders;
  Engine e(model, eo);
  const int nc = e.numCoordinates(), nm = e.numMuscles();
  r.assignments = e.wrapAssignments();
  r.warnings = model.warnings;
  r.warnings.insert(r.warnings.end(), e.warnings().begin(), e.warnings().end());
  const auto reactions = resolveReactions(e, opt.reactions);

  // Reserves must act on model coordinates (throws SOInputError, an InputError, naming them).
  const std::vector<Reserve> reserves = resolveReserves(opt.reserves, e.coordinateNames(), false);

  // Kinematics (throws KinematicsError naming the motion file and column).
  auto t0 = Clock::now();
  std::vector<bool> rotational;
  for (const auto& c : e.assembly().coordinates()) rotational.push_back(c.rotational);
  KinematicsOptions kopt;
  kopt.lowpass_hz = opt.lowpass_hz;
  CoordinateTrajectories kin(motion, e.coordinateNames(), rotational, in_degrees, kopt);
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
  const std::vector<double> times = (opt.start_time || opt.end_time)
                                        ? kin.sampleTimes(opt.start_time.value_or(kin.startTime()),
                                                          opt.end_time.value_or(kin.endTime()))
                                        : kin.sampleTimes();
  const size_t nf = times.size();
  r.frames = static_cast<int>(nf);
  r.timing.kinematics = since(t0);

  // Tables.
  std::vector<std::string> id_labels, muscles = e.muscleNames();
  for (const auto& c : e.assembly().coordinates()) id_labels.push_back(c.name + (c.rotational ? "_moment" : "_force"));
  r.inverse_dynamics = table("Inverse Dynamics", id_labels, nf, opt.lowpass_hz);
  r.length = table("Length", muscles, nf, opt.lowpass_hz);
  r.lengthening_speed = table("LengtheningSpeed", muscles, nf, opt.lowpass_hz);
  r.fiber_length = table("FiberLength", muscles, nf, opt.lowpass_hz);
  r.pennation_angle = table("PennationAngle", muscles, nf, opt.lowpass_hz);
  for (const auto& c : e.coordinateNames()) r.moment_arms.push_back(table("MomentArm_" + c, muscles, nf, opt.lowpass_hz));
  std::vector<std::string> diag_labels;
  for (int i = 0; i < nm; ++i) {
    diag_labels.push_back(muscles[i] + "_iterations");
    diag_labels.push_back(muscles[i] + "_path_error");
    diag_labels.push_back(muscles[i] + "_converged");
    for (const auto& ob : e.paths()[i].obstacles) diag_labels.push_back(muscles[i] + "_contact_" + ob.name);
  }
  r.wrapping_diagnostics = table("Wrapping_diagnostics", diag_labels, nf, opt.lowpass_hz);

  std::vector<muscles::ThelenParams> params;
  for (const auto& m : model.muscles) params.push_back(muscles::thelenParamsFrom(m.params));

  // Pass 1: paths, muscle analysis, inverse dynamics, SO frames.
  SOProblem so;
  so.muscle_names = muscles;
  so.coordinate_names = e.coordinateNames();
  so.a_min.resize(nm);
  so.a_max.resize(nm);
  for (int i = 0; i < nm; ++i) {
    so.a_min[i] = model.muscles[i].min_control;
    so.a_max[i] = model.muscles[i].max_control;
  }
  so.reserves = reserves;
  so.exponent = opt.exponent;
  so.frames.resize(nf);
  std::vector<Eigen::VectorXd> Q(nf), QD(nf), QDD(nf);
  Eigen::VectorXd tau(nc), fl(nm), pen(nm), diag(diag_labels.size());
  for (size_t k = 0; k < nf; ++k) {
    const double t = times[k];
    kin.eval(t, Q[k], QD[k], QDD[k]);
    auto tp = Clock::now();
    e.setFrame(t, Q[k], QD[k]);
    r.timing.paths += since(tp);
    auto ti = Clock::now();
    e.calcInverseDynamics(QDD[k], tau);
    r.timing.inverse_dynamics += since(ti);
    addRow(r.inverse_dynamics, t, tau);

    const Eigen::VectorXd& L = e.muscleLengths();
    const Eigen::VectorXd& Ld = e.muscleLengtheningSpeeds();
    SOFrame& f = so.frames[k];
    f.time = t;
    f.tau = tau;
    f.R = e.momentArms();
    f.f_active.resize(nm);
    f.f_passive.resize(nm);
    bool failed = false;
    int d = 0;
    for (int i = 0; i < nm; ++i) {
      const auto kinm = muscles::calcRigidTendonKinematics(params[i], L[i], Ld[i]);
      fl[i] = kinm.fiber_length;
      pen[i] = kinm.pennation_angle;
      const auto forces = muscles::calcRigidTendonForces(params[i], L[i], Ld[i], opt.physiological);
      f.f_active[i] = forces.active_per_activation;
      f.f_passive[i] = opt.passive ? forces.passive : 0.0;
      const PathDiagnostics& pd = e.pathDiagnostics(i);
      diag[d++] = pd.iterations;
      diag[d++] = pd.path_error;
      diag[d++] = pd.converged ? 1 : 0;
      for (bool c : pd.in_contact) diag[d++] = c ? 1 : 0;
      failed = failed || !pd.converged;
      r.max_path_error = std::max(r.max_path_error, pd.path_error);
      r.max_newton_iterations = std::max(r.max_newton_iterations, pd.iterations);
    }
    if (failed) r.path_failure_times.push_back(t);
    addRow(r.length, t, L);
    addRow(r.lengthening_speed, t, Ld);
    addRow(r.fiber_length, t, fl);
    addRow(r.pennation_angle, t, pen);
    for (int j = 0; j < nc; ++j) addRow(r.moment_arms[j], t, e.momentArms().row(j).transpose());
    addRow(r.wrapping_diagnostics, t, diag);
  }

  // Static optimization over all frames.
  std::vector<Eigen::VectorXd> muscle_force(nf, Eigen::VectorXd::Zero(nm));
  if (opt.run_static_optimization && nm > 0) {
    auto ts = Clock::now();
    const SOResult res = solveStaticOptimization(so);
    r.timing.static_optimization = since(ts);
    r.timing.ipopt = res.ipopt_seconds;
    r.so_ran = true;
    std::vector<std::string> labels = muscles;
    for (const auto& rs : reserves) labels.push_back(rs.name);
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
      muscle_force[k] = fr.force;
    }
  }

  // Pass 2: joint reactions with the muscle forces; the rest of the ID forces
  // (reserves and any residual) are applied as mobility forces and reported apart.
  auto tr = Clock::now();
  r.reactions = table("Joint Reaction Loads", reactionLabels(reactions), nf, opt.lowpass_hz);
  Eigen::VectorXd loads, residual(nc);
  for (size_t k = 0; k < nf; ++k) {
    e.setFrame(times[k], Q[k], QD[k], /*with_kinematics=*/false);  // R of this frame is in so.frames[k]
    e.setMuscleTensions(muscle_force[k]);
    residual = so.frames[k].tau - so.frames[k].R * muscle_force[k];
    e.setMobilityForces(residual);
    calcJointReactions(e, reactions, loads);
    addRow(r.reactions, times[k], loads);
  }
  r.timing.reactions = since(tr);
  r.timing.total = since(t_total);
  return r;
}

}  // namespace sinew::engine
