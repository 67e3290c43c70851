# The `sinew` command line: main.cpp dispatches to the subcommands, one
# cmd_<name>.cpp each (registered in command.hpp); cli_common holds the option
# parsing they share. Everything else is in the module libraries.
file(GLOB SINEW_APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(sinew ${SINEW_APP_SOURCES})
target_include_directories(sinew PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
# MPI first: Debian's libdmumps_seq (via Ipopt) exports a stub MPI_Init that must
# not shadow OpenMPI's (the executable's first NEEDED library wins symbol lookup).
if(SINEW_WITH_MPI)
  target_link_libraries(sinew PRIVATE MPI::MPI_CXX)
endif()
target_link_libraries(sinew PRIVATE sinew_viewer sinew_tools sinew_batch sinew_bench sinew_forward sinew_calibration_tool sinew_report
  sinew_engine nlohmann_json::nlohmann_json Threads::Threads)
if(TARGET CLI11::CLI11)
  target_link_libraries(sinew PRIVATE CLI11::CLI11)
endif()
install(TARGETS sinew RUNTIME DESTINATION bin)
