sinew_add_test(NAME kinematics_test SOURCES kinematics_test.cpp LIBS sinew_engine)
sinew_add_benchmark(NAME kinematics_bench SOURCES kinematics_bench.cpp LIBS sinew_engine)
sinew_add_test(NAME kinematics_arm26_id_test SOURCES kinematics_arm26_id_test.cpp LIBS sinew_engine)
sinew_add_test(NAME arm26_bicshort_force_test SOURCES arm26_bicshort_force_test.cpp LIBS sinew_engine)

# A states file written by `sinew simulate` read back as a motion (state-path
# labels, its speeds used), and `sinew id --motion` on it.
if(TARGET sinew)
  sinew_add_test(NAME kinematics_states_readback_test SOURCES kinematics_states_readback_test.cpp LIBS sinew_engine)
  target_compile_definitions(kinematics_states_readback_test PRIVATE SINEW_CLI="$<TARGET_FILE:sinew>")
  add_dependencies(kinematics_states_readback_test sinew)
endif()
