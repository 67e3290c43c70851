sinew_add_test(NAME batch_test SOURCES batch_test.cpp LIBS sinew_engine)
