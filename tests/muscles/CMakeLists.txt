sinew_add_test(NAME thelen2003_test SOURCES thelen2003_test.cpp LIBS sinew_muscles)
