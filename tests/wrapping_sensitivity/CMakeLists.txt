# NGV path sensitivities (docs/wrapping_sensitivity.md): FD checks and the benchmark.
sinew_add_test(NAME wrapping_sensitivity_test SOURCES sensitivity_test.cpp LIBS sinew_wrapping)
sinew_add_benchmark(NAME wrapping_sensitivity_bench SOURCES sensitivity_bench.cpp LIBS sinew_wrapping)
# Engine-free arm26 moment-arm rows vs the Simbody engine (links sinew_engine only as the oracle
# and for the .osim -> description converter engine/ngv_muscle.hpp).
sinew_add_test(NAME wrapping_sensitivity_arm26_test SOURCES arm26_ngv_muscle_test.cpp LIBS sinew_engine)
sinew_add_benchmark(NAME wrapping_sensitivity_arm26_bench SOURCES arm26_ngv_muscle_bench.cpp LIBS sinew_engine)
