# sinew_test_timeout(<out-var> <seconds>): a CTest TIMEOUT of <seconds>, or the one
# sanitizer timeout when SINEW_SANITIZE is on (ASan + UBSan at -O1: the Jet-heavy
# calibration cases take > 600 s, the NGV calibration run > 120 s). The one place
# that knows how much slower the sanitizer build is.
set(SINEW_SANITIZER_TIMEOUT 3600)
function(sinew_test_timeout out seconds)
  if(SINEW_SANITIZE)
    set(${out} ${SINEW_SANITIZER_TIMEOUT} PARENT_SCOPE)
  else()
    set(${out} ${seconds} PARENT_SCOPE)
  endif()
endfunction()

# sinew_add_test(NAME <name> SOURCES <files...> LIBS <targets...>)
# One GoogleTest executable registered with CTest (tests discovered per case).
function(sinew_add_test)
  cmake_parse_arguments(T "" "NAME" "SOURCES;LIBS" ${ARGN})
  add_executable(${T_NAME} ${T_SOURCES})
  # Eigen for tests/common/finite_difference.hpp, the one finite-difference helper.
  target_link_libraries(${T_NAME} PRIVATE ${T_LIBS} Eigen3::Eigen GTest::gtest GTest::gtest_main Threads::Threads)
  target_compile_definitions(${T_NAME} PRIVATE
    SINEW_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    SINEW_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
  include(GoogleTest)
  sinew_test_timeout(_timeout 600)
  gtest_discover_tests(${T_NAME} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT ${_timeout})
endfunction()

# sinew_add_benchmark(NAME <name> SOURCES <files...> LIBS <targets...>)
# Google Benchmark executable; CTest runs it only as a short smoke run.
function(sinew_add_benchmark)
  if(NOT SINEW_BUILD_BENCHMARKS)
    return()
  endif()
  cmake_parse_arguments(B "" "NAME" "SOURCES;LIBS" ${ARGN})
  add_executable(${B_NAME} ${B_SOURCES})
  target_link_libraries(${B_NAME} PRIVATE ${B_LIBS} benchmark::benchmark Threads::Threads)
  target_compile_definitions(${B_NAME} PRIVATE SINEW_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
  if(SINEW_BUILD_TESTS)
    add_test(NAME ${B_NAME}_smoke COMMAND ${B_NAME} --benchmark_min_time=0.01)
    set_tests_properties(${B_NAME}_smoke PROPERTIES TIMEOUT 300 LABELS bench)
  endif()
endfunction()
