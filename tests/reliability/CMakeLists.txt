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
