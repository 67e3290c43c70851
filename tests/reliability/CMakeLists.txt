# Reliability tests (docs/reliability.md): NGV property fuzz with fixed
# seeds, fault injection on the `sinew` executable, infeasible static
# optimization, determinism of `sinew id` outputs.
sinew_add_test(NAME ngv_property_test SOURCES ngv_property_test.cpp LIBS sinew_wrapping)

sinew_add_test(NAME so_infeasible_test SOURCES so_infeasible_test.cpp LIBS sinew_engine)
target_compile_definitions(so_infeasible_test PRIVATE SINEW_SO_WEAKEN=0.2)

sinew_add_test(NAME faults_test SOURCES faults_test.cpp LIBS)
target_compile_definitions(faults_test PRIVATE SINEW_EXE="$<TARGET_FILE:sinew>")
add_dependencies(faults_test sinew)

# Regression inputs of the libFuzzer findings (fuzz/, docs/reliability.md).
sinew_add_test(NAME parser_regression_test SOURCES parser_regression_test.cpp LIBS sinew_models)

# Issue 24: bad inputs through the real `sinew` (deep JSON, empty --out, Nyquist,
# messages naming the input, wrap skips).
sinew_add_test(NAME input_errors_test SOURCES input_errors_test.cpp LIBS nlohmann_json::nlohmann_json)
target_compile_definitions(input_errors_test PRIVATE SINEW_EXE="$<TARGET_FILE:sinew>")
add_dependencies(input_errors_test sinew)
sinew_add_test(NAME json_read_test SOURCES json_read_test.cpp LIBS sinew_models)

# `sinew bench id --frames` (issue 24 scale anomaly) as a short smoke run: it must
# run and print the per-frame figures; the 1e4/1e5 sizes are for the full run
# (docs/benchmarks.md), not CI. Speed is not asserted here.
add_test(NAME bench_id_frames_smoke COMMAND sinew bench id --frames 100,300 --json)
set_tests_properties(bench_id_frames_smoke PROPERTIES TIMEOUT 300 LABELS bench
  PASS_REGULAR_EXPRESSION "\"max_over_min_ms_per_frame\"")
