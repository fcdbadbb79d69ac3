# Calibration examples: one tiny program per method, each a CTest smoke test ("example: <name>").
iso_add_example(imu_multi_position imu_multi_position.cpp LIBS iso::imu Eigen3::Eigen)
iso_add_example(allan_variance allan_variance.cpp LIBS iso::imu Eigen3::Eigen)
iso_add_example(lever_arm_static lever_arm_static.cpp LIBS iso_example_orient iso::method iso::simulation)
iso_add_example(lever_arm_in_flight lever_arm_in_flight.cpp LIBS iso_example_orient iso::method iso::simulation)
iso_add_example(boresight boresight.cpp LIBS iso_example_orient iso::method iso::simulation)
iso_add_example(time_delay time_delay.cpp LIBS iso_example_orient iso::method iso::simulation iso::trajectory)

# Camera calibration: planar / 3D target (Zhang start + bundle adjustment), step-wise
# self-calibration on a 3D target field (CR2 procedure), and the iso_calibrate command.
iso_add_example(planar_calibration planar_calibration.cpp LIBS iso::method)
iso_add_example(camera_self_calibration camera_self_calibration.cpp LIBS iso_example_orient iso::method)
# The smoke test reads the board that planar_calibration simulates (fixture "calibration_board").
iso_add_example(iso_calibrate iso_calibrate.cpp LIBS iso::method
  ARGS camera "${CMAKE_CURRENT_BINARY_DIR}/board.obs" --model opencv --zero-tangential --json)
if(ISO_BUILD_TESTS)
  add_test(NAME "calibration: simulate board.obs"
    COMMAND planar_calibration --write-obs "${CMAKE_CURRENT_BINARY_DIR}/board.obs")
  set_tests_properties("calibration: simulate board.obs" PROPERTIES FIXTURES_SETUP calibration_board)
  set_tests_properties("example: iso_calibrate" PROPERTIES FIXTURES_REQUIRED calibration_board)
  foreach(case good bad)
    add_test(NAME "calibration: iso_calibrate ${case} input"
      COMMAND "${CMAKE_COMMAND}" "-DEXE=$<TARGET_FILE:iso_calibrate>" "-DGEN=$<TARGET_FILE:planar_calibration>"
              "-DWORK=${CMAKE_CURRENT_BINARY_DIR}/check_calibrate_${case}" -DCASE=${case}
              -P "${CMAKE_CURRENT_SOURCE_DIR}/check_calibrate.cmake")
  endforeach()
endif()
