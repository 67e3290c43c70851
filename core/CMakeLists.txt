# sinew_core: header-only foundation every module links: the sinew::Error base class.
add_library(sinew_core INTERFACE)
target_include_directories(sinew_core INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
