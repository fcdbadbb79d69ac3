# Calibration examples: one tiny program per method, each a CTest smoke test ("example: <name>").
iso_add_example(imu_multi_position imu_multi_position.cpp LIBS iso::imu Eigen3::Eigen)
iso_add_example(allan_variance allan_variance.cpp LIBS iso::imu Eigen3::Eigen)
