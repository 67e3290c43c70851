# NGV wrapping core tests (Scholz2015). Each file is one GTest executable.
sinew_add_test(NAME wrapping_ngv_jacobian_test SOURCES ngv_jacobian_test.cpp LIBS sinew_wrapping)
sinew_add_test(NAME wrapping_ngv_solve_test SOURCES ngv_solve_test.cpp LIBS sinew_wrapping)
