sinew_add_test(NAME calibration_test
  SOURCES obstacle_set_test.cpp calibrate_test.cpp
  LIBS sinew_calibration sinew_engine)
target_include_directories(calibration_test PRIVATE ${PROJECT_SOURCE_DIR}/tests)
