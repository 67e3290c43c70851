# Tests of sinew_models: storage files, .osim reader, JSON summary, bad input.
sinew_add_test(NAME storage_test SOURCES storage_test.cpp LIBS sinew_models)
sinew_add_test(NAME osim_arm26_test SOURCES osim_arm26_test.cpp LIBS sinew_models)
