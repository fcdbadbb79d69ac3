# planning examples (smoke-tested by CTest as "example: <name>").
iso_add_example(block_plan block_plan.cpp LIBS iso::planning Eigen3::Eigen)
iso_add_example(corridor_plan corridor_plan.cpp LIBS iso::planning Eigen3::Eigen)
iso_add_example(gnss_visibility gnss_visibility.cpp LIBS iso::iso)
iso_add_example(accuracy_prediction accuracy_prediction.cpp LIBS iso::iso)
if(TARGET nlohmann_json::nlohmann_json)
  iso_add_example(iso_plan iso_plan.cpp LIBS iso::planning Eigen3::Eigen nlohmann_json::nlohmann_json
                  ARGS "${CMAKE_CURRENT_SOURCE_DIR}/block_config.json" --out "${CMAKE_CURRENT_BINARY_DIR}/iso_plan_out")
endif()
