# The `sinew` command line. Each subcommand lives in its own cmd_<name>.cpp and
# registers itself with the dispatcher (command.hpp).
file(GLOB SINEW_APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(sinew ${SINEW_APP_SOURCES})
target_include_directories(sinew PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(sinew PRIVATE sinew_engine nlohmann_json::nlohmann_json Threads::Threads)
if(TARGET CLI11::CLI11)
  target_link_libraries(sinew PRIVATE CLI11::CLI11)
endif()
