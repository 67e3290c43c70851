# Each module's tests live in tests/<module>/ with their own CMakeLists.txt.
file(GLOB SINEW_TEST_DIRS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*/CMakeLists.txt)
foreach(f ${SINEW_TEST_DIRS})
  get_filename_component(d ${f} DIRECTORY)
  add_subdirectory(${d})
endforeach()
