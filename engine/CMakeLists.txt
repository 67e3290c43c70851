# sinew_engine: Simbody assembly, NGV muscle force element, ID, SO (Ipopt), reactions.
# Link order matters: SUNDIALS and Ipopt before Simbody (see top-level CMakeLists).
file(GLOB SINEW_ENGINE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(sinew_engine ${SINEW_ENGINE_SOURCES})
target_include_directories(sinew_engine PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(sinew_engine PUBLIC sinew_wrapping sinew_muscles sinew_models
  sinew_sundials PkgConfig::IPOPT sinew_simbody Threads::Threads)
