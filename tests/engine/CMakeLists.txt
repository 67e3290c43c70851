sinew_add_test(NAME engine_test
  SOURCES assembly_test.cpp muscle_path_test.cpp joint_reactions_test.cpp arm26_validation_test.cpp
  LIBS sinew_engine)
target_include_directories(engine_test PRIVATE ${PROJECT_SOURCE_DIR}/tests)
sinew_add_test(NAME path_points_test SOURCES path_points_test.cpp LIBS sinew_engine)
target_include_directories(path_points_test PRIVATE ${PROJECT_SOURCE_DIR}/tests)
sinew_add_test(NAME external_loads_engine_test SOURCES external_loads_engine_test.cpp LIBS sinew_engine)
# OpenSim BallJoint / FreeJoint against equivalent CustomJoints; reactions with reserves.
sinew_add_test(NAME ball_free_joints_test SOURCES ball_free_joints_test.cpp LIBS sinew_engine)
# Reactions with reserves on gait2392's Custom joints: Newton-Euler, power along the mobilities.
sinew_add_test(NAME custom_joint_reactions_test SOURCES custom_joint_reactions_test.cpp LIBS sinew_engine)
# The three OpenSim gait models (data/gait/): load, ID vs OpenSim, whole-body Newton.
sinew_add_test(NAME gait_models_test SOURCES gait_models_test.cpp LIBS sinew_engine)
target_include_directories(gait_models_test PRIVATE ${PROJECT_SOURCE_DIR}/tests)
# SO on the two Millard gait models with each muscle's curves from the file (muscles/millard2012.hpp).
sinew_add_test(NAME gait_millard_so_test SOURCES gait_millard_so_test.cpp LIBS sinew_engine)

# The README's gait example (gait2392, GRF, the tutorial's pelvis residuals): every SO frame solved.
if(TARGET sinew)
  set(G ${PROJECT_SOURCE_DIR}/data/gait/gait2392)
  add_test(NAME sinew_id_gait2392_cli
    COMMAND sinew id --model ${G}/subject01_simbody.osim --motion ${G}/subject01_walk1_ik.mot
      --external-loads ${G}/subject01_walk1_grf.xml --reserves ${G}/gait2392_SO_Residual_Actuators.xml
      --start 0.5 --end 1.6 --out ${CMAKE_CURRENT_BINARY_DIR}/gait2392_cli)
  set_tests_properties(sinew_id_gait2392_cli PROPERTIES
    PASS_REGULAR_EXPRESSION "frames: 70 .*wrapping: 0 frame\\(s\\) with a non-converged path.*static optimization \\(physiological\\): 0 failed frame\\(s\\)")
  add_test(NAME sinew_id_external_loads_missing
    COMMAND sinew id --model ${G}/subject01_simbody.osim --motion ${G}/subject01_walk1_ik.mot
      --external-loads ${G}/no_such_grf.xml --out ${CMAKE_CURRENT_BINARY_DIR}/gait2392_missing)
  set_tests_properties(sinew_id_external_loads_missing PROPERTIES
    PASS_REGULAR_EXPRESSION "sinew id: error: .*no_such_grf.xml")
endif()
# CoordinateCouplerConstraints of several coordinates, prescribed coordinates, dependent columns (issue 20).
sinew_add_test(NAME couplers_test SOURCES couplers_test.cpp LIBS sinew_engine)
target_include_directories(couplers_test PRIVATE ${PROJECT_SOURCE_DIR}/tests)
