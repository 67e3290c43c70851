sinew_add_test(NAME simulate_test
  SOURCES simulate_scene_test.cpp simulate_pendulum_test.cpp simulate_arm26_test.cpp
          ${PROJECT_SOURCE_DIR}/apps/wrap_scene.cpp ${PROJECT_SOURCE_DIR}/apps/wrap_shapes_numeric.cpp
  LIBS sinew_engine nlohmann_json::nlohmann_json)
target_include_directories(simulate_test PRIVATE ${PROJECT_SOURCE_DIR}/apps ${CMAKE_CURRENT_SOURCE_DIR})
