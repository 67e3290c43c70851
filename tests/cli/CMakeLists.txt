# The command line's own behaviour: error format, suggestions, exit statuses,
# --version and `help <command>` (docs/commands.md).
sinew_add_test(NAME cli_test SOURCES cli_test.cpp LIBS)
target_compile_definitions(cli_test PRIVATE SINEW_EXE="$<TARGET_FILE:sinew>")
target_include_directories(cli_test PRIVATE ${PROJECT_SOURCE_DIR}/tests/reliability)
add_dependencies(cli_test sinew)
