# sinew_models: OpenSim .osim / .sto / .mot readers and writers into plain structs.
file(GLOB SINEW_MODELS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(sinew_models ${SINEW_MODELS_SOURCES})
target_include_directories(sinew_models PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(sinew_models PUBLIC sinew_core sinew_muscles pugixml::pugixml nlohmann_json::nlohmann_json)
