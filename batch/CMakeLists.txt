# batch/: `sinew batch`, the id pipeline over many trials. Two targets so that the
# report can read a batch's files without Simbody:
#   sinew_batch_records  src/records/  trial list (manifest CSV), per-trial metrics
#                        and summary files (no Simbody; also fuzzed)
#   sinew_batch          src/run/      worker processes, the per-trial run on the
#                        engine, the MPI glue (when built with MPI)
file(GLOB SINEW_BATCH_RECORDS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/records/*.cpp)
add_library(sinew_batch_records ${SINEW_BATCH_RECORDS_SOURCES})
target_include_directories(sinew_batch_records PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(sinew_batch_records PUBLIC sinew_models nlohmann_json::nlohmann_json)

file(GLOB SINEW_BATCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/run/*.cpp)
add_library(sinew_batch ${SINEW_BATCH_SOURCES})
target_include_directories(sinew_batch PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_include_directories(sinew_batch PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src/run)
# `mpirun -np K sinew batch` (SINEW_WITH_MPI, top-level CMakeLists). The executable
# must list MPI::MPI_CXX first on its link line (apps/CMakeLists.txt).
if(SINEW_WITH_MPI)
  target_sources(sinew_batch PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src/run/mpi/batch_mpi.cpp)
  target_link_libraries(sinew_batch PUBLIC MPI::MPI_CXX)
  target_compile_definitions(sinew_batch PUBLIC SINEW_WITH_MPI=1)
endif()
target_link_libraries(sinew_batch PUBLIC sinew_batch_records sinew_report sinew_engine Threads::Threads)
