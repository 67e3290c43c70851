sinew_add_test(NAME simulate_test
  SOURCES simulate_scene_test.cpp simulate_pendulum_test.cpp simulate_arm26_test.cpp thelen_elastic_test.cpp
  LIBS sinew_forward)
target_include_directories(simulate_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
sinew_add_test(NAME thelen_deprecated_forward_test SOURCES thelen_deprecated_forward_test.cpp LIBS sinew_forward)

# CLI checks: the viewer page in headless Chromium (frame count from summary.json,
# no console errors) and SIGINT/SIGTERM stopping a run with complete outputs.
find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND)
  set(_cli ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/cli_checks.py)
  add_test(NAME simulate.view_ribcage
           COMMAND ${_cli} view $<TARGET_FILE:sinew> ${PROJECT_SOURCE_DIR}/data/scenes/ribcage.json
                   ${PROJECT_SOURCE_DIR}/scripts/check_page.py --end 0.3 --surfaces 4)
  add_test(NAME simulate.view_pendulum
           COMMAND ${_cli} view $<TARGET_FILE:sinew> ${PROJECT_SOURCE_DIR}/data/scenes/pendulum_sphere.json
                   ${PROJECT_SOURCE_DIR}/scripts/check_page.py --end 1 --surfaces 1)
  add_test(NAME simulate.sigint
           COMMAND ${_cli} signal $<TARGET_FILE:sinew> ${PROJECT_SOURCE_DIR}/data/scenes/pendulum_cylinder.json INT)
  add_test(NAME simulate.sigterm
           COMMAND ${_cli} signal $<TARGET_FILE:sinew> ${PROJECT_SOURCE_DIR}/data/scenes/pendulum_cylinder.json TERM)
endif()
