# Camera examples (smoke-tested by CTest as "example: <name>").
iso_add_example(camera_nex5r_project camera_nex5r_project.cpp LIBS iso::camera)
iso_add_example(camera_brown_to_opencv camera_brown_to_opencv.cpp LIBS iso::camera Eigen3::Eigen)
