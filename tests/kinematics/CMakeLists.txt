sinew_add_test(NAME kinematics_test SOURCES kinematics_test.cpp LIBS sinew_engine)
sinew_add_benchmark(NAME kinematics_bench SOURCES kinematics_bench.cpp LIBS sinew_engine)
