# sinew_models only for its MuscleParams header (thelenParamsFrom test); the
# muscles library itself does not depend on models/.
sinew_add_test(NAME thelen2003_test SOURCES thelen2003_test.cpp LIBS sinew_muscles sinew_models)
sinew_add_test(NAME millard2012_test SOURCES millard2012_test.cpp LIBS sinew_muscles sinew_models)
sinew_add_test(NAME thelen2003_deprecated_test SOURCES thelen2003_deprecated_test.cpp LIBS sinew_muscles)
sinew_add_benchmark(NAME millard2012_bench SOURCES millard2012_bench.cpp LIBS sinew_muscles)
sinew_add_benchmark(NAME thelen2003_bench SOURCES thelen2003_bench.cpp LIBS sinew_muscles)
