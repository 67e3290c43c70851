# Tests of sinew_models: storage files, .osim reader, JSON summary, bad input.
sinew_add_test(NAME storage_test SOURCES storage_test.cpp LIBS sinew_models)
sinew_add_test(NAME osim_arm26_test SOURCES osim_arm26_test.cpp LIBS sinew_models)
sinew_add_test(NAME osim_reader_test SOURCES osim_reader_test.cpp LIBS sinew_models)
sinew_add_test(NAME osim_bad_input_test SOURCES osim_bad_input_test.cpp LIBS sinew_models)
sinew_add_test(NAME external_loads_test SOURCES external_loads_test.cpp LIBS sinew_models)
sinew_add_test(NAME path_points_reader_test SOURCES path_points_reader_test.cpp LIBS sinew_models)

# The `sinew model` command on the bundled arm26 model: summary counts, JSON
# lists, and a bad file reported as "sinew model: error: <file>..." (exit 1).
if(TARGET sinew)
  add_test(NAME sinew_model_cli_summary COMMAND sinew model ${PROJECT_SOURCE_DIR}/data/arm26/arm26.osim)
  set_tests_properties(sinew_model_cli_summary PROPERTIES
    PASS_REGULAR_EXPRESSION "2 coordinates, 6 muscles, 4 wrap objects.*TRIlongglen +WrapCylinder +on base")
  add_test(NAME sinew_model_cli_json COMMAND sinew model ${PROJECT_SOURCE_DIR}/data/arm26/versions/core_ID_tests_v10901.osim --json)
  set_tests_properties(sinew_model_cli_json PROPERTIES
    PASS_REGULAR_EXPRESSION "\"wrap_objects\": \\[")
  add_test(NAME sinew_model_cli_bad_file COMMAND sinew model ${PROJECT_SOURCE_DIR}/data/arm26/arm26_InverseKinematics.mot)
  set_tests_properties(sinew_model_cli_bad_file PROPERTIES WILL_FAIL TRUE)
  add_test(NAME sinew_model_cli_bad_file_message COMMAND sinew model /nonexistent/model.osim)
  set_tests_properties(sinew_model_cli_bad_file_message PROPERTIES
    PASS_REGULAR_EXPRESSION "sinew model: error: /nonexistent/model.osim: cannot open")
endif()
sinew_add_test(NAME function_test SOURCES function_test.cpp LIBS sinew_models)
