sinew_add_test(NAME reactions_test
  SOURCES reactions_tool_test.cpp
  LIBS sinew_engine)
