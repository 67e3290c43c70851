# The command line's own behaviour: error format, suggestions, exit statuses,
# --version and `help <command>` (docs/commands.md).
sinew_add_test(NAME cli_test SOURCES cli_test.cpp LIBS)
target_compile_definitions(cli_test PRIVATE SINEW_EXE="$<TARGET_FILE:sinew>")
target_include_directories(cli_test PRIVATE ${PROJECT_SOURCE_DIR}/tests/reliability)
add_dependencies(cli_test sinew)

# Every README example exactly as written (issue 23): the Commands block and the
# Python block, in order, in a fresh folder that links data/ and fuzz/.
if(TARGET sinew_python)
  find_package(Python3 COMPONENTS Interpreter REQUIRED)
  add_test(NAME readme_examples
    COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/scripts/readme_examples.py
            --sinew $<TARGET_FILE:sinew> --python-path ${CMAKE_BINARY_DIR}/python
            --readme ${PROJECT_SOURCE_DIR}/README.md)
  set_tests_properties(readme_examples PROPERTIES TIMEOUT 900 LABELS readme)
endif()
