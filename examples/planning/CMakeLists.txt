# planning examples (smoke-tested by CTest as "example: <name>").
iso_add_example(block_plan block_plan.cpp LIBS iso::planning Eigen3::Eigen)
iso_add_example(corridor_plan corridor_plan.cpp LIBS iso::planning Eigen3::Eigen)
iso_add_example(gnss_visibility gnss_visibility.cpp LIBS iso::planning Eigen3::Eigen)
iso_add_example(accuracy_prediction accuracy_prediction.cpp LIBS iso::planning iso_example_orient)
if(TARGET nlohmann_json::nlohmann_json)
  iso_add_example(iso_plan iso_plan.cpp LIBS iso::planning iso::io Eigen3::Eigen nlohmann_json::nlohmann_json
                  ARGS "${CMAKE_CURRENT_SOURCE_DIR}/block_config.json" --out "${CMAKE_CURRENT_BINARY_DIR}/iso_plan_out")
  if(ISO_BUILD_TESTS)
    # Bad input: a GSD the camera cannot reach below the platform's 150 m limit: exit code 1, the
    # message names the GSD, the height, the limit and the reachable range; nothing is written.
    add_test(NAME "example: iso_plan names an unreachable GSD"
      COMMAND ${CMAKE_COMMAND}
              "-DCMD=$<TARGET_FILE:iso_plan>|${CMAKE_CURRENT_SOURCE_DIR}/bad_gsd_config.json|--out|${CMAKE_CURRENT_BINARY_DIR}/iso_plan_bad"
              -DEXPECT_RC=1
              "-DEXPECT_REGEX=iso_plan: gsd_m: GSD 0\\.05 m needs a height of 167\\.364 m above ground, above the platform's maximum 150 m"
              -P "${PROJECT_SOURCE_DIR}/cmake/expect_exit.cmake")
  endif()
endif()
