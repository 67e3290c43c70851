sinew_add_test(NAME engine_test
  SOURCES assembly_test.cpp muscle_path_test.cpp joint_reactions_test.cpp arm26_validation_test.cpp
  LIBS sinew_engine)
target_include_directories(engine_test PRIVATE ${PROJECT_SOURCE_DIR}/tests)
sinew_add_test(NAME path_points_test SOURCES path_points_test.cpp LIBS sinew_engine)
target_include_directories(path_points_test PRIVATE ${PROJECT_SOURCE_DIR}/tests)
sinew_add_test(NAME external_loads_engine_test SOURCES external_loads_engine_test.cpp LIBS sinew_engine)
# The three OpenSim gait models (data/gait/): load, ID vs OpenSim, whole-body Newton.
sinew_add_test(NAME gait_models_test SOURCES gait_models_test.cpp LIBS sinew_engine)
