# sinew_calibration: muscle-path calibration from moment arms (Chen et al. 2025,
# smoothed obstacle-set method, Ceres least squares). Eigen + Ceres + models; no Simbody.
file(GLOB SINEW_CALIBRATION_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(sinew_calibration ${SINEW_CALIBRATION_SOURCES})
target_include_directories(sinew_calibration PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(sinew_calibration PUBLIC sinew_models sinew_wrapping Ceres::ceres Eigen3::Eigen
  pugixml::pugixml nlohmann_json::nlohmann_json Threads::Threads)
