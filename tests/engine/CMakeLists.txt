sinew_add_test(NAME engine_test
  SOURCES assembly_test.cpp muscle_path_test.cpp joint_reactions_test.cpp arm26_validation_test.cpp
  LIBS sinew_engine)
target_include_directories(engine_test PRIVATE ${PROJECT_SOURCE_DIR}/tests)
