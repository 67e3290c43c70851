# sinew_report: self-contained HTML pages (inline CSS, static SVG charts, one
# small check script, no network) drawn from result folders: the batch report
# (summary.json + per-trial tables) and the calibration report (calibration.json
# + CSVs). Knows no Simbody: it reads files, it does not compute them.
file(GLOB SINEW_REPORT_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(sinew_report ${SINEW_REPORT_SOURCES})
target_include_directories(sinew_report PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(sinew_report PUBLIC sinew_batch_records sinew_models nlohmann_json::nlohmann_json)
