# Orientation methods (thesis ch. 4 and 7), one tiny program each, run as CTest smoke tests.
# example_runner.cpp is the shared driver; method::orient is instantiated in examples/common.
add_library(iso_example_orientation_runner STATIC example_runner.cpp)
target_link_libraries(iso_example_orientation_runner PUBLIC iso_example_orient iso::method iso::simulation)
foreach(name indirect_so iso_absolute_position iso_relative_position iso_full_aerial_control
             iso_relative_attitude fast_at spatio_temporal_delay align_model_to_gnss rolling_shutter)
  iso_add_example(${name} ${name}.cpp LIBS iso_example_orientation_runner)
endforeach()
iso_add_example(direct_georeferencing direct_georeferencing.cpp LIBS iso::method iso::simulation)
iso_add_example(opencv_camera_px opencv_camera_px.cpp LIBS iso_example_orient iso::method iso::simulation)
iso_add_example(user_group_distance user_group_distance.cpp LIBS iso_example_orient iso::method iso::simulation)
