# sinew_calibration: muscle-path calibration from moment arms (Chen et al. 2025,
# smoothed obstacle-set method, Ceres least squares). Eigen + Ceres + models; no Simbody.
# tool/ (sinew_calibration_tool) is the command's driver, checked on the engine.
file(GLOB SINEW_CALIBRATION_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(sinew_calibration ${SINEW_CALIBRATION_SOURCES})
target_include_directories(sinew_calibration PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(sinew_calibration PUBLIC sinew_core sinew_models sinew_wrapping Ceres::ceres Eigen3::Eigen
  pugixml::pugixml nlohmann_json::nlohmann_json Threads::Threads)
# GCC at -O3 leaves much of the Jet arithmetic (Eigen fixed-size vector ops)
# out of line in the hot Jacobian pass; raised limits inline it (measured on a
# TRIlong multi-start: 12.0 -> 3.1 s CPU, identical results). Release builds only,
# and only the one file, to keep compile times.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/src/jet_pass_small.cpp PROPERTIES COMPILE_OPTIONS
    "$<$<CONFIG:Release>:--param=max-inline-insns-single=10000;--param=max-inline-insns-auto=2000;--param=large-function-growth=10000;--param=inline-unit-growth=10000;--param=early-inlining-insns=200>")
endif()
add_subdirectory(tool)
