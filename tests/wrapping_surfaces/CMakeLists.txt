# Numeric wrapping surfaces (ellipsoid, tori, patch, implicit): geometry, shooting, NGV paths.
sinew_add_test(NAME wrapping_surfaces_geometry_test SOURCES surfaces_geometry_test.cpp LIBS sinew_wrapping)
sinew_add_test(NAME wrapping_surfaces_shooting_test SOURCES surfaces_shooting_test.cpp LIBS sinew_wrapping)
target_include_directories(wrapping_surfaces_shooting_test PRIVATE ${PROJECT_SOURCE_DIR}/tests/wrapping)
sinew_add_test(NAME wrapping_surfaces_path_test SOURCES surfaces_path_test.cpp LIBS sinew_wrapping)
target_include_directories(wrapping_surfaces_path_test PRIVATE ${PROJECT_SOURCE_DIR}/tests/wrapping)
# Scene shapes of the `sinew wrap` parser (forward/src/wrap_scene*.cpp).
sinew_add_test(NAME wrapping_surfaces_scene_test SOURCES surfaces_scene_test.cpp LIBS sinew_forward)
