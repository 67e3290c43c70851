sinew_add_test(NAME run_tool_test
  SOURCES run_tool_test.cpp
  LIBS sinew_tools)
sinew_add_test(NAME run_tool_jr_states_test
  SOURCES run_tool_jr_states_test.cpp
  LIBS sinew_tools)
sinew_add_test(NAME run_tool_jr_standards_test
  SOURCES run_tool_jr_standards_test.cpp
  LIBS sinew_tools)
if(TARGET sinew)
  set(G ${PROJECT_SOURCE_DIR}/data/gait/gait2392)
  # OpenSim's gait2392 ID setup, unchanged (README example).
  add_test(NAME sinew_run_tool_gait2392_id
    COMMAND sinew run-tool ${G}/subject01_Setup_InverseDynamics.xml --out ${CMAKE_CURRENT_BINARY_DIR}/rt_gait2392_id)
  set_tests_properties(sinew_run_tool_gait2392_id PROPERTIES
    PASS_REGULAR_EXPRESSION "InverseDynamicsTool 'subject01_walk1'.*external_loads_file.*wrote .*InverseDynamicsOutput.sto")
  # The tutorial's SO setup names a kinematics file this repository does not have.
  add_test(NAME sinew_run_tool_missing_file
    COMMAND sinew run-tool ${G}/setup_static_optimization.xml --out ${CMAKE_CURRENT_BINARY_DIR}/rt_missing)
  set_tests_properties(sinew_run_tool_missing_file PROPERTIES
    PASS_REGULAR_EXPRESSION "sinew run-tool: error: .*setup_static_optimization.xml:[0-9]+: <model_file>: file 'subject01_simbody_adjusted.osim' not found")
endif()
