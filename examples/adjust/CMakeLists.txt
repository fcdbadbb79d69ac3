# iso_adjust: the main job (read a project, check, approximate values, adjust, snoop, report), and the
# generator of its demo project (examples/data/demo). CTest: the generator, the demo adjustment with
# every output, and the documented errors on bad input.
set(_demo "${PROJECT_SOURCE_DIR}/examples/data/demo/project.json")
set(_out "${CMAKE_CURRENT_BINARY_DIR}/demo_output")

iso_add_example(make_demo_project make_demo_project.cpp LIBS iso::io iso::simulation
  ARGS "${CMAKE_CURRENT_BINARY_DIR}/demo_regenerated")

add_executable(iso_adjust iso_adjust.cpp)
target_link_libraries(iso_adjust PRIVATE iso_example_orient iso::io iso::report)
if(ISO_BUILD_TESTS)
  add_test(NAME "example: iso_adjust on the demo project"
    COMMAND iso_adjust "${_demo}" --json "${_out}/report.json" --report "${_out}/report.md" --svg "${_out}/svg"
            --ply "${_out}/block.ply")
  set_tests_properties("example: iso_adjust on the demo project" PROPERTIES
    PASS_REGULAR_EXPRESSION "Check points|check points")
  add_test(NAME "example: iso_adjust on the regenerated demo project"
    COMMAND iso_adjust "${CMAKE_CURRENT_BINARY_DIR}/demo_regenerated/project.json" --quiet
            --json "${_out}/regenerated.json")
  set_tests_properties("example: iso_adjust on the regenerated demo project" PROPERTIES
    DEPENDS "example: make_demo_project")
  # The fixture block with its GNSS/IMU input as iso's table, senseFly geoinfo, ODM geo.txt and an
  # exiftool -n -csv DJI export (tests/io/data/drone): the same adjustment from each.
  add_test(NAME "example: iso_adjust reads the GNSS/IMU input as senseFly geoinfo, ODM geo.txt and DJI CSV"
    COMMAND ${CMAKE_COMMAND} -DADJUST=$<TARGET_FILE:iso_adjust> -DDIR=${PROJECT_SOURCE_DIR}/tests/io/data/drone
            -DOUT=${CMAKE_CURRENT_BINARY_DIR}/drone_inputs -P ${CMAKE_CURRENT_SOURCE_DIR}/check_drone_inputs.cmake)
  add_test(NAME "example: iso_adjust names a missing project file" COMMAND iso_adjust "${_out}/missing.json")
  set_tests_properties("example: iso_adjust names a missing project file" PROPERTIES
    PASS_REGULAR_EXPRESSION "missing.json")
  add_test(NAME "example: iso_adjust names an unknown backend" COMMAND iso_adjust "${_demo}" --backend nope)
  set_tests_properties("example: iso_adjust names an unknown backend" PROPERTIES
    PASS_REGULAR_EXPRESSION "unknown backend 'nope'")
  add_test(NAME "example: iso_adjust rejects --threads 0" COMMAND iso_adjust "${_demo}" --threads 0)
  set_tests_properties("example: iso_adjust rejects --threads 0" PROPERTIES
    PASS_REGULAR_EXPRESSION "--threads: '0' is not a whole number from 1 to 256")
  add_test(NAME "example: iso_adjust on the demo project with 2 threads"
    COMMAND iso_adjust "${_demo}" --threads 2 --quiet --json "${_out}/report_2_threads.json")
  set_tests_properties("example: iso_adjust on the demo project with 2 threads" PROPERTIES
    PASS_REGULAR_EXPRESSION "2 threads")
  add_test(NAME "example: iso_adjust without arguments prints its usage" COMMAND iso_adjust)
  set_tests_properties("example: iso_adjust without arguments prints its usage" PROPERTIES
    PASS_REGULAR_EXPRESSION "usage: iso_adjust")
endif()
