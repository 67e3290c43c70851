# python/: the `sinew` Python package (issue 22). One target, sinew_python, builds
# the pybind11 extension sinew/_sinew*.so into ${CMAKE_BINARY_DIR}/python/sinew/
# next to the pure-Python sinew/__init__.py (copied from python/sinew/), so
#   PYTHONPATH=build/python /usr/bin/python3 -c "import sinew"
# works from any directory; `cmake --install build` installs the package into the
# system Python's dist-packages. Debian's /usr/bin/python3 is the default
# interpreter (it is the one that sees python3-numpy; a pyenv `python3` on PATH
# does not).
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "Python interpreter the sinew package is built for")
endif()
# Python first: pybind11 then uses this interpreter (FindPython mode), not the first one on PATH.
find_package(Python3 QUIET COMPONENTS Interpreter Development.Module)
if(Python3_FOUND)
  find_package(pybind11 CONFIG QUIET)
endif()
# Not under SINEW_SANITIZE: an ASan-instrumented extension cannot be loaded into
# the uninstrumented system interpreter (the ASan runtime must come first).
if(Python3_FOUND AND pybind11_FOUND AND NOT SINEW_SANITIZE)
  set(_sinew_py_default ON)
else()
  set(_sinew_py_default OFF)
endif()
option(SINEW_BUILD_PYTHON "Build the sinew Python package (pybind11)" ${_sinew_py_default})
if(NOT SINEW_BUILD_PYTHON)
  return()
endif()
find_package(Python3 REQUIRED COMPONENTS Interpreter Development.Module)
find_package(pybind11 CONFIG REQUIRED)

set(SINEW_PY_PKG_DIR ${CMAKE_BINARY_DIR}/python/sinew)
file(GLOB SINEW_PY_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
# NO_EXTRAS: no LTO (the static libraries are not LTO objects; it only slows the link).
pybind11_add_module(sinew_python MODULE NO_EXTRAS ${SINEW_PY_SOURCES})
set_target_properties(sinew_python PROPERTIES
  OUTPUT_NAME _sinew
  LIBRARY_OUTPUT_DIRECTORY ${SINEW_PY_PKG_DIR})
target_include_directories(sinew_python PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_compile_definitions(sinew_python PRIVATE SINEW_PY_SOURCE_DATA_DIR="${PROJECT_SOURCE_DIR}/data"
  SINEW_PY_VERSION="${PROJECT_VERSION}")
# The libraries are static: compile them position independent for the extension.
set_target_properties(sinew_tools sinew_batch sinew_batch_records sinew_report sinew_forward sinew_engine sinew_models
  sinew_muscles sinew_wrapping PROPERTIES POSITION_INDEPENDENT_CODE ON)
# SUNDIALS / Ipopt before Simbody (top-level CMakeLists) come through sinew_engine.
target_link_libraries(sinew_python PRIVATE sinew_tools sinew_batch sinew_forward sinew_engine nlohmann_json::nlohmann_json
  Threads::Threads)

# The pure-Python part, copied next to the extension at build time.
file(GLOB SINEW_PY_FILES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/sinew/*.py)
foreach(f ${SINEW_PY_FILES})
  get_filename_component(n ${f} NAME)
  add_custom_command(OUTPUT ${SINEW_PY_PKG_DIR}/${n}
    COMMAND ${CMAKE_COMMAND} -E copy_if_different ${f} ${SINEW_PY_PKG_DIR}/${n}
    DEPENDS ${f} COMMENT "sinew python: ${n}")
  list(APPEND SINEW_PY_COPIED ${SINEW_PY_PKG_DIR}/${n})
endforeach()
add_custom_target(sinew_python_files ALL DEPENDS ${SINEW_PY_COPIED})
add_dependencies(sinew_python sinew_python_files)

# Install into the interpreter's platform site directory (Debian: /usr/lib/python3/dist-packages
# for /usr/bin/python3 with the default /usr prefix; else <prefix>/lib/python3.X/site-packages).
if(NOT DEFINED SINEW_PYTHON_INSTALL_DIR)
  execute_process(COMMAND ${Python3_EXECUTABLE} -c
      "import sys, sysconfig; p = sys.argv[1]; import os
s = [d for d in sys.path if d.endswith('dist-packages') and d.startswith(os.path.join(p, 'lib', 'python3'))]
print(s[0] if s else sysconfig.get_path('platlib', vars={'platbase': p, 'base': p}))" ${CMAKE_INSTALL_PREFIX}
    OUTPUT_VARIABLE _sinew_site OUTPUT_STRIP_TRAILING_WHITESPACE)
  set(SINEW_PYTHON_INSTALL_DIR ${_sinew_site} CACHE PATH "where `cmake --install` puts the sinew package")
endif()
install(TARGETS sinew_python LIBRARY DESTINATION ${SINEW_PYTHON_INSTALL_DIR}/sinew COMPONENT python)
install(FILES ${SINEW_PY_FILES} DESTINATION ${SINEW_PYTHON_INSTALL_DIR}/sinew COMPONENT python)

if(SINEW_BUILD_TESTS)
  sinew_test_timeout(_py_timeout 600)
  # pytest suite (tests/python/), against the package in the build tree.
  add_test(NAME python_pytest
    COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${PROJECT_SOURCE_DIR}/tests/python)
  # The example: SO on the arm26 tutorial motion, plot vs OpenSim into a PNG.
  add_test(NAME python_example_arm26_static_optimization
    COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/examples/python/arm26_static_optimization.py
            --out ${CMAKE_BINARY_DIR}/python-example/arm26_so.png)
  set_tests_properties(python_pytest python_example_arm26_static_optimization PROPERTIES
    TIMEOUT ${_py_timeout} LABELS python
    ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/python;SINEW_DATA_DIR=${PROJECT_SOURCE_DIR}/data;SINEW_CLI=$<TARGET_FILE:sinew>;MPLBACKEND=Agg")
endif()

# Benchmark: m.moment_arms(q) for 1,000 frames vs the same loop in C++. The C++
# side is a Google Benchmark (ctest: smoke run); the Python script prints both.
if(SINEW_BUILD_BENCHMARKS)
  sinew_add_benchmark(NAME sinew_python_moment_arms_bench SOURCES bench/moment_arms_bench.cpp LIBS sinew_engine)
  set_target_properties(sinew_python_moment_arms_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/python)
  if(SINEW_BUILD_TESTS)
    add_test(NAME python_moment_arms_bench_smoke
      COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/bench/moment_arms_bench.py --reps 1
              --cpp $<TARGET_FILE:sinew_python_moment_arms_bench> --cpp-min-time 0.01)
    set_tests_properties(python_moment_arms_bench_smoke PROPERTIES TIMEOUT 300 LABELS "bench;python"
      ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/python;SINEW_DATA_DIR=${PROJECT_SOURCE_DIR}/data")
  endif()
endif()
