# sinew_tools: OpenSim tool setup files (InverseDynamicsTool, AnalyzeTool,
# ForwardTool) read and run with the engine: `sinew run-tool SETUP.xml`.
file(GLOB SINEW_TOOLS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(sinew_tools ${SINEW_TOOLS_SOURCES})
target_include_directories(sinew_tools PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(sinew_tools PUBLIC sinew_forward sinew_engine pugixml::pugixml)
