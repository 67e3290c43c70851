# NGV wrapping core tests (Scholz2015). Each file is one GTest executable.
sinew_add_test(NAME wrapping_ngv_jacobian_test SOURCES ngv_jacobian_test.cpp LIBS sinew_wrapping)
sinew_add_test(NAME wrapping_ngv_solve_test SOURCES ngv_solve_test.cpp LIBS sinew_wrapping)
# The scene parser lives in forward/ (wrapping stays JSON-free).
sinew_add_test(NAME wrapping_scene_json_test SOURCES wrap_scene_test.cpp LIBS sinew_forward)
sinew_add_test(NAME wrapping_solver_exception_test SOURCES solver_exception_test.cpp LIBS sinew_wrapping)
sinew_add_test(NAME wrapping_convex_release_test SOURCES convex_release_test.cpp LIBS sinew_wrapping)
sinew_add_test(NAME wrapping_opensim_cylinder_test SOURCES opensim_cylinder_test.cpp LIBS sinew_wrapping)
sinew_add_test(NAME wrapping_degenerate_start_test SOURCES degenerate_start_test.cpp LIBS sinew_wrapping)
sinew_add_test(NAME wrapping_cold_start_rule_test SOURCES cold_start_rule_test.cpp LIBS sinew_wrapping)
# Hinted sides kept on an S-shaped path (issue 20).
sinew_add_test(NAME wrapping_hinted_sides_test SOURCES hinted_sides_test.cpp LIBS sinew_wrapping)
# The `sinew wrap` example without its hint: the line crosses the cylinder's axis.
add_test(NAME wrap_cli_cold_start_through_axis
         COMMAND ${CMAKE_COMMAND} -DSINEW=$<TARGET_FILE:sinew>
                 -DSCENE=${CMAKE_CURRENT_SOURCE_DIR}/scenes/cylinder_through_axis.json -DRULE=nearest_perpendicular
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/wrap_cli_check.cmake)
set_tests_properties(wrap_cli_cold_start_through_axis PROPERTIES TIMEOUT 60)
