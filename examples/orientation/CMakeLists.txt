# Orientation methods (thesis ch. 4 and 7), one tiny program each, run as CTest smoke tests.
foreach(name indirect_so iso_absolute_position iso_relative_position iso_full_aerial_control
             iso_relative_attitude fast_at direct_georeferencing spatio_temporal_delay)
  iso_add_example(${name} ${name}.cpp LIBS iso::method iso::simulation)
endforeach()
