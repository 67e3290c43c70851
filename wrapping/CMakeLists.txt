# sinew_wrapping: NGV shortest paths (Scholz 2015). Eigen + SUNDIALS + std only; no Simbody, no files.
#   src/ngv/          path error, banded Jacobian, Newton, contacts, the solve loop
#   src/surfaces/     analytic sphere/cylinder, numeric surfaces, geodesic shooting
#   src/sensitivity/  path derivatives w.r.t. coordinates and parameters, muscle moment arms
file(GLOB SINEW_WRAPPING_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*/*.cpp)
add_library(sinew_wrapping ${SINEW_WRAPPING_SOURCES})
target_include_directories(sinew_wrapping PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(sinew_wrapping PUBLIC sinew_core Eigen3::Eigen sinew_sundials ${LAPACK_LIBRARIES})
