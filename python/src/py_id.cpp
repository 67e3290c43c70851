// sinew.id and sinew.kinematics: the `sinew id` pipeline in memory
// (engine::runPipeline, as apps/cmd_id.cpp calls it) and its kinematics stage.
// The option handling and summary.json follow apps/cmd_id.cpp line by line so
// that IdRun.write() writes the CLI's files byte for byte
// (tests/python/test_id.py compares them).
#include "py_common.hpp"
#include "py_model.hpp"

#include <sinew/engine/errors.hpp>
#include <sinew/engine/kinematics.hpp>
#include <sinew/engine/pipeline.hpp>
#include <sinew/models/external_loads.hpp>
#include <sinew/models/io.hpp>
#include <sinew/models/model.hpp>
#include <sinew/models/storage.hpp>

#include <chrono>
#include <cmath>
#include <cstring>
#include <mutex>
#include <sstream>

namespace sinew::python {

namespace {

using nlohmann::json;

// The model argument: a sinew.Model (its description is copied) or a path.
struct ModelArg {
  models::Model model;
  std::string label;  // summary "model": the path as given
  std::optional<bool> opensim_cylinders;  // from a sinew.Model
};

ModelArg modelArg(const py::handle& obj) {
  ModelArg a;
  if (py::isinstance<PyModel>(obj)) {
    const PyModel& m = obj.cast<const PyModel&>();
    a.model = m.model();
    a.label = m.path();
    a.opensim_cylinders = m.opensimCylinders();
  } else {
    a.label = pathArg(obj, "model");
    py::gil_scoped_release nogil;
    a.model = models::readOsim(a.label);
  }
  return a;
}

// A motion given in memory: (labels, time (rows,), data (rows, labels)).
models::Storage motionTable(const py::tuple& t) {
  models::Storage s;
  s.name = "motion";
  s.source_file = "<motion table>";
  s.labels = t[0].cast<std::vector<std::string>>();
  const py::object time_obj = t[1], data_obj = t[2];
  auto time = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(time_obj);
  auto data = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(data_obj);
  if (!time || !data || time.ndim() != 1 || data.ndim() != 2 || data.shape(0) != time.shape(0) ||
      data.shape(1) != static_cast<py::ssize_t>(s.labels.size()))
    throw ArgumentError("motion: expected time of shape (rows,) and data of shape (rows, " +
                        std::to_string(s.labels.size()) + ")");
  for (py::ssize_t k = 0; k < time.shape(0); ++k) {
    const double tk = time.at(k);
    if (!std::isfinite(tk) || (k > 0 && !(tk > s.time.back())))
      throw ArgumentError("motion: time[" + std::to_string(k) + "] = " + std::to_string(tk) +
                          ": expected finite, strictly increasing times [s]");
    s.time.push_back(tk);
    std::vector<double> row(static_cast<size_t>(data.shape(1)));
    for (py::ssize_t c = 0; c < data.shape(1); ++c) {
      row[static_cast<size_t>(c)] = data.at(k, c);
      if (!std::isfinite(row[static_cast<size_t>(c)]))
        throw ArgumentError("motion: non-finite value at row " + std::to_string(k) + ", column '" +
                            s.labels[static_cast<size_t>(c)] + "'");
    }
    s.data.push_back(std::move(row));
  }
  return s;
}

// The motion argument as readMotion() gives it (degrees rule of models/io.hpp).
struct MotionArg {
  models::Motion m;
  std::string label;  // summary "motion"
};

MotionArg motionArg(const py::handle& obj, const py::handle& in_degrees) {
  MotionArg a;
  const std::optional<bool> deg = in_degrees.is_none() ? std::nullopt : std::optional<bool>(in_degrees.cast<bool>());
  if (py::isinstance<py::tuple>(obj)) {
    a.label = "<motion table>";
    a.m.table = motionTable(py::reinterpret_borrow<py::tuple>(obj));
    a.m.in_degrees = deg.value_or(false);  // arrays: radians unless told
    a.m.table.in_degrees = a.m.in_degrees;
  } else {
    a.label = pathArg(obj, "motion");
    py::gil_scoped_release nogil;
    a.m = models::readMotion(a.label, deg);
  }
  return a;
}

bool hasSpeedColumns(const models::Storage& motion) {  // as apps/cmd_id.cpp
  for (const auto& l : motion.labels)
    if (l.size() > 6 && l.compare(l.size() - 6, 6, "/speed") == 0) return true;
  return false;
}

// lowpass: "auto" (6 Hz; a states file unfiltered, as `sinew id` without --lowpass), None, or Hz > 0.
std::optional<double> lowpassArg(const py::handle& obj, const models::Storage& motion, std::vector<std::string>& notes,
                                 const std::string& motion_label) {
  if (obj.is_none()) return std::nullopt;
  if (py::isinstance<py::str>(obj)) {
    const std::string s = obj.cast<std::string>();
    if (s == "none" || s == "off") return std::nullopt;
    if (s != "auto") throw ArgumentError("lowpass: expected a cutoff in Hz (> 0), None or 'auto', got '" + s + "'");
    if (hasSpeedColumns(motion)) {
      notes.push_back(motion_label + " is a states file (/speed columns): used unfiltered with its own speeds, "
                      "as OpenSim's tools use a states file (lowpass=N filters q and differentiates it instead)");
      return std::nullopt;
    }
    return 6.0;
  }
  double v = 0;
  try {
    v = obj.cast<double>();
  } catch (const py::cast_error&) {
    throw ArgumentError("lowpass: expected a cutoff in Hz (> 0), None or 'auto'");
  }
  if (!(v > 0 && std::isfinite(v))) throw ArgumentError("lowpass: expected a cutoff in Hz (> 0), got " + std::to_string(v));
  return v;
}

std::optional<double> optionalDouble(const py::handle& obj, const std::string& what) {
  if (obj.is_none()) return std::nullopt;
  const double v = obj.cast<double>();
  if (!std::isfinite(v)) throw ArgumentError(what + ": expected a finite time [s]");
  return v;
}

std::string oneOf(const std::string& v, const std::vector<std::string>& allowed, const std::string& what) {
  for (const auto& a : allowed)
    if (v == a) return v;
  throw ArgumentError(what + ": expected one of " + quotedList(allowed) + ", got '" + v + "'");
}

// Everything `sinew id` decides from its options, for runPipeline and the summary.
struct IdSetup {
  ModelArg model;
  MotionArg motion;
  engine::PipelineOptions opt;
  std::string external_loads_file, criterion;
  std::vector<std::string> notices;
};

// The result object behind sinew.IdResult.
class IdRun {
 public:
  engine::PipelineResult r;
  json summary;  // the `sinew id --json` summary without "files"; "out" null until write()
  std::vector<std::string> notices;

  // (key, table name, labels, time, data) per table, in the CLI's file order.
  py::list tables() const {
    py::list out;
    auto add = [&](const std::string& key, const models::Storage& s) {
      const long rows = static_cast<long>(s.rows()), cols = static_cast<long>(s.labels.size());
      py::array_t<double> data = newArray({rows, cols});
      double* d = data.mutable_data();
      for (long k = 0; k < rows; ++k)
        if (cols) std::memcpy(d + k * cols, s.data[static_cast<size_t>(k)].data(), sizeof(double) * size_t(cols));
      out.append(py::make_tuple(key, s.name, s.labels, toArray(s.time), data));
    };
    add("inverse_dynamics", r.inverse_dynamics);
    add("MuscleAnalysis_Length", r.length);
    add("MuscleAnalysis_LengtheningSpeed", r.lengthening_speed);
    add("MuscleAnalysis_FiberLength", r.fiber_length);
    add("MuscleAnalysis_PennationAngle", r.pennation_angle);
    for (const auto& s : r.moment_arms) add("MuscleAnalysis_" + s.name, s);
    add("Wrapping_diagnostics", r.wrapping_diagnostics);
    if (r.so_ran) {
      add("StaticOptimization_activation", r.so_activation);
      add("StaticOptimization_force", r.so_force);
    }
    add("JointReaction_ReactionLoads", r.reactions);
    return out;
  }

  // writePipelineOutputs with the CLI's summary.json (no timings, "out" = dir).
  std::vector<std::string> write(const std::string& dir, bool csv) const {
    json file_summary = summary;
    file_summary.erase("timing_s");
    file_summary["out"] = dir;
    file_summary["files"] = engine::pipelineOutputNames(r, csv);
    return engine::writePipelineOutputs(r, dir, csv, file_summary.dump(2));
  }
};

// apps/cmd_id.cpp peakReactions: largest |F| [N] per reaction joint.
json peakReactions(const engine::PipelineResult& r) {
  json peaks = json::object();
  for (size_t c = 0; c + 2 < r.reactions.labels.size(); c += 9) {
    double peak = 0;
    for (const auto& row : r.reactions.data)
      peak = std::max(peak, std::sqrt(row[c] * row[c] + row[c + 1] * row[c + 1] + row[c + 2] * row[c + 2]));
    const std::string& l = r.reactions.labels[c];
    peaks[l.substr(0, l.size() - 3)] = peak;
  }
  return peaks;
}

// apps/cmd_id.cpp summaryJson (same keys, same order: nlohmann::json sorts them).
json summaryJson(const IdSetup& a, const engine::PipelineResult& r) {
  json s;
  s["model"] = a.model.label;
  s["motion"] = a.motion.label;
  s["external_loads"] = a.external_loads_file.empty() ? json(nullptr) : json(a.external_loads_file);
  s["frames"] = r.frames;
  s["lowpass_hz"] = r.lowpass_hz ? json(*r.lowpass_hz) : json("none");
  s["in_degrees"] = a.motion.m.in_degrees;
  s["opensim_cylinders"] = a.opt.opensim_cylinders;
  s["static_optimization"] = {{"ran", r.so_ran},
                              {"criterion", a.criterion},
                              {"failed_frames", r.so_failure_times},
                              {"failure_messages", r.so_failure_messages}};
  if (!r.so_ran) s["static_optimization"]["note"] = "not run: reactions computed with zero muscle force";
  s["path_failures"] = r.path_failure_times;
  s["max_path_error"] = r.max_path_error;
  s["max_newton_iterations"] = r.max_newton_iterations;
  s["peak_reactions"] = peakReactions(r);
  json wa = json::array();
  for (const auto& as : r.assignments) wa.push_back(as.describe());
  s["wrap_assignments"] = wa;
  json skips = json::array();  // wrap objects skipped: a segment end point inside them (issue 24)
  for (const auto& k : r.wrap_skips)
    skips.push_back({{"muscle", k.muscle}, {"wrap_object", k.wrap_object}, {"frames", k.frames},
                     {"first_time", k.first_time}});
  s["wrap_skips"] = skips;
  s["warnings"] = r.warnings;
  s["out"] = nullptr;
  s["timing_s"] = {{"kinematics", r.timing.kinematics},
                   {"paths", r.timing.paths},
                   {"inverse_dynamics", r.timing.inverse_dynamics},
                   {"static_optimization", r.timing.static_optimization},
                   {"ipopt", r.timing.ipopt},
                   {"reactions", r.timing.reactions},
                   {"total", r.timing.total}};
  return s;
}

// Reaction requests from joints ("all", "a,b" or a list) and the on/in keywords.
std::vector<engine::ReactionRequest> reactionRequests(const py::handle& joints, const std::string& on,
                                                      const std::string& in) {
  const auto on_v = oneOf(on, {"child", "parent"}, "reactions_on") == "child" ? engine::ReactionBody::Child
                                                                               : engine::ReactionBody::Parent;
  const std::string in_s = oneOf(in, {"ground", "child", "parent"}, "reactions_in");
  const auto in_v = in_s == "ground"  ? engine::ReactionFrame::Ground
                    : in_s == "child" ? engine::ReactionFrame::Child
                                      : engine::ReactionFrame::Parent;
  std::vector<std::string> names;
  if (py::isinstance<py::str>(joints)) {
    const std::string j = joints.cast<std::string>();
    for (size_t p = 0; p <= j.size();) {
      const size_t q = std::min(j.find(',', p), j.size());
      if (q > p) names.push_back(j.substr(p, q - p));
      p = q + 1;
    }
  } else {
    names = joints.cast<std::vector<std::string>>();
  }
  std::vector<engine::ReactionRequest> out;
  for (const auto& n : names) {
    engine::ReactionRequest q;
    q.joint = n;
    q.on = on_v;
    q.in = in_v;
    out.push_back(q);
  }
  return out;
}

std::unique_ptr<IdRun> runId(const py::object& model, const py::object& motion, const py::object& lowpass,
                             const py::object& reserves, const py::object& external_loads, const py::object& start,
                             const py::object& end, const std::string& criterion, double exponent, bool passive,
                             bool static_optimization, const py::object& joints, const std::string& reactions_on,
                             const std::string& reactions_in, const py::object& in_degrees,
                             const py::object& opensim_cylinders) {
  const auto wall0 = std::chrono::steady_clock::now();
  IdSetup a;
  a.criterion = oneOf(criterion, {"physiological", "nonphysiological"}, "criterion");
  if (!(exponent >= 1)) throw ArgumentError("exponent: expected p >= 1, got " + std::to_string(exponent));
  a.opt.start_time = optionalDouble(start, "start");
  a.opt.end_time = optionalDouble(end, "end");
  a.opt.physiological = a.criterion == "physiological";
  a.opt.passive = passive;
  a.opt.exponent = exponent;
  a.opt.run_static_optimization = static_optimization;
  a.opt.reactions = reactionRequests(joints, reactions_on, reactions_in);
  a.model = modelArg(model);
  a.opt.opensim_cylinders = opensim_cylinders.is_none() ? a.model.opensim_cylinders.value_or(false)
                                                        : opensim_cylinders.cast<bool>();
  const std::optional<std::string> reserves_file = optionalPathArg(reserves, "reserves");
  const std::optional<std::string> loads_file = optionalPathArg(external_loads, "external_loads");
  a.motion = motionArg(motion, in_degrees);
  if (a.motion.m.notice) a.notices.push_back(*a.motion.m.notice);
  a.opt.lowpass_hz = lowpassArg(lowpass, a.motion.m.table, a.notices, a.motion.label);

  auto run = std::make_unique<IdRun>();
  {
    py::gil_scoped_release nogil;
    if (reserves_file) {  // CoordinateActuators -> reserves; Point/TorqueActuators join the model's
      models::ActuatorFile af = models::readActuatorFile(*reserves_file, a.model.model);
      a.opt.reserves = std::move(af.coordinate);
      a.model.model.body_actuators.insert(a.model.model.body_actuators.end(), af.body.begin(), af.body.end());
    }
    if (loads_file) {
      a.external_loads_file = *loads_file;
      a.opt.external_loads = models::readExternalLoads(*loads_file);
      models::checkExternalLoads(*a.opt.external_loads, a.model.model);
    }
    std::lock_guard<std::mutex> lock(pipelineMutex());
    run->r = engine::runPipeline(a.model.model, a.motion.m.table, a.motion.m.in_degrees, a.opt);
  }
  run->summary = summaryJson(a, run->r);
  run->summary["timing_s"]["wall"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  run->notices = a.notices;
  return run;
}

// sinew.kinematics: q, qdot, qddot at the frames `sinew id` analyses.
py::tuple kinematics(PyModel& m, const py::object& motion, const py::object& lowpass, const py::object& start,
                     const py::object& end, const py::object& in_degrees) {
  std::vector<std::string> notes;
  MotionArg mo = motionArg(motion, in_degrees);
  const std::optional<double> lp = lowpassArg(lowpass, mo.m.table, notes, mo.label);
  const std::optional<double> t0 = optionalDouble(start, "start"), t1 = optionalDouble(end, "end");
  std::vector<double> times;
  std::vector<Eigen::VectorXd> q, qd, qdd;
  {
    py::gil_scoped_release nogil;
    EnginePool::Lease e = m.pool().acquire();  // the preprocessing of sinew id (engine::motionTrajectories)
    const engine::CoordinateTrajectories kin = engine::motionTrajectories(*e, mo.m.table, mo.m.in_degrees, lp);
    if (t0 || t1) {  // as pipeline.cpp frameTimes()
      const double a = t0.value_or(kin.startTime()), b = t1.value_or(kin.endTime());
      constexpr double kSlack = 1e-9;  // [s] tolerance on printed time stamps
      if (a > b || a < kin.startTime() - kSlack || b > kin.endTime() + kSlack) {
        std::ostringstream os;
        os << mo.label << ": requested time range [" << a << ", " << b << "] s lies outside the motion's ["
           << kin.startTime() << ", " << kin.endTime() << "] s or is empty";
        throw engine::InputError(os.str());
      }
      times = kin.sampleTimes(a, b);
    } else {
      times = kin.sampleTimes();
    }
    const int nc = kin.size();
    q.assign(times.size(), Eigen::VectorXd(nc));
    qd = qdd = q;
    for (size_t k = 0; k < times.size(); ++k) kin.eval(times[k], q[k], qd[k], qdd[k]);
  }
  const long nf = static_cast<long>(times.size()), nc = static_cast<long>(m.coordinates().size());
  auto pack = [&](const std::vector<Eigen::VectorXd>& v) {
    py::array_t<double> a = newArray({nf, nc});
    for (long k = 0; k < nf; ++k) Eigen::Map<Eigen::VectorXd>(a.mutable_data() + k * nc, nc) = v[size_t(k)];
    return a;
  };
  return py::make_tuple(toArray(times), pack(q), pack(qd), pack(qdd), notes);
}

}  // namespace

void bindId(py::module_& m) {
  py::class_<IdRun>(m, "_IdRun", "Result of the id pipeline (internal: see sinew.IdResult).")
      .def("tables", &IdRun::tables)
      .def("summary", [](const IdRun& r) { return jsonToPython(r.summary); })
      .def_readonly("notices", &IdRun::notices)
      .def("write",
           [](const IdRun& r, const py::object& dir, const std::string& format) {
             const std::string d = pathArg(dir, "write(directory)");
             const bool csv = oneOf(format, {"sto", "csv"}, "format") == "csv";
             py::gil_scoped_release nogil;
             return r.write(d, csv);
           },
           py::arg("directory"), py::arg("format") = "sto");
  m.def("_run_id", &runId, py::arg("model"), py::arg("motion"), py::arg("lowpass"), py::arg("reserves"),
        py::arg("external_loads"), py::arg("start"), py::arg("end"), py::arg("criterion"), py::arg("exponent"),
        py::arg("passive"), py::arg("static_optimization"), py::arg("joints"), py::arg("reactions_on"),
        py::arg("reactions_in"), py::arg("in_degrees"), py::arg("opensim_cylinders"),
        "The `sinew id` pipeline (internal: see sinew.id).");
  m.def("_kinematics", &kinematics, py::arg("model"), py::arg("motion"), py::arg("lowpass"), py::arg("start"),
        py::arg("end"), py::arg("in_degrees"), "Kinematics of a motion (internal: see sinew.kinematics).");
}

}  // namespace sinew::python
