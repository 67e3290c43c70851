// Muscle-driven forward dynamics (see simulate_muscles.hpp).
#include <sinew/engine/errors.hpp>
#include <sinew/forward/simulate.hpp>
#include <sinew/forward/simulate_muscles.hpp>
#include <sinew/muscles/thelen2003.hpp>
#include <sinew/muscles/thelen2003_deprecated.hpp>
#include <sinew/muscles/thelen2003_elastic.hpp>

#include <pugixml.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <sstream>

namespace sinew::forward {

using namespace engine;  // forward/ builds on the engine's muscle paths and errors

namespace {

double interp(const std::vector<double>& t, const std::vector<double>& v, double x) {
  if (t.size() == 1 || x <= t.front()) return v.front();
  if (x >= t.back()) return v.back();
  const auto it = std::upper_bound(t.begin(), t.end(), x);
  const std::size_t k = std::size_t(it - t.begin());
  const double w = (x - t[k - 1]) / (t[k] - t[k - 1]);
  return (1 - w) * v[k - 1] + w * v[k];
}

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r\n");
  const auto e = s.find_last_not_of(" \t\r\n");
  return b == std::string::npos ? "" : s.substr(b, e - b + 1);
}

double parseNumber(const std::string& text, const std::string& where) {
  std::istringstream ss(text);
  double x = 0;
  if (!(ss >> x) || !std::isfinite(x)) throw InputError(where + ": expected a number, got '" + trim(text) + "'");
  return x;
}

}  // namespace

MuscleSignals MuscleSignals::fromStorage(const models::Storage& s, const std::vector<std::string>& muscles) {
  MuscleSignals out;
  const std::string src = s.source_file.empty() ? "controls" : s.source_file;
  if (s.rows() == 0) throw InputError(src + ": no rows");
  for (const auto& m : muscles) {
    int c = -1;
    for (const std::string& label : {m, m + ".excitation", m + ".activation", "/forceset/" + m,
                                     "/forceset/" + m + "/activation"})
      if (c < 0) c = s.columnIndex(label);
    if (c < 0) throw InputError(src + ": no column for muscle '" + m + "' (expected '" + m + "' or '" + m +
                                ".excitation' or '/forceset/" + m + "')");
    std::vector<double> v(s.rows());
    for (std::size_t r = 0; r < s.rows(); ++r) {
      v[r] = s.data[r][std::size_t(c)];
      if (!std::isfinite(v[r]))
        throw InputError(src + ": row " + std::to_string(r + 1) + ", muscle '" + m + "': non-finite value");
    }
    out.nodes_t_.push_back(s.time);
    out.nodes_v_.push_back(std::move(v));
  }
  return out;
}

MuscleSignals MuscleSignals::fromControlsXml(const std::string& path, const std::vector<std::string>& muscles) {
  pugi::xml_document doc;
  const pugi::xml_parse_result res = doc.load_file(path.c_str());
  if (!res) throw InputError(path + ": invalid XML: " + res.description());
  const pugi::xml_node objects = doc.select_node("//ControlSet/objects").node();
  if (!objects) throw InputError(path + ": no <ControlSet><objects> element");
  MuscleSignals out;
  for (const auto& m : muscles) {
    pugi::xml_node ctrl;
    for (pugi::xml_node c : objects.children("ControlLinear")) {
      const std::string n = c.attribute("name").as_string();
      if (n == m || n == m + ".excitation") ctrl = c;
    }
    if (!ctrl) throw InputError(path + ": no <ControlLinear name=\"" + m + "\"> for muscle '" + m + "'");
    std::vector<double> t, v;
    for (pugi::xml_node node : ctrl.child("x_nodes").children("ControlLinearNode")) {
      const std::string where = path + ": ControlLinear '" + m + "' node " + std::to_string(t.size() + 1);
      t.push_back(parseNumber(node.child_value("t"), where + " <t>"));
      v.push_back(parseNumber(node.child_value("value"), where + " <value>"));
      if (t.size() > 1 && !(t.back() > t[t.size() - 2])) throw InputError(where + ": times must increase");
    }
    if (t.empty()) throw InputError(path + ": ControlLinear '" + m + "' has no <x_nodes>");
    out.nodes_t_.push_back(std::move(t));
    out.nodes_v_.push_back(std::move(v));
  }
  return out;
}

MuscleSignals MuscleSignals::fromFile(const std::string& path, const std::vector<std::string>& muscles) {
  if (path.size() > 4 && path.substr(path.size() - 4) == ".xml") return fromControlsXml(path, muscles);
  return fromStorage(models::readStorage(path), muscles);
}

Eigen::VectorXd MuscleSignals::at(double t) const {
  Eigen::VectorXd e(size());
  for (int i = 0; i < size(); ++i) e[i] = interp(nodes_t_[std::size_t(i)], nodes_v_[std::size_t(i)], t);
  return e;
}

double MuscleSignals::firstTime() const { return nodes_t_.empty() ? 0 : nodes_t_.front().front(); }

void initialStateFromStorage(const Engine& engine, const models::Storage& s, double time, Eigen::VectorXd& q,
                             Eigen::VectorXd& u, Eigen::VectorXd& a, Eigen::VectorXd* fiber_lengths) {
  const std::string src = s.source_file.empty() ? "initial states" : s.source_file;
  if (s.rows() == 0) throw InputError(src + ": no rows");
  std::size_t r = 0;
  for (std::size_t k = 1; k < s.rows(); ++k)
    if (std::abs(s.time[k] - time) < std::abs(s.time[r] - time)) r = k;
  const int nc = engine.numCoordinates(), nm = engine.numMuscles();
  q.resize(nc);
  u.resize(nc);
  if (a.size() != nm) a = Eigen::VectorXd::Constant(nm, 0.05);
  const bool degrees = s.in_degrees.value_or(false);
  const auto& A = engine.assembly();
  for (int j = 0; j < nc; ++j) {
    const CoordinateInfo& c = A.coordinates()[std::size_t(j)];
    const std::string p4 = "/jointset/" + c.joint + "/" + c.name;
    int cq = s.columnIndex(c.name);
    if (cq < 0) cq = s.columnIndex(p4 + "/value");
    if (cq < 0) throw InputError(src + ": no column for coordinate '" + c.name + "' (expected '" + c.name + "' or '" +
                                 p4 + "/value')");
    const double scale = (degrees && c.rotational) ? M_PI / 180 : 1.0;
    q[j] = scale * s.data[r][std::size_t(cq)];
    int cu = s.columnIndex(c.name + "_u");
    if (cu < 0) cu = s.columnIndex(p4 + "/speed");
    if (cu >= 0) {
      u[j] = scale * s.data[r][std::size_t(cu)];
    } else if (s.rows() >= 2) {  // forward (or backward at the end) difference
      const std::size_t r1 = r + 1 < s.rows() ? r + 1 : r - 1;
      u[j] = scale * (s.data[r1][std::size_t(cq)] - s.data[r][std::size_t(cq)]) / (s.time[r1] - s.time[r]);
    } else {
      u[j] = 0;
    }
  }
  for (int i = 0; i < nm; ++i) {
    const std::string& m = engine.muscleNames()[std::size_t(i)];
    int c = s.columnIndex(m + ".activation");
    if (c < 0) c = s.columnIndex("/forceset/" + m + "/activation");
    if (c >= 0) a[i] = s.data[r][std::size_t(c)];
  }
  if (fiber_lengths) {
    *fiber_lengths = Eigen::VectorXd::Constant(nm, std::numeric_limits<double>::quiet_NaN());
    for (int i = 0; i < nm; ++i) {
      const std::string& m = engine.muscleNames()[std::size_t(i)];
      int c = s.columnIndex(m + ".fiber_length");
      if (c < 0) c = s.columnIndex("/forceset/" + m + "/fiber_length");
      if (c < 0) continue;
      const double v = s.data[r][std::size_t(c)];
      if (!(v > 0) || !std::isfinite(v))
        throw InputError(src + ": muscle '" + m + "': fiber_length must be a positive number, got " +
                         std::to_string(v));
      (*fiber_lengths)[i] = v;
    }
  }
}

std::function<Eigen::VectorXd(double)> reserveForcesFromStorage(
    const Engine& engine, const models::Storage& forces, const std::vector<models::CoordinateActuator>& reserves) {
  const std::string src = forces.source_file.empty() ? "forces" : forces.source_file;
  if (forces.rows() == 0) throw InputError(src + ": no rows");
  const auto& coords = engine.coordinateNames();
  std::vector<int> coord_of;
  std::vector<std::vector<double>> values;
  for (const models::CoordinateActuator& r : reserves) {
    const auto it = std::find(coords.begin(), coords.end(), r.coordinate);
    if (it == coords.end())
      throw InputError(src + ": reserve '" + r.name + "' acts on unknown coordinate '" + r.coordinate + "'");
    const int c = forces.columnIndex(r.name);
    if (c < 0) throw InputError(src + ": no column for reserve actuator '" + r.name + "'");
    std::vector<double> v(forces.rows());
    for (std::size_t k = 0; k < forces.rows(); ++k) {
      v[k] = forces.data[k][std::size_t(c)];
      if (!std::isfinite(v[k]))
        throw InputError(src + ": row " + std::to_string(k + 1) + ", reserve '" + r.name + "': non-finite value");
    }
    coord_of.push_back(int(it - coords.begin()));
    values.push_back(std::move(v));
  }
  const int nc = engine.numCoordinates();
  const std::vector<double> t_nodes = forces.time;
  return [=](double t) {
    Eigen::VectorXd tau = Eigen::VectorXd::Zero(nc);
    for (std::size_t r = 0; r < coord_of.size(); ++r) tau[coord_of[r]] += interp(t_nodes, values[r], t);
    return tau;
  };
}

namespace {

// The ODE right-hand side and its bookkeeping.
struct MuscleOde {
  Engine& engine;
  const MuscleSignals& controls;
  const MuscleForwardOptions& opt;
  std::vector<muscles::ThelenParams> params;
  std::vector<char> elastic;  // per muscle: fibre length is a state
  // Per muscle: Thelen2003Muscle_Deprecated (its elastic-tendon dynamics from
  // muscles/thelen2003_deprecated.hpp; with a rigid tendon the Thelen2003 curves).
  std::vector<char> deprecated;
  std::vector<muscles::ThelenDeprecatedParams> dparams;
  int nc, nm;
  int evaluations = 0;
  double paths_seconds = 0;
  Eigen::VectorXd tension, udot;

  MuscleOde(Engine& e, const MuscleSignals& c, const MuscleForwardOptions& o)
      : engine(e), controls(c), opt(o), nc(e.numCoordinates()), nm(e.numMuscles()) {
    for (const auto& name : e.muscleNames()) {
      const auto it = std::find_if(e.model().muscles.begin(), e.model().muscles.end(),
                                   [&](const models::Muscle& m) { return m.name == name; });
      params.push_back(muscles::thelenParamsFrom(it->params));
      deprecated.push_back(it->type == models::MuscleType::Thelen2003Deprecated);
      dparams.push_back(muscles::thelenDeprecatedParamsFrom(it->params));
      elastic.push_back(o.tendon == TendonModel::Elastic ||
                        (o.tendon == TendonModel::AsModel && !params.back().ignore_tendon_compliance));
    }
    tension.resize(nm);
  }
  int iA() const { return 2 * nc; }           // activations
  int iL() const { return 2 * nc + nm; }      // fibre lengths (constant for rigid tendons)
  int iW() const { return 2 * nc + 2 * nm; }  // work on the skeleton, then fibre work
  int size() const { return iW() + 2; }

  // Tendon elastic energy at (q, y) [J]; engine.setFrame must be at q.
  double tendonEnergy(const Eigen::VectorXd& y) const {
    double E = 0;
    for (int i = 0; i < nm; ++i)
      if (elastic[std::size_t(i)] && deprecated[std::size_t(i)]) {
        const double lf = y[iL() + i], L = engine.muscleLengths()[i];
        const double ca = std::cos(muscles::deprecated::pennationAngle(dparams[std::size_t(i)], lf));
        E += muscles::deprecated::tendonEnergy(dparams[std::size_t(i)], L - lf * ca);
      } else if (elastic[std::size_t(i)]) {
        const muscles::ElasticTendonState st = muscles::calcElasticTendonState(
            params[std::size_t(i)], engine.muscleLengths()[i], y[iL() + i], y[iA() + i]);
        E += muscles::calcTendonElasticEnergy(params[std::size_t(i)], st.tendon_length);
      }
    return E;
  }

  // y = (q, u, a, l_f, W, W_fibre).
  void rhs(double t, const Eigen::VectorXd& y, Eigen::VectorXd& dy) {
    ++evaluations;
    const Eigen::VectorXd q = y.segment(0, nc), u = y.segment(nc, nc);
    const auto t0 = std::chrono::steady_clock::now();
    engine.setFrame(t, q, u);
    paths_seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const Eigen::VectorXd e = controls.at(t);
    dy.resize(y.size());
    double power = 0, fiber_power = 0;
    for (int i = 0; i < nm; ++i) {
      const muscles::ThelenParams& p = params[std::size_t(i)];
      // Activation: the state, or (no activation dynamics) the signal itself at t.
      const double a_raw = opt.activation_dynamics ? y[iA() + i] : e[i];
      const double a = muscles::clampActivation(p, a_raw);
      const double L = engine.muscleLengths()[i], Ldot = engine.muscleLengtheningSpeeds()[i];
      dy[iA() + i] = opt.activation_dynamics ? muscles::calcActivationDerivative(p, y[iA() + i], e[i]) : 0.0;
      if (elastic[std::size_t(i)] && deprecated[std::size_t(i)]) {
        // Thelen2003Muscle_Deprecated: constant time constants, no activation clamp,
        // fibre velocity from its damped inverse f-v (OpenSim computeActuation).
        const muscles::ThelenDeprecatedParams& dp = dparams[std::size_t(i)];
        if (opt.activation_dynamics) dy[iA() + i] = muscles::deprecated::activationDerivative(dp, a_raw, e[i]);
        const muscles::deprecated::State st = muscles::deprecated::calcState(dp, L, Ldot, y[iL() + i], a_raw);
        tension[i] = st.tendon_force;
        dy[iL() + i] = st.fiber_velocity;
        power += -tension[i] * Ldot;
        if (st.cos_pennation > 1e-12) fiber_power += -st.tendon_force * st.fiber_velocity / st.cos_pennation;
        continue;
      }
      if (elastic[std::size_t(i)]) {
        // Thelen2003 elastic tendon: tension = tendon force, dl_f/dt from the inverse
        // force-velocity relation (OpenSim Thelen2003Muscle::calcMuscleDynamicsInfo).
        const muscles::ElasticTendonState st = muscles::calcElasticTendonState(p, L, y[iL() + i], a_raw);
        tension[i] = st.tendon_force;
        dy[iL() + i] = st.fiber_velocity;
        power += -tension[i] * Ldot;
        fiber_power += -st.tendon_force * st.fiber_velocity / st.cos_pennation;  // -F_T d(l_f cos phi)/dt
        continue;
      }
      dy[iL() + i] = 0;
      const muscles::RigidTendonKinematics k = muscles::calcRigidTendonKinematics(p, L, Ldot);
      const muscles::RigidTendonForces f = muscles::calcRigidTendonForces(p, L, Ldot, true);
      // Thelen2003 rigid tendon: active (exact f_V(a)) + passive along the tendon;
      // or the static-optimization model (RS2020 Eq. 20 with f_V at a = 1).
      tension[i] = opt.so_force_model
                       ? a_raw * f.active_per_activation + (opt.so_passive ? f.passive : 0.0)
                       : muscles::calcActiveFiberForceAlongTendon(p, k, a) + f.passive;
      power += -tension[i] * Ldot;
      fiber_power += -tension[i] * Ldot;
    }
    engine.setMuscleTensions(tension);
    if (opt.generalized_forces) {
      const Eigen::VectorXd tau = opt.generalized_forces(t);
      engine.setMobilityForces(tau);
      power += tau.dot(u);
      fiber_power += tau.dot(u);
    }
    engine.calcForwardAccelerations(udot);
    dy.segment(0, nc) = u;  // qdot = u for Pin / Slider
    dy.segment(nc, nc) = udot;
    dy[iW()] = power;            // dW/dt: on the skeleton
    dy[iW() + 1] = fiber_power;  // by the fibres (and generalized forces)
  }

  double mechanicalEnergy(double t, const Eigen::VectorXd& y) {
    engine.setFrame(t, y.segment(0, nc), y.segment(nc, nc));
    const SimTK::State& s = engine.state();
    engine.system().realize(s, SimTK::Stage::Dynamics);
    return engine.system().calcKineticEnergy(s) + engine.system().calcPotentialEnergy(s);  // gravity
  }
};

}  // namespace

MuscleForwardResult simulateMuscleDriven(Engine& engine, const MuscleSignals& controls, const Eigen::VectorXd& q0,
                                         const Eigen::VectorXd& u0, const Eigen::VectorXd& a0,
                                         const MuscleForwardOptions& opt) {
  const int nc = engine.numCoordinates(), nm = engine.numMuscles();
  if (q0.size() != nc || u0.size() != nc || a0.size() != nm)
    throw InputError("simulateMuscleDriven: expected " + std::to_string(nc) + " coordinates/speeds and " +
                     std::to_string(nm) + " activations");
  if (controls.size() != nm) throw InputError("simulateMuscleDriven: controls for " + std::to_string(controls.size()) +
                                              " muscles, model has " + std::to_string(nm));
  if (!(opt.end_time > opt.start_time)) throw InputError("simulateMuscleDriven: end time must exceed start time");
  const auto wall0 = std::chrono::steady_clock::now();
  MuscleOde ode(engine, controls, opt);
  const int n = ode.size();
  Eigen::VectorXd y = Eigen::VectorXd::Zero(n);
  y.segment(0, nc) = q0;
  y.segment(nc, nc) = u0;
  y.segment(ode.iA(), nm) = a0;
  if (!opt.activation_dynamics) y.segment(ode.iA(), nm) = controls.at(opt.start_time);
  // Fibre lengths: tendon-fibre equilibrium at t0 (elastic), rigid-tendon value otherwise.
  engine.setFrame(opt.start_time, q0, u0);
  for (int i = 0; i < nm; ++i) {
    const muscles::ThelenParams& p = ode.params[std::size_t(i)];
    const double L = engine.muscleLengths()[i], Ldot = engine.muscleLengtheningSpeeds()[i];
    const bool given = opt.initial_fiber_lengths.size() == nm && std::isfinite(opt.initial_fiber_lengths[i]);
    y[ode.iL() + i] = !ode.elastic[std::size_t(i)] ? muscles::calcRigidTendonKinematics(p, L, Ldot).fiber_length
                      : given                      ? opt.initial_fiber_lengths[i]
                      : ode.deprecated[std::size_t(i)]
                          ? muscles::deprecated::equilibriumFiberLength(ode.dparams[std::size_t(i)], L, y[ode.iA() + i])
                               : muscles::calcEquilibriumFiberLength(p, L, Ldot, y[ode.iA() + i]);
  }
  const double Et0 = ode.tendonEnergy(y);

  MuscleForwardResult res;
  res.states.name = "states";
  res.states.in_degrees = false;
  const auto& A = engine.assembly();
  for (int j = 0; j < nc; ++j)
    res.states.labels.push_back("/jointset/" + A.coordinates()[std::size_t(j)].joint + "/" +
                                A.coordinates()[std::size_t(j)].name + "/value");
  for (int j = 0; j < nc; ++j)
    res.states.labels.push_back("/jointset/" + A.coordinates()[std::size_t(j)].joint + "/" +
                                A.coordinates()[std::size_t(j)].name + "/speed");
  for (const auto& m : engine.muscleNames()) res.states.labels.push_back("/forceset/" + m + "/activation");
  for (int i = 0; i < nm; ++i)
    if (ode.elastic[std::size_t(i)])
      res.states.labels.push_back("/forceset/" + engine.muscleNames()[std::size_t(i)] + "/fiber_length");
  for (const char* l : {"muscle_work", "fiber_work", "tendon_energy", "mechanical_energy"})
    res.states.labels.push_back(l);
  auto record = [&](double t) {
    std::vector<double> row(y.data(), y.data() + ode.iL());
    for (int i = 0; i < nm; ++i)
      if (ode.elastic[std::size_t(i)]) row.push_back(y[ode.iL() + i]);
    row.push_back(y[ode.iW()]);
    row.push_back(y[ode.iW() + 1]);
    const double Emech = ode.mechanicalEnergy(t, y);  // sets the frame at q
    row.push_back(ode.tendonEnergy(y));
    row.push_back(Emech);
    res.states.time.push_back(t);
    res.states.data.push_back(std::move(row));
  };
  const double E0 = ode.mechanicalEnergy(opt.start_time, y);
  record(opt.start_time);

  // Dormand-Prince 5(4) coefficients (Dormand & Prince 1980, Table 2).
  static const double c2 = 1. / 5, c3 = 3. / 10, c4 = 4. / 5, c5 = 8. / 9;
  static const double a21 = 1. / 5, a31 = 3. / 40, a32 = 9. / 40, a41 = 44. / 45, a42 = -56. / 15, a43 = 32. / 9,
                      a51 = 19372. / 6561, a52 = -25360. / 2187, a53 = 64448. / 6561, a54 = -212. / 729,
                      a61 = 9017. / 3168, a62 = -355. / 33, a63 = 46732. / 5247, a64 = 49. / 176,
                      a65 = -5103. / 18656, b1 = 35. / 384, b3 = 500. / 1113, b4 = 125. / 192, b5 = -2187. / 6784,
                      b6 = 11. / 84;
  static const double e1 = 71. / 57600, e3 = -71. / 16695, e4 = 71. / 1920, e5 = -17253. / 339200, e6 = 22. / 525,
                      e7 = -1. / 40;
  Eigen::VectorXd k1, k2, k3, k4, k5, k6, k7, y5, err;
  double t = opt.start_time, h = std::min(1e-4, opt.output_interval);
  ode.rhs(t, y, k1);
  long k_out = 1;
  while (t < opt.end_time - 1e-12) {
    const double t_out = std::min(opt.start_time + double(k_out) * opt.output_interval, opt.end_time);
    bool hit = false;
    if (t + h >= t_out - 1e-12) {
      h = t_out - t;
      hit = true;
    }
    ode.rhs(t + c2 * h, y + h * (a21 * k1), k2);
    ode.rhs(t + c3 * h, y + h * (a31 * k1 + a32 * k2), k3);
    ode.rhs(t + c4 * h, y + h * (a41 * k1 + a42 * k2 + a43 * k3), k4);
    ode.rhs(t + c5 * h, y + h * (a51 * k1 + a52 * k2 + a53 * k3 + a54 * k4), k5);
    ode.rhs(t + h, y + h * (a61 * k1 + a62 * k2 + a63 * k3 + a64 * k4 + a65 * k5), k6);
    y5 = y + h * (b1 * k1 + b3 * k3 + b4 * k4 + b5 * k5 + b6 * k6);
    ode.rhs(t + h, y5, k7);
    err = h * (e1 * k1 + e3 * k3 + e4 * k4 + e5 * k5 + e6 * k6 + e7 * k7);
    double en = 0;
    for (int i = 0; i < n; ++i) {
      const double sc = opt.accuracy * (1 + std::max(std::abs(y[i]), std::abs(y5[i])));
      en = std::max(en, std::abs(err[i]) / sc);
    }
    if (!std::isfinite(en)) en = 1e10;
    if (en <= 1) {
      t = hit ? t_out : t + h;
      y = y5;
      if (!opt.activation_dynamics) y.segment(ode.iA(), nm) = controls.at(t);  // recorded activations = signals
      k1 = k7;  // FSAL
      ++res.steps;
      if (hit) {
        record(t);
        ++k_out;
        if (simulationStopRequest() != 0) {
          res.interrupted = true;
          break;
        }
      }
    } else {
      ++res.rejected;
      if (h < 1e-12) throw InputError("simulateMuscleDriven: step size underflow at t = " + std::to_string(t));
    }
    const double fac = en > 0 ? 0.9 * std::pow(en, -0.2) : 5.0;
    h = h * std::clamp(fac, 0.2, 5.0);
    h = std::min(h, opt.output_interval);
  }
  res.end_time = t;
  res.evaluations = ode.evaluations;
  res.paths_seconds = ode.paths_seconds;
  res.work = y[ode.iW()];
  res.fiber_work = y[ode.iW() + 1];
  res.energy_change = ode.mechanicalEnergy(t, y) - E0;
  res.tendon_energy_change = ode.tendonEnergy(y) - Et0;
  res.elastic_muscles = int(std::count(ode.elastic.begin(), ode.elastic.end(), 1));
  res.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  return res;
}

}  // namespace sinew::forward
