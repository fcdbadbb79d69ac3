# Calibration examples: one tiny program per method, each a CTest smoke test ("example: <name>").
iso_add_example(imu_multi_position imu_multi_position.cpp LIBS iso::imu Eigen3::Eigen)
iso_add_example(allan_variance allan_variance.cpp LIBS iso::imu Eigen3::Eigen)
iso_add_example(lever_arm_static lever_arm_static.cpp LIBS iso_example_orient iso::method iso::simulation)
iso_add_example(lever_arm_in_flight lever_arm_in_flight.cpp LIBS iso_example_orient iso::method iso::simulation)
iso_add_example(boresight boresight.cpp LIBS iso_example_orient iso::method iso::simulation)
iso_add_example(time_delay time_delay.cpp LIBS iso_example_orient iso::method iso::simulation iso::trajectory)
