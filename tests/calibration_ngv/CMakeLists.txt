# NGV-path calibration (calibration/ngv_fit.hpp) and its .osim writer (apps/calibrate_ngv_osim.cpp,
# compiled in: the app has no library target).
sinew_add_test(NAME calibration_ngv_test
  SOURCES ngv_fit_test.cpp ${PROJECT_SOURCE_DIR}/apps/calibrate_ngv_osim.cpp
  LIBS sinew_calibration sinew_engine pugixml::pugixml nlohmann_json::nlohmann_json)
target_include_directories(calibration_ngv_test PRIVATE ${PROJECT_SOURCE_DIR}/tests ${PROJECT_SOURCE_DIR}/apps)
