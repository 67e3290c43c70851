// Shared helpers of the pybind11 extension sinew._sinew: argument checks that
// turn bad Python input (shape, dtype, NaN, unknown names) into sinew.Error
// with a message naming the argument and what was expected, and the numpy
// array conversions. Every function here runs with the GIL held.
#pragma once

#include <sinew/error.hpp>

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <nlohmann/json.hpp>

#include <mutex>
#include <optional>
#include <string>
#include <vector>

namespace sinew::python {

namespace py = pybind11;

/// Bad Python-side input (raised as sinew.Error like every sinew::Error).
class ArgumentError : public Error {
 public:
  using Error::Error;
};

/// Per-frame values read from a Python argument: `values` row-major (rows x cols),
/// `single` when the argument was one frame (1-D), so results drop the frames axis.
struct FrameArray {
  std::vector<double> values;
  long rows = 0, cols = 0;
  bool single = false;
  const double* row(long k) const { return values.data() + k * cols; }
};

/// Reads `obj` as frames x names.size() float64 values:
///  - a numpy array of dtype float64, shape (frames, n) or (n,) (any strides);
///  - a list / tuple of numbers (converted with numpy.asarray(dtype=float64));
///  - a dict {name: 1-D array of length frames}, names from `names`; names the
///    dict lacks take `defaults` (if given, else ArgumentError).
/// Every value must be finite. `what` names the argument ("q", "qdot", ...) and
/// `unit` the unit the message quotes. Throws ArgumentError.
FrameArray readFrames(const py::handle& obj, const std::string& what, const std::vector<std::string>& names,
                      const std::vector<double>* defaults, const std::string& unit);

/// A new C-contiguous float64 array of the given shape (uninitialised).
py::array_t<double> newArray(const std::vector<long>& shape);

/// 1-D float64 numpy array copy of v.
py::array_t<double> toArray(const std::vector<double>& v);

/// Python object (dict/list/number/str/None) <-> nlohmann::json, through the json module.
py::object jsonToPython(const nlohmann::json& j);
nlohmann::json pythonToJson(const py::handle& obj, const std::string& what);

/// A str or os.PathLike argument as a path string; ArgumentError naming `what` otherwise.
std::string pathArg(const py::handle& obj, const std::string& what);
/// As pathArg, None -> nullopt.
std::optional<std::string> optionalPathArg(const py::handle& obj, const std::string& what);

/// Held around every static optimization run in this process (sinew.id, an
/// in-process sinew.batch): Ipopt's MUMPS (Debian libmumps-seq) is not
/// thread-safe (batch/batch.hpp), so pipelines from several threads run one at a time.
std::mutex& pipelineMutex();

/// "'a', 'b', 'c'" for messages.
std::string quotedList(const std::vector<std::string>& names);

void bindModel(py::module_& m);
void bindId(py::module_& m);
void bindTools(py::module_& m);

}  // namespace sinew::python
