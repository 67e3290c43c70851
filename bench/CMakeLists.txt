# sinew_bench: the `sinew bench` suites as a library (bench.hpp lists them), and
# the wrapping scene builders and exact oracles that the Google Benchmark targets
# in tests/ share with them.
file(GLOB SINEW_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(sinew_bench ${SINEW_BENCH_SOURCES})
target_include_directories(sinew_bench PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(sinew_bench PUBLIC sinew_batch sinew_forward sinew_calibration_tool sinew_engine
  nlohmann_json::nlohmann_json Threads::Threads)
if(TARGET CLI11::CLI11)
  target_link_libraries(sinew_bench PRIVATE CLI11::CLI11)
endif()
