# sinew_forward: forward simulation. Force-driven wrapping scenes (point masses,
# prescribed bodies, elastic cables over NGV surfaces) and muscle-driven
# simulation of .osim models; the JSON scene formats of `sinew wrap` and
# `sinew simulate` (one SceneError). Builds on sinew_engine (Simbody).
file(GLOB SINEW_FORWARD_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(sinew_forward ${SINEW_FORWARD_SOURCES})
target_include_directories(sinew_forward PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(sinew_forward PUBLIC sinew_engine nlohmann_json::nlohmann_json pugixml::pugixml)
