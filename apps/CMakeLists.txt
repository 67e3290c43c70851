# The `sinew` command line. Each subcommand lives in its own cmd_<name>.cpp and
# registers itself with the dispatcher (command.hpp).
file(GLOB SINEW_APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(sinew ${SINEW_APP_SOURCES})
target_include_directories(sinew PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
# `mpirun -np K sinew batch` (OpenMPI): on when MPI is found (sources in apps/mpi/, batch helper).
# Linked FIRST: Debian's libdmumps_seq (via Ipopt) exports a stub MPI_Init that must not
# shadow OpenMPI's (the executable's first NEEDED library wins symbol lookup).
find_package(MPI QUIET COMPONENTS CXX)
option(SINEW_WITH_MPI "sinew batch across MPI ranks (mpirun -np K)" ${MPI_CXX_FOUND})
if(SINEW_WITH_MPI)
  find_package(MPI REQUIRED COMPONENTS CXX)
  target_sources(sinew PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/mpi/batch_mpi.cpp)
  target_link_libraries(sinew PRIVATE MPI::MPI_CXX)
  target_compile_definitions(sinew PRIVATE SINEW_WITH_MPI=1)
endif()
target_link_libraries(sinew PRIVATE sinew_engine nlohmann_json::nlohmann_json Threads::Threads)
if(TARGET CLI11::CLI11)
  target_link_libraries(sinew PRIVATE CLI11::CLI11)
endif()

# sinew calibrate (calibration/ module: Ceres least squares).
target_link_libraries(sinew PRIVATE sinew_calibration)
