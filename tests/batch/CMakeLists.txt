sinew_add_test(NAME batch_test SOURCES batch_test.cpp LIBS sinew_batch)
sinew_add_test(NAME batch_workers_test SOURCES batch_workers_test.cpp LIBS sinew_batch)
target_include_directories(batch_workers_test PRIVATE ${PROJECT_SOURCE_DIR}/batch/src/run)

# CLI-level checks (Python 3 drives the `sinew` executable; the page check needs Chromium).
find_package(Python3 COMPONENTS Interpreter)
if(Python3_FOUND AND TARGET sinew)
  set(_data ${PROJECT_SOURCE_DIR}/data)
  set(_rep ${CMAKE_CURRENT_BINARY_DIR}/report_out)
  # A small batch (3 trials: shoulder -40/-10/+15 deg, elbow 20-125 deg at 1 Hz; 0.3 s) -> report.html.
  add_test(NAME batch.report_run
           COMMAND sinew batch --model ${_data}/arm26/arm26.osim
                   --motions ${_data}/arm26/batch/sh*_el020_125_f100.mot
                   --reserves ${_data}/arm26/arm26_Reserve_Actuators.xml
                   --start 0 --end 0.3 --out ${_rep} --force --jobs 2 --quiet)
  set_tests_properties(batch.report_run PROPERTIES FIXTURES_SETUP batch_report TIMEOUT 120)
  # arm26: 3 joint reactions (offset weld, r_shoulder, r_elbow) x 4 time charts (|F|, Fx, Fy, Fz),
  # each 3 trials + mean with one ± SD band; 1 bar chart with one series per reaction; 6 muscles;
  # moment arms: all 6 muscles cross the elbow, 3 (TRIlong, BIClong, BICshort) the shoulder.
  add_test(NAME batch.report_page
           COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/scripts/check_page.py ${_rep}/report.html
                   --expect trials=3 --expect failed=0
                   --expect reaction_charts=12 --expect reaction_series=4 --expect reaction_bands=1
                   --expect peak_charts=1 --expect peak_series=3
                   --expect activation_charts=6 --expect activation_series=4 --expect activation_bands=1
                   --expect momentarm_charts=2 --expect momentarm_series=[6,3]
                   --screenshot ${CMAKE_CURRENT_BINARY_DIR}/report_small.png)
  set_tests_properties(batch.report_page PROPERTIES FIXTURES_REQUIRED batch_report TIMEOUT 120)
  add_test(NAME batch.report_cli COMMAND sinew report ${_rep})
  set_tests_properties(batch.report_cli PROPERTIES FIXTURES_REQUIRED batch_report
                       PASS_REGULAR_EXPRESSION "sinew report: wrote .*report_out/report.html")
  add_test(NAME batch.report_missing COMMAND sinew report ${CMAKE_CURRENT_BINARY_DIR}/no_such_dir)
  set_tests_properties(batch.report_missing PROPERTIES
                       PASS_REGULAR_EXPRESSION "no_such_dir/summary.json: cannot open")
  # SIGINT / SIGTERM after the first finished trial, then resume.
  add_test(NAME batch.interrupt_resume_sigint
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/interrupt_resume.py $<TARGET_FILE:sinew>
                   ${_data} ${CMAKE_CURRENT_BINARY_DIR}/interrupt_int --signal INT --jobs 2)
  add_test(NAME batch.interrupt_resume_sigterm
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/interrupt_resume.py $<TARGET_FILE:sinew>
                   ${_data} ${CMAKE_CURRENT_BINARY_DIR}/interrupt_term --signal TERM --jobs 1)
  set_tests_properties(batch.interrupt_resume_sigint batch.interrupt_resume_sigterm PROPERTIES TIMEOUT 180)
endif()

# MPI: `mpirun -np 2 sinew batch` == single-process run (when built with SINEW_WITH_MPI).
if(SINEW_WITH_MPI AND MPIEXEC_EXECUTABLE AND Python3_FOUND AND TARGET sinew)
  add_test(NAME batch.mpi_matches_single_process
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/mpi_compare.py ${MPIEXEC_EXECUTABLE}
                   $<TARGET_FILE:sinew> ${PROJECT_SOURCE_DIR}/data ${CMAKE_CURRENT_BINARY_DIR}/mpi_compare)
  set_tests_properties(batch.mpi_matches_single_process PROPERTIES TIMEOUT 300)
  if(SINEW_SANITIZE)
    # LeakSanitizer reports OpenMPI's own allocations (ompi_op_base_op_select and MCA plugins
    # dlclosed at MPI_Finalize, "<unknown module>"), not ours: leak checking is off for the
    # mpirun ranks of this one test; ASan/UBSan errors still abort (docs/reliability.md).
    set_tests_properties(batch.mpi_matches_single_process PROPERTIES
                         ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0:abort_on_error=1")
  endif()
endif()
