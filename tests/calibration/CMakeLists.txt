sinew_add_test(NAME calibration_test
  SOURCES obstacle_set_test.cpp calibrate_test.cpp
  LIBS sinew_calibration sinew_engine)
target_include_directories(calibration_test PRIVATE ${PROJECT_SOURCE_DIR}/tests)

# `sinew bench calibrate --quick --json` (bench/src/bench_calibrate.cpp): exits 0 within
# seconds and prints JSON with every documented key.
add_executable(bench_calibrate_check bench_calibrate_check.cpp)
target_link_libraries(bench_calibrate_check PRIVATE nlohmann_json::nlohmann_json)
add_test(NAME bench_calibrate_quick COMMAND bench_calibrate_check $<TARGET_FILE:sinew> bench calibrate --quick --json)
set_tests_properties(bench_calibrate_quick PROPERTIES TIMEOUT 60 LABELS bench)
