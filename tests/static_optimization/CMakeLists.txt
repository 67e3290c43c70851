# sinew_engine lists SUNDIALS and Ipopt before Simbody (link-order trap).
sinew_add_test(NAME static_optimization_test SOURCES static_optimization_test.cpp LIBS sinew_engine)
sinew_add_test(NAME static_optimization_arm26_test SOURCES static_optimization_arm26_test.cpp LIBS sinew_engine)
sinew_add_test(NAME static_optimization_constraints_test SOURCES static_optimization_constraints_test.cpp LIBS sinew_engine)
sinew_add_test(NAME so_qp_test SOURCES so_qp_test.cpp LIBS sinew_engine)
sinew_add_test(NAME so_qp_gait_test SOURCES so_qp_gait_test.cpp LIBS sinew_engine)
