# NGV-path calibration (calibration/ngv_fit.hpp) and its .osim writer (calibration/tool/calibrate_ngv_osim.cpp).
sinew_add_test(NAME calibration_ngv_test
  SOURCES ngv_fit_test.cpp
  LIBS sinew_calibration_tool pugixml::pugixml nlohmann_json::nlohmann_json)
target_include_directories(calibration_ngv_test PRIVATE ${PROJECT_SOURCE_DIR}/tests)
