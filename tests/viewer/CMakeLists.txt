# sinew view: the extracted data against the result folders and the model
# (C++), and the pages of an id folder, a simulate --model folder and a batch
# trial in headless Chromium (scripts/check_page.py).
if(TARGET sinew)
  sinew_add_test(NAME view_data_test SOURCES view_data_test.cpp LIBS sinew_viewer)
  target_compile_definitions(view_data_test PRIVATE SINEW_CLI="$<TARGET_FILE:sinew>")
  add_dependencies(view_data_test sinew)
  find_package(Python3 COMPONENTS Interpreter)
  if(Python3_Interpreter_FOUND)
    foreach(kind id simulate-model batch-trial)
      add_test(NAME viewer.page_${kind}
               COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/view_pages.py ${kind} $<TARGET_FILE:sinew>
                       ${PROJECT_SOURCE_DIR}/scripts/check_page.py ${PROJECT_SOURCE_DIR}/data)
      set_tests_properties(viewer.page_${kind} PROPERTIES TIMEOUT 120)
    endforeach()
  endif()
endif()
