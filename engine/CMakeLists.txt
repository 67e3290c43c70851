# sinew_engine: Simbody assembly, NGV muscle force element, ID, SO (Ipopt), reactions.
# Link order matters: SUNDIALS and Ipopt before Simbody (see top-level CMakeLists).
file(GLOB SINEW_ENGINE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(sinew_engine ${SINEW_ENGINE_SOURCES})
target_include_directories(sinew_engine PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(sinew_engine PUBLIC sinew_wrapping sinew_muscles sinew_models
  sinew_sundials PkgConfig::IPOPT sinew_simbody Threads::Threads)
# Debian's Simbody 3.7 libraries are built WITHOUT NDEBUG, and some inline
# Simbody classes change layout with NDEBUG (SimTK CacheEntryInfo debug
# members): a Release TU that includes Simbody headers with -DNDEBUG crashes
# inside realizeTopology. Every TU that sees Simbody headers must therefore be
# compiled without NDEBUG; EIGEN_NO_DEBUG keeps Eigen's asserts off as in Release.
target_compile_options(sinew_engine PUBLIC -UNDEBUG)
target_compile_definitions(sinew_engine PUBLIC EIGEN_NO_DEBUG)
