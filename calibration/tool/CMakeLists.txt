# sinew_calibration_tool: what `sinew calibrate` does, as library functions:
# target files and --make-targets (engine moment arms), calibration.json and the
# CSVs, the NGV-method driver and its .osim writer, the engine check of a
# written model. A separate target from sinew_calibration so that the
# Jet-heavy core keeps compiling without Simbody (and without its -UNDEBUG).
file(GLOB SINEW_CALIBRATION_TOOL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(sinew_calibration_tool ${SINEW_CALIBRATION_TOOL_SOURCES})
target_include_directories(sinew_calibration_tool PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(sinew_calibration_tool PUBLIC sinew_calibration sinew_report sinew_engine)
