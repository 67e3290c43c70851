# sinew_wrapping: NGV shortest paths (Scholz 2015). Eigen + SUNDIALS + std only; no Simbody.
file(GLOB SINEW_WRAPPING_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(sinew_wrapping ${SINEW_WRAPPING_SOURCES})
target_include_directories(sinew_wrapping PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(sinew_wrapping PUBLIC Eigen3::Eigen sinew_sundials ${LAPACK_LIBRARIES})
