# frames examples (smoke-tested by CTest as "example: <name>").
iso_add_example(frames_nav_to_eo nav_to_eo.cpp LIBS iso::frames Eigen3::Eigen)
iso_add_example(frames_direct_georeferencing direct_georeferencing.cpp LIBS iso::frames Eigen3::Eigen)
