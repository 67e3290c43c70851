// Argument checks and conversions of the sinew Python extension (py_common.hpp).
#include "py_common.hpp"

#include <cmath>
#include <cstring>
#include <sstream>

namespace sinew::python {

namespace {

// "float64" / "int64" / "object" ... for messages.
std::string dtypeName(const py::array& a) { return py::str(a.dtype()).cast<std::string>(); }

std::string shapeText(const py::array& a) {
  std::ostringstream os;
  os << "(";
  for (py::ssize_t d = 0; d < a.ndim(); ++d) os << (d ? ", " : "") << a.shape(d);
  os << (a.ndim() == 1 ? ",)" : ")");
  return os.str();
}

// obj as a numpy array: arrays as they are, sequences through numpy.asarray(dtype=float64).
py::array asArray(const py::handle& obj, const std::string& what) {
  if (py::isinstance<py::array>(obj)) return py::reinterpret_borrow<py::array>(obj);
  if (py::isinstance<py::str>(obj) || py::isinstance<py::bytes>(obj) || obj.is_none())
    throw ArgumentError(what + ": expected a float64 numpy array, got " +
                        py::str(py::type::of(obj)).cast<std::string>());
  try {
    return py::module_::import("numpy").attr("asarray")(obj, py::arg("dtype") = "float64").cast<py::array>();
  } catch (const py::error_already_set& e) {
    throw ArgumentError(what + ": expected a float64 numpy array (or a sequence of numbers), got " +
                        py::str(py::type::of(obj)).cast<std::string>() + " (" + e.what() + ")");
  }
}

// Checks dtype float64 and returns a C-contiguous view or copy.
py::array_t<double, py::array::c_style> float64Array(const py::handle& obj, const std::string& what) {
  py::array a = asArray(obj, what);
  if (!py::isinstance<py::array_t<double>>(a))
    throw ArgumentError(what + ": expected dtype float64, got " + dtypeName(a) +
                        " (convert with numpy.asarray(x, dtype=float64))");
  return py::array_t<double, py::array::c_style>::ensure(a);
}

void checkFinite(const FrameArray& f, const std::string& what, const std::vector<std::string>& names,
                 const std::string& unit) {
  for (long k = 0; k < f.rows; ++k)
    for (long j = 0; j < f.cols; ++j) {
      const double v = f.values[static_cast<size_t>(k * f.cols + j)];
      if (std::isfinite(v)) continue;
      std::ostringstream os;
      os << what << ": " << (std::isnan(v) ? "NaN" : "infinite value") << " at frame " << k << ", coordinate '"
         << names[static_cast<size_t>(j)] << "' (column " << j << "); expected finite values [" << unit << "]";
      throw ArgumentError(os.str());
    }
}

FrameArray fromDict(const py::dict& d, const std::string& what, const std::vector<std::string>& names,
                    const std::vector<double>* defaults) {
  const long n = static_cast<long>(names.size());
  std::vector<py::array_t<double, py::array::c_style>> cols(names.size());
  std::vector<bool> given(names.size(), false);
  long rows = -1;
  for (const auto& item : d) {
    if (!py::isinstance<py::str>(item.first))
      throw ArgumentError(what + ": dict keys must be coordinate names (str), got " +
                          py::str(py::type::of(item.first)).cast<std::string>());
    const std::string key = item.first.cast<std::string>();
    long j = -1;
    for (long c = 0; c < n; ++c)
      if (names[static_cast<size_t>(c)] == key) j = c;
    if (j < 0)
      throw ArgumentError(what + ": unknown coordinate '" + key + "'; expected one of " + quotedList(names));
    auto a = float64Array(item.second, what + "['" + key + "']");
    if (a.ndim() != 1)
      throw ArgumentError(what + "['" + key + "']: expected a 1-D array (frames,), got shape " + shapeText(a));
    if (rows >= 0 && a.shape(0) != rows)
      throw ArgumentError(what + "['" + key + "']: expected " + std::to_string(rows) +
                          " frames like the other columns, got " + std::to_string(a.shape(0)));
    rows = static_cast<long>(a.shape(0));
    cols[static_cast<size_t>(j)] = a;
    given[static_cast<size_t>(j)] = true;
  }
  if (rows < 0) throw ArgumentError(what + ": empty dict; expected {coordinate name: 1-D array}");
  FrameArray f;
  f.rows = rows;
  f.cols = n;
  f.values.resize(static_cast<size_t>(rows * n));
  for (long j = 0; j < n; ++j) {
    const auto sj = static_cast<size_t>(j);
    if (!given[sj] && !defaults)
      throw ArgumentError(what + ": missing coordinate '" + names[sj] + "' (a dict must name every coordinate)");
    for (long k = 0; k < rows; ++k)
      f.values[static_cast<size_t>(k * n + j)] = given[sj] ? cols[sj].at(k) : (*defaults)[sj];
  }
  return f;
}

}  // namespace

std::mutex& pipelineMutex() {
  static std::mutex m;
  return m;
}

std::string quotedList(const std::vector<std::string>& names) {
  std::string s;
  for (const auto& n : names) s += (s.empty() ? "'" : ", '") + n + "'";
  return s.empty() ? "(none)" : s;
}

FrameArray readFrames(const py::handle& obj, const std::string& what, const std::vector<std::string>& names,
                      const std::vector<double>* defaults, const std::string& unit) {
  FrameArray f;
  const long n = static_cast<long>(names.size());
  if (py::isinstance<py::dict>(obj)) {
    f = fromDict(py::reinterpret_borrow<py::dict>(obj), what, names, defaults);
  } else {
    auto a = float64Array(obj, what);
    const std::string expected = "expected shape (frames, " + std::to_string(n) + ") or (" + std::to_string(n) +
                                 ",) in the model's coordinate order";
    if (a.ndim() == 1 && a.shape(0) == n) {
      f.rows = 1;
      f.single = true;
    } else if (a.ndim() == 2 && a.shape(1) == n) {
      f.rows = static_cast<long>(a.shape(0));
    } else {
      throw ArgumentError(what + ": " + expected + ", got " + shapeText(a));
    }
    f.cols = n;
    f.values.resize(static_cast<size_t>(f.rows * n));
    if (!f.values.empty()) std::memcpy(f.values.data(), a.data(), f.values.size() * sizeof(double));
  }
  checkFinite(f, what, names, unit);
  return f;
}

py::array_t<double> newArray(const std::vector<long>& shape) {
  std::vector<py::ssize_t> s(shape.begin(), shape.end());
  return py::array_t<double>(s);
}

py::array_t<double> toArray(const std::vector<double>& v) {
  py::array_t<double> a(static_cast<py::ssize_t>(v.size()));
  if (!v.empty()) std::memcpy(a.mutable_data(), v.data(), v.size() * sizeof(double));
  return a;
}

py::object jsonToPython(const nlohmann::json& j) { return py::module_::import("json").attr("loads")(j.dump()); }

nlohmann::json pythonToJson(const py::handle& obj, const std::string& what) {
  std::string text;
  try {
    text = py::module_::import("json").attr("dumps")(obj).cast<std::string>();
  } catch (const py::error_already_set& e) {
    throw ArgumentError(what + ": expected a JSON-serialisable dict (" + std::string(e.what()) + ")");
  }
  return nlohmann::json::parse(text);
}

std::string pathArg(const py::handle& obj, const std::string& what) {
  if (py::isinstance<py::str>(obj)) return obj.cast<std::string>();
  if (py::hasattr(obj, "__fspath__")) {
    py::object p = py::module_::import("os").attr("fspath")(obj);
    if (py::isinstance<py::str>(p)) return p.cast<std::string>();
  }
  throw ArgumentError(what + ": expected a file path (str or os.PathLike), got " +
                      py::str(py::type::of(obj)).cast<std::string>());
}

std::optional<std::string> optionalPathArg(const py::handle& obj, const std::string& what) {
  if (obj.is_none()) return std::nullopt;
  return pathArg(obj, what);
}

}  // namespace sinew::python
