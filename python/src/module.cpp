// The extension module sinew._sinew (pybind11). The package's front door is the
// pure-Python sinew/__init__.py, which re-exports these and adds the result
// classes; docstrings here carry the units and shapes.
#include "py_common.hpp"

#include <cstdlib>
#include <filesystem>

#ifndef SINEW_PY_SOURCE_DATA_DIR
#define SINEW_PY_SOURCE_DATA_DIR ""
#endif

namespace {

// $SINEW_DATA_DIR/rel, ./data/rel, else the data/ of the source tree the package was built from.
std::string dataPath(const std::string& rel) {
  namespace fs = std::filesystem;
  if (const char* env = std::getenv("SINEW_DATA_DIR")) return (fs::path(env) / rel).string();
  if (fs::exists(fs::path("data") / rel)) return (fs::path("data") / rel).string();
  const fs::path built(SINEW_PY_SOURCE_DATA_DIR);
  if (!built.empty() && fs::exists(built / rel)) return (built / rel).string();
  return (fs::path("data") / rel).string();
}

}  // namespace

PYBIND11_MODULE(_sinew, m) {
  namespace py = pybind11;
  m.doc() = "Sinew's C++ engine (pybind11 extension); import the package `sinew`, not this module.";
  // Every sinew::Error (file, line, element in the message) -> sinew.Error (an Exception).
  py::register_exception<sinew::Error>(m, "Error", PyExc_Exception);
  sinew::python::bindModel(m);
  sinew::python::bindId(m);
  sinew::python::bindTools(m);
  m.def("data_path", &dataPath, py::arg("relative"),
        "Path (str) of a file of Sinew's bundled data: $SINEW_DATA_DIR/relative if set, else ./data/relative "
        "if it exists, else data/relative of the source tree the package was built from.");
  m.attr("__version__") = SINEW_PY_VERSION;
}
