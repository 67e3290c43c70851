# sinew_muscles: Hill-type muscle models (Thelen 2003 as in OpenSim). std only; no Simbody.
file(GLOB SINEW_MUSCLES_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(sinew_muscles ${SINEW_MUSCLES_SOURCES})
target_include_directories(sinew_muscles PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(sinew_muscles PUBLIC sinew_core)
