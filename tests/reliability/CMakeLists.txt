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
