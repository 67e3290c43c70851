// sinew.Model (py_model.hpp): names, muscle lengths, lengthening speeds, moment
// arms and inverse dynamics for many frames in one call, numpy in and out.
#include "py_model.hpp"

#include "py_common.hpp"

#include <sinew/models/model.hpp>

#include <utility>

namespace sinew::python {

engine::EngineOptions engineOptionsFor(bool opensim_cylinders) {
  engine::EngineOptions eo;  // as engine/src/pipeline.cpp engineOptions()
  eo.one_sided_cylinders = eo.finite_cylinders = opensim_cylinders;
  return eo;
}

// ---------------------------------------------------------------------------
// Engine pool
// ---------------------------------------------------------------------------

EnginePool::Lease::~Lease() {
  if (!e_) return;
  std::lock_guard<std::mutex> lock(pool_->mutex_);
  pool_->free_.push_back(std::move(e_));
}

EnginePool::Lease EnginePool::acquire() {
  std::unique_ptr<engine::Engine> e;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (!free_.empty()) {
      e = std::move(free_.back());
      free_.pop_back();
    } else {
      ++built_;
    }
  }
  if (!e) e = std::make_unique<engine::Engine>(model_, options_);
  // The state a new Engine starts in: paths solved cold at the default pose, so the
  // first frame of every call is warm-started from there, as in runPipeline.
  e->resetWarmStarts();
  const int nc = e->numCoordinates();
  Eigen::VectorXd q0(nc), u0 = Eigen::VectorXd::Zero(nc);
  for (int j = 0; j < nc; ++j) q0[j] = e->assembly().coordinates()[static_cast<size_t>(j)].default_value;
  e->setFrame(0.0, q0, u0);
  return Lease(*this, std::move(e));
}

int EnginePool::built() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return built_;
}

// ---------------------------------------------------------------------------
// Model
// ---------------------------------------------------------------------------

PyModel::PyModel(std::string path, bool opensim_cylinders)
    : path_(std::move(path)), opensim_cylinders_(opensim_cylinders), model_(models::readOsim(path_)) {
  pool_ = std::make_unique<EnginePool>(model_, engineOptionsFor(opensim_cylinders));
  auto lease = pool_->acquire();  // the first workspace: names, defaults, warnings
  coordinates_ = lease->coordinateNames();
  muscles_ = lease->muscleNames();
  for (const auto& c : lease->assembly().coordinates()) {
    rotational_.push_back(c.rotational);
    default_q_.push_back(c.default_value);
    range_min_.push_back(c.range_min);
    range_max_.push_back(c.range_max);
  }
  for (const auto& b : model_.bodies) bodies_.push_back(b.name);
  warnings_ = model_.warnings;
  warnings_.insert(warnings_.end(), lease->warnings().begin(), lease->warnings().end());
}

namespace {

constexpr const char* kQUnit = "rad or m";
constexpr const char* kQdotUnit = "rad/s or m/s";
constexpr const char* kQddotUnit = "rad/s^2 or m/s^2";

// Shape of a per-frame result: (frames, dims...) or (dims...) for a single frame.
std::vector<long> resultShape(const FrameArray& f, std::vector<long> dims) {
  if (!f.single) dims.insert(dims.begin(), f.rows);
  return dims;
}

Eigen::Map<const Eigen::VectorXd> rowOf(const FrameArray& f, long k) {
  return Eigen::Map<const Eigen::VectorXd>(f.row(k), f.cols);
}

// A second frame array must have the frames of the first.
void checkSameFrames(const FrameArray& a, const FrameArray& b, const std::string& what) {
  if (a.rows != b.rows || a.single != b.single)
    throw ArgumentError(what + ": expected " + std::to_string(a.rows) + " frame(s) like q" +
                        (a.single ? " (one frame, 1-D)" : "") + ", got " + std::to_string(b.rows) +
                        (b.single ? " (1-D)" : ""));
}

py::array_t<double> muscleLengths(PyModel& m, const py::object& q_obj) {
  const FrameArray q = readFrames(q_obj, "q", m.coordinates(), &m.defaultQ(), kQUnit);
  const long nm = static_cast<long>(m.muscles().size()), nc = q.cols;
  py::array_t<double> out = newArray(resultShape(q, {nm}));
  double* o = out.mutable_data();
  {
    py::gil_scoped_release nogil;
    auto e = m.pool().acquire();
    const Eigen::VectorXd u = Eigen::VectorXd::Zero(nc);
    for (long k = 0; k < q.rows; ++k) {
      e->setFrame(0.0, rowOf(q, k), u, /*with_kinematics=*/false);
      Eigen::Map<Eigen::VectorXd>(o + k * nm, nm) = e->muscleLengths();
    }
  }
  return out;
}

py::array_t<double> lengtheningSpeeds(PyModel& m, const py::object& q_obj, const py::object& qd_obj) {
  const FrameArray q = readFrames(q_obj, "q", m.coordinates(), &m.defaultQ(), kQUnit);
  const std::vector<double> zeros(m.coordinates().size(), 0.0);
  const FrameArray qd = readFrames(qd_obj, "qdot", m.coordinates(), &zeros, kQdotUnit);
  checkSameFrames(q, qd, "qdot");
  const long nm = static_cast<long>(m.muscles().size());
  py::array_t<double> out = newArray(resultShape(q, {nm}));
  double* o = out.mutable_data();
  {
    py::gil_scoped_release nogil;
    auto e = m.pool().acquire();
    for (long k = 0; k < q.rows; ++k) {
      e->setFrame(0.0, rowOf(q, k), rowOf(qd, k));
      Eigen::Map<Eigen::VectorXd>(o + k * nm, nm) = e->muscleLengtheningSpeeds();
    }
  }
  return out;
}

py::array_t<double> momentArms(PyModel& m, const py::object& q_obj) {
  const FrameArray q = readFrames(q_obj, "q", m.coordinates(), &m.defaultQ(), kQUnit);
  const long nm = static_cast<long>(m.muscles().size()), nc = q.cols;
  py::array_t<double> out = newArray(resultShape(q, {nc, nm}));
  double* o = out.mutable_data();
  {
    py::gil_scoped_release nogil;
    auto e = m.pool().acquire();
    const Eigen::VectorXd u = Eigen::VectorXd::Zero(nc);
    using RowMajor = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
    for (long k = 0; k < q.rows; ++k) {
      e->setFrame(0.0, rowOf(q, k), u);
      Eigen::Map<RowMajor>(o + k * nc * nm, nc, nm) = e->momentArms();
    }
  }
  return out;
}

py::array_t<double> inverseDynamics(PyModel& m, const py::object& q_obj, const py::object& qd_obj,
                                    const py::object& qdd_obj) {
  const FrameArray q = readFrames(q_obj, "q", m.coordinates(), &m.defaultQ(), kQUnit);
  const std::vector<double> zeros(m.coordinates().size(), 0.0);
  const FrameArray qd = readFrames(qd_obj, "qdot", m.coordinates(), &zeros, kQdotUnit);
  const FrameArray qdd = readFrames(qdd_obj, "qddot", m.coordinates(), &zeros, kQddotUnit);
  checkSameFrames(q, qd, "qdot");
  checkSameFrames(q, qdd, "qddot");
  const long nc = q.cols;
  py::array_t<double> out = newArray(resultShape(q, {nc}));
  double* o = out.mutable_data();
  {
    py::gil_scoped_release nogil;
    auto e = m.pool().acquire();
    Eigen::VectorXd tau(nc);
    for (long k = 0; k < q.rows; ++k) {
      e->setFrame(0.0, rowOf(q, k), rowOf(qd, k), /*with_kinematics=*/false);
      e->calcInverseDynamics(rowOf(qdd, k), tau);
      Eigen::Map<Eigen::VectorXd>(o + k * nc, nc) = tau;
    }
  }
  return out;
}

py::array_t<double> vectorArray(const std::vector<double>& v) { return toArray(v); }

}  // namespace

void bindModel(py::module_& m) {
  py::class_<PyModel>(m, "Model", R"doc(An OpenSim model (.osim) ready for per-frame evaluation.

Model(path, *, opensim_cylinders=False)

path               the .osim file (OpenSim format 10901 ... 40500).
opensim_cylinders  WrapCylinder as OpenSim: one-sided by its quadrant, finite by
                   its length (as `sinew id --opensim-cylinders`); default: the
                   quadrant is a start hint and cylinders are infinite.

Generalized coordinates q are given per frame in `coordinates` order, radians
for rotational and metres for translational coordinates, as a float64 array of
shape (frames, n_coordinates), or (n_coordinates,) for one frame (results then
have no frames axis), or a dict {coordinate name: 1-D array (frames,)} in which
missing coordinates take their default value (`default_q`). Wrong shapes or
dtypes, NaN or infinite values and unknown coordinate names raise sinew.Error.

Each call solves the muscle paths frame after frame (NGV wrapping, each frame
warm-started from the one before, the first from the default pose, as `sinew
id` does), so frames along a motion are cheapest in time order. Calls release
the GIL; one Model may be used from several threads at once (each call takes
its own workspace) and a call's result depends only on its arguments.

Raises sinew.Error naming the file and XML element for a model that cannot be
read or assembled.)doc")
      .def(py::init([](const py::object& path, bool opensim_cylinders) {
             const std::string p = pathArg(path, "Model(path)");
             py::gil_scoped_release nogil;
             return std::make_unique<PyModel>(p, opensim_cylinders);
           }),
           py::arg("path"), py::kw_only(), py::arg("opensim_cylinders") = false)
      .def_property_readonly("path", &PyModel::path, "The .osim file the model was read from (str).")
      .def_property_readonly("name", [](const PyModel& p) { return p.model().name; }, "Model name (str).")
      .def_property_readonly("coordinates", &PyModel::coordinates,
                             "Generalized coordinate names (list of str), in multibody-tree order: the column "
                             "order of q, qdot, qddot and of inverse_dynamics, the rows of moment_arms.")
      .def_property_readonly("muscles", &PyModel::muscles,
                             "Muscle names (list of str): the column order of muscle_lengths and moment_arms.")
      .def_property_readonly("bodies", &PyModel::bodies, "Body names (list of str), ground excluded.")
      .def_property_readonly("rotational", &PyModel::rotational,
                             "Per coordinate: True if rotational [rad], False if translational [m] (list of bool).")
      .def_property_readonly("default_q", [](const PyModel& p) { return vectorArray(p.defaultQ()); },
                             "Default coordinate values [rad or m], shape (n_coordinates,).")
      .def_property_readonly(
          "coordinate_ranges",
          [](const PyModel& p) {
            const long n = static_cast<long>(p.coordinates().size());
            py::array_t<double> a = newArray({n, 2});
            for (long j = 0; j < n; ++j) {
              a.mutable_at(j, 0) = p.rangeMin()[static_cast<size_t>(j)];
              a.mutable_at(j, 1) = p.rangeMax()[static_cast<size_t>(j)];
            }
            return a;
          },
          "Coordinate ranges [rad or m] from the model, shape (n_coordinates, 2): min, max (±1e300 if unbounded).")
      .def_property_readonly("warnings", &PyModel::warnings,
                             "What the reader or the wrapping set-up ignored or defaulted (list of str).")
      .def("muscle_lengths", &muscleLengths, py::arg("q"),
           R"doc(Musculotendon path lengths L [m], shape (frames, n_muscles).

q: (frames, n_coordinates) float64 [rad or m], `coordinates` order (or see Model).
The same values as `sinew id`'s MuscleAnalysis_Length table for the same q.)doc")
      .def("muscle_lengthening_speeds", &lengtheningSpeeds, py::arg("q"), py::arg("qdot"),
           R"doc(Musculotendon lengthening speeds dL/dt [m/s], shape (frames, n_muscles).

q: (frames, n_coordinates) [rad or m]; qdot: same shape [rad/s or m/s].)doc")
      .def("moment_arms", &momentArms, py::arg("q"),
           R"doc(Moment arms R = -dL/dq, shape (frames, n_coordinates, n_muscles).

R[k, j, i] is muscle i's moment arm about coordinate j at frame k [m] (for a
translational coordinate: dimensionless). Exact (Scholz 2015 Eq. (81) with unit
speeds), not finite differences. Generalized muscle forces: tau = R[k] @ T.
q: (frames, n_coordinates) float64 [rad or m], `coordinates` order.)doc")
      .def("inverse_dynamics", &inverseDynamics, py::arg("q"), py::arg("qdot"), py::arg("qddot"),
           R"doc(Inverse dynamics tau = M(q) qddot + C(q, qdot) - g(q), shape (frames, n_coordinates).

Generalized forces [N m for rotational, N for translational coordinates] with
gravity and without muscles or external loads (use sinew.id for ground
reactions). q [rad or m], qdot [rad/s or m/s], qddot [rad/s^2 or m/s^2]: each
(frames, n_coordinates) float64 in `coordinates` order.)doc")
      .def("_workspaces_built", [](PyModel& p) { return p.pool().built(); },
           "Number of engine workspaces built so far (one per concurrent call; internal).")
      .def("__repr__", [](const PyModel& p) {
        return "<sinew.Model '" + p.model().name + "' from '" + p.path() + "': " +
               std::to_string(p.coordinates().size()) + " coordinates, " + std::to_string(p.muscles().size()) +
               " muscles, " + std::to_string(p.bodies().size()) + " bodies>";
      });
}

}  // namespace sinew::python
