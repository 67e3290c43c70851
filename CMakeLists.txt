cmake_minimum_required(VERSION 3.25)
project(sinew VERSION 0.1.0 LANGUAGES C CXX)

# Simbody 3.7's headers do not compile as C++20 (ambiguous operator== on SimTK
# index types under rewritten comparisons): the project is C++17 throughout.
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(SINEW_WERROR "Treat compiler warnings as errors" OFF)
option(SINEW_SANITIZE "Build with AddressSanitizer + UndefinedBehaviorSanitizer" OFF)
option(SINEW_BUILD_TESTS "Build tests" ON)
option(SINEW_BUILD_BENCHMARKS "Build Google Benchmark targets" ON)
option(SINEW_FUZZ "Build only the parser libraries + libFuzzer targets (clang; fuzz/)" OFF)

add_compile_options(-Wall -Wextra)
if(SINEW_WERROR)
  add_compile_options(-Werror)
endif()
if(SINEW_SANITIZE)
  # GCC 12 reports false maybe-uninitialized warnings inside libstdc++ (std::regex's
  # std::function) under -fsanitize; they are not ours.
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer)
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    add_compile_options(-Wno-maybe-uninitialized)
  endif()
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Threads REQUIRED)
find_package(PkgConfig REQUIRED)
find_package(pugixml REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 CONFIG QUIET)
find_package(Simbody REQUIRED)
pkg_check_modules(IPOPT REQUIRED IMPORTED_TARGET ipopt)
find_package(LAPACK REQUIRED)
# Ceres Solver (Debian libceres-dev 2.1): muscle-path calibration least squares.
find_package(Ceres REQUIRED)

# SUNDIALS (CVODE) from Debian: plain library files.
find_library(SUNDIALS_CVODE_LIB sundials_cvode REQUIRED)
find_library(SUNDIALS_NVECSERIAL_LIB sundials_nvecserial REQUIRED)
add_library(sinew_sundials INTERFACE)
target_link_libraries(sinew_sundials INTERFACE ${SUNDIALS_CVODE_LIB} ${SUNDIALS_NVECSERIAL_LIB})
# ARKODE (Butcher tables + ERKStep) for numeric geodesic shooting (wrapping/src/geodesic_shooting_*).
find_library(SUNDIALS_ARKODE_LIB sundials_arkode REQUIRED)
target_link_libraries(sinew_sundials INTERFACE ${SUNDIALS_ARKODE_LIB})

# Simbody imported target. libSimTKmath exports old copies of SUNDIALS' N_V*
# functions and Ipopt symbols: every target that also uses SUNDIALS or Ipopt
# must list those *before* sinew_simbody on its link line (see
# tests/link/link_order_test.cpp, which runs a CVODE and an Ipopt solve).
add_library(sinew_simbody INTERFACE)
target_include_directories(sinew_simbody INTERFACE ${Simbody_INCLUDE_DIR})
target_link_libraries(sinew_simbody INTERFACE ${Simbody_LIBRARIES})

# `mpirun -np K sinew batch` (OpenMPI): on when MPI is found.
find_package(MPI QUIET COMPONENTS CXX)
option(SINEW_WITH_MPI "sinew batch across MPI ranks (mpirun -np K)" ${MPI_CXX_FOUND})
if(SINEW_WITH_MPI)
  find_package(MPI REQUIRED COMPONENTS CXX)
endif()

include(cmake/SinewHelpers.cmake)
if(SINEW_FUZZ)  # fuzz/CMakeLists.txt: libFuzzer build, nothing else
  add_subdirectory(fuzz)
  return()
endif()

if(SINEW_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
endif()
if(SINEW_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
endif()

# Modules, lowest first (docs/architecture.md draws the map).
add_subdirectory(core)         # sinew::Error, dataPath (header-only)
add_subdirectory(wrapping)     # NGV paths                     no Simbody
add_subdirectory(muscles)      # Hill muscles                  no Simbody
add_subdirectory(models)       # .osim/.sto files, atomic I/O  no Simbody
add_subdirectory(engine)       # Simbody: assembly, ID, SO, JR, the id pipeline
add_subdirectory(forward)      # forward simulation, scene JSON
add_subdirectory(batch)        # batch records (no Simbody) + runner
add_subdirectory(report)       # HTML pages and SVG charts     no Simbody
add_subdirectory(calibration)  # calibration core (no Simbody) + tool/
add_subdirectory(bench)        # `sinew bench` suites
add_subdirectory(tools)        # OpenSim setup files: `sinew run-tool`
add_subdirectory(viewer)       # `sinew view`: result folders as three.js pages
add_subdirectory(apps)         # the `sinew` command line
add_subdirectory(python)       # the `sinew` Python package (pybind11; option SINEW_BUILD_PYTHON)
if(SINEW_BUILD_TESTS)
  add_subdirectory(tests)
endif()
