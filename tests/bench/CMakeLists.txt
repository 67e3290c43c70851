# Wrapping benchmarks: Google Benchmark targets (ctest runs them as smoke runs),
# the `sinew bench wrapping --quick --json` smoke test, and the tests of the
# benchmark's own exact oracle (planar belt / unrolled parallel cylinders).
# The scene builders and oracles are in bench/ (sinew_bench).
sinew_add_test(NAME bench_oracle_test SOURCES bench_oracle_test.cpp LIBS sinew_bench)
sinew_add_benchmark(NAME wrapping_bench SOURCES wrapping_bench.cpp LIBS sinew_bench)

# `sinew bench wrapping --quick --json` must exit 0 within seconds and print JSON
# with every documented key and sane figures (checked by bench_json_check).
add_executable(bench_json_check bench_json_check.cpp)
target_link_libraries(bench_json_check PRIVATE nlohmann_json::nlohmann_json)
add_test(NAME bench_wrapping_quick
  COMMAND bench_json_check $<TARGET_FILE:sinew> bench wrapping --quick --json
          --csv ${CMAKE_CURRENT_BINARY_DIR}/accuracy_6_1_quick.csv)
set_tests_properties(bench_wrapping_quick PROPERTIES TIMEOUT 120 LABELS bench)
