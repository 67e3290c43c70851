sinew_add_test(NAME kinematics_test SOURCES kinematics_test.cpp LIBS sinew_engine)
