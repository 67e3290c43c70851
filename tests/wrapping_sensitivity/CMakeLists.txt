# NGV path sensitivities (docs/wrapping_sensitivity.md): FD checks and the benchmark.
sinew_add_test(NAME wrapping_sensitivity_test SOURCES sensitivity_test.cpp LIBS sinew_wrapping)
sinew_add_benchmark(NAME wrapping_sensitivity_bench SOURCES sensitivity_bench.cpp LIBS sinew_wrapping)
