# Wrapping benchmarks: Google Benchmark targets (ctest runs them as smoke runs),
# the `sinew bench wrapping --quick --json` smoke test, and the tests of the
# benchmark's own exact oracle (planar belt / unrolled parallel cylinders).
set(SINEW_BENCH_APP_DIR ${PROJECT_SOURCE_DIR}/apps)
set(SINEW_BENCH_SCENE_SOURCES
  ${SINEW_BENCH_APP_DIR}/bench_wrapping_scenes.cpp
  ${SINEW_BENCH_APP_DIR}/bench_wrapping_belt.cpp)

sinew_add_test(NAME bench_oracle_test
  SOURCES bench_oracle_test.cpp ${SINEW_BENCH_SCENE_SOURCES}
  LIBS Eigen3::Eigen)
target_include_directories(bench_oracle_test PRIVATE ${SINEW_BENCH_APP_DIR})

sinew_add_benchmark(NAME wrapping_bench
  SOURCES wrapping_bench.cpp ${SINEW_BENCH_SCENE_SOURCES} ${SINEW_BENCH_APP_DIR}/bench_wrapping_ngv.cpp
  LIBS sinew_wrapping)
if(TARGET wrapping_bench)
  target_include_directories(wrapping_bench PRIVATE ${SINEW_BENCH_APP_DIR})
endif()

# `sinew bench wrapping --quick --json` must exit 0 within seconds and print JSON
# with every documented key and sane figures (checked by bench_json_check).
add_executable(bench_json_check bench_json_check.cpp)
target_link_libraries(bench_json_check PRIVATE nlohmann_json::nlohmann_json)
add_test(NAME bench_wrapping_quick
  COMMAND bench_json_check $<TARGET_FILE:sinew> bench wrapping --quick --json
          --csv ${CMAKE_CURRENT_BINARY_DIR}/accuracy_6_1_quick.csv)
set_tests_properties(bench_wrapping_quick PROPERTIES TIMEOUT 120 LABELS bench)
