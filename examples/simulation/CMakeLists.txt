# iso_simulate: a simulated block with known truth written as an iso project (module simulation +
# io::write_project). CTest: the cr1 scenario with a 6.2 ms delay; fw1 with a 10 ms delay adjusted by
# iso_adjust (method IV), which must recover delay_s within 1 ms (Tab. 7.18: method IV recovers the
# injected delay to about 1 ms); cr1 on the olinda DEM of ISO_DATA_DIR (SKIPPED without the data); the
# scale scenario block (4 x 10) adjusted by iso_adjust; bad arguments (exit code 1, one line naming the
# option and the value).
iso_add_example(iso_simulate iso_simulate.cpp LIBS iso::io iso::simulation
  ARGS --scenario cr1 --out ${CMAKE_CURRENT_BINARY_DIR}/cr1_project --delay-ms 6.2)
if(ISO_BUILD_TESTS)
  add_test(NAME "example: iso_adjust recovers the 10 ms delay of iso_simulate fw1"
    COMMAND ${CMAKE_COMMAND} -DSIMULATE=$<TARGET_FILE:iso_simulate> -DADJUST=$<TARGET_FILE:iso_adjust>
            -DSCENARIO=fw1 -DDELAY_MS=10 -DLOW=0.009 -DHIGH=0.011 -DOUT=${CMAKE_CURRENT_BINARY_DIR}/fw1_delay
            -P ${CMAKE_CURRENT_SOURCE_DIR}/check_delay.cmake)
  set_tests_properties("example: iso_adjust recovers the 10 ms delay of iso_simulate fw1" PROPERTIES TIMEOUT 300 COST 3000)
  # The main job with an OpenCV camera in pixels: iso_simulate writes a px project (camera file
  # "model": "opencv"), iso_adjust adjusts it through ImagePoint<OpenCvCamera>; the JSON report must
  # give the image-point group in px with sigma0 near 1 and the check points at the cm level.
  add_test(NAME "example: iso_adjust runs an iso_simulate cr1 project with an OpenCV camera in px"
    COMMAND ${CMAKE_COMMAND} -DSIMULATE=$<TARGET_FILE:iso_simulate> -DADJUST=$<TARGET_FILE:iso_adjust>
            -DCAMERA=opencv -DOUT=${CMAKE_CURRENT_BINARY_DIR}/cr1_opencv
            -P ${CMAKE_CURRENT_SOURCE_DIR}/check_camera.cmake)
  set_tests_properties("example: iso_adjust runs an iso_simulate cr1 project with an OpenCV camera in px" PROPERTIES TIMEOUT 300)
  # The thesis camera in Australis' terms (camera file "model": "photogrammetric_australis", mm).
  add_test(NAME "example: iso_adjust runs an iso_simulate cr1 project with an Australis camera in mm"
    COMMAND ${CMAKE_COMMAND} -DSIMULATE=$<TARGET_FILE:iso_simulate> -DADJUST=$<TARGET_FILE:iso_adjust>
            -DCAMERA=photogrammetric_australis -DUNIT=mm -DOUT=${CMAKE_CURRENT_BINARY_DIR}/cr1_australis
            -P ${CMAKE_CURRENT_SOURCE_DIR}/check_camera.cmake)
  set_tests_properties("example: iso_adjust runs an iso_simulate cr1 project with an Australis camera in mm" PROPERTIES TIMEOUT 300)

  # Each bad argument: exit code 1 and the message, both checked by cmake/expect_exit.cmake.
  function(iso_simulate_bad name regex)
    string(JOIN "|" _cmd "$<TARGET_FILE:iso_simulate>" ${ARGN})
    add_test(NAME "example: iso_simulate ${name}"
      COMMAND ${CMAKE_COMMAND} "-DCMD=${_cmd}" -DEXPECT_RC=1 "-DEXPECT_REGEX=${regex}"
              -P "${PROJECT_SOURCE_DIR}/cmake/expect_exit.cmake")
  endfunction()
  # iso_simulate_dem(<name> <exit code> <regex> <args>...): a run on the olinda DEM of ISO_DATA_DIR,
  # SKIPPED when the file is absent.
  set(_olinda "${ISO_DATA_DIR}/dem_small/olinda_dem_utm25s.asc")
  function(iso_simulate_dem name rc regex)
    string(JOIN "|" _cmd "$<TARGET_FILE:iso_simulate>" ${ARGN})
    add_test(NAME "example: iso_simulate ${name}"
      COMMAND ${CMAKE_COMMAND} "-DCMD=${_cmd}" -DEXPECT_RC=${rc} "-DEXPECT_REGEX=${regex}" "-DREQUIRE_FILE=${_olinda}"
              -P "${PROJECT_SOURCE_DIR}/cmake/expect_exit.cmake")
    set_tests_properties("example: iso_simulate ${name}" PROPERTIES SKIP_REGULAR_EXPRESSION "SKIPPED:")
  endfunction()
  set(_bad ${CMAKE_CURRENT_BINARY_DIR}/bad_project)
  iso_simulate_bad("rejects a non-numeric --delay-ms"
    "iso_simulate: option --delay-ms: value '6\\.2ms' is not a finite number"
    --scenario cr1 --out ${_bad} --delay-ms 6.2ms)
  iso_simulate_bad("rejects a negative --seed"
    "iso_simulate: option --seed: value '-3' out of range \\[0, 4294967295\\]"
    --scenario cr1 --out ${_bad} --seed -3)
  iso_simulate_bad("rejects an unknown option"
    "iso_simulate: unknown option '--wind'" --scenario cr1 --out ${_bad} --wind 3)
  iso_simulate_bad("rejects |--delay-ms| above 1000 ms"
    "iso_simulate: option --delay-ms: value '1500' out of range \\[-1000, 1000\\] ms"
    --scenario cr1 --out ${_bad} --delay-ms 1500)
  iso_simulate_bad("rejects an unknown scenario"
    "iso_simulate: option --scenario: unknown scenario 'fw3'" --scenario fw3 --out ${_bad})
  iso_simulate_bad("rejects --lever-arm-m with two values"
    "iso_simulate: option --lever-arm-m needs 3 values" --scenario cr1 --out ${_bad} --lever-arm-m 0.1 0.2)
  iso_simulate_bad("rejects a --dem file that does not exist"
    "iso_simulate: option --dem: value '[^']*no_such_dem\\.asc': [^\n]*cannot open file"
    --scenario cr1 --out ${_bad} --dem ${CMAKE_CURRENT_BINARY_DIR}/no_such_dem.asc)
  iso_simulate_bad("rejects a non-numeric --dem-centre-m"
    "iso_simulate: option --dem-centre-m: value '9117000N' is not a finite number"
    --scenario cr1 --out ${_bad} --dem ${_olinda} --dem-centre-m 292000 9117000N)
  iso_simulate_bad("rejects --dem-centre-m without --dem"
    "iso_simulate: option --dem-centre-m: value '292000 9117000' needs --dem FILE\\.asc"
    --scenario cr1 --out ${_bad} --dem-centre-m 292000 9117000)
  iso_simulate_dem("writes cr1 on the olinda DEM" 0
    "terrain: DEM [^\n]*olinda_dem_utm25s\\.asc, block centre at grid E 292000\\.000 N 9117000\\.000"
    --scenario cr1 --out ${CMAKE_CURRENT_BINARY_DIR}/cr1_olinda --dem ${_olinda} --dem-centre-m 292000 9117000)
  iso_simulate_dem("rejects a --dem-centre-m that puts the block off the DEM" 1
    "iso_simulate: option --dem-centre-m: value '288800 9117000': the block does not fit on the DEM: [^\n]*outside the grid"
    --scenario cr1 --out ${_bad} --dem ${_olinda} --dem-centre-m 288800 9117000)
  # The scale scenario: a 4 x 10 block through iso_adjust (sigma0, check points at the noise level).
  add_test(NAME "example: iso_adjust runs an iso_simulate block of 4 x 10 images"
    COMMAND ${CMAKE_COMMAND} -DSIMULATE=$<TARGET_FILE:iso_simulate> -DADJUST=$<TARGET_FILE:iso_adjust>
            -DSTRIPS=4 -DIMAGES=10 -DOUT=${CMAKE_CURRENT_BINARY_DIR}/block_4x10
            -P ${CMAKE_CURRENT_SOURCE_DIR}/check_block.cmake)
  set_tests_properties("example: iso_adjust runs an iso_simulate block of 4 x 10 images" PROPERTIES TIMEOUT 300)
  iso_simulate_bad("rejects --strips with another scenario"
    "iso_simulate: option --strips: value '4' is only for --scenario block \\(not 'cr1'\\)"
    --scenario cr1 --out ${_bad} --strips 4)
  iso_simulate_bad("rejects --images-per-strip with another scenario"
    "iso_simulate: option --images-per-strip: value '12' is only for --scenario block \\(not 'fw2'\\)"
    --scenario fw2 --out ${_bad} --images-per-strip 12)
  iso_simulate_bad("requires --strips with block"
    "iso_simulate: missing required option --strips S for --scenario block"
    --scenario block --out ${_bad} --images-per-strip 12)
  iso_simulate_bad("requires --images-per-strip with block"
    "iso_simulate: missing required option --images-per-strip K for --scenario block"
    --scenario block --out ${_bad} --strips 4)
  iso_simulate_bad("rejects --strips 1"
    "iso_simulate: option --strips: value '1' out of range \\[2, 6666\\]"
    --scenario block --out ${_bad} --strips 1 --images-per-strip 12)
  iso_simulate_bad("rejects a non-integer --images-per-strip"
    "iso_simulate: option --images-per-strip: value '12.5' is not an integer"
    --scenario block --out ${_bad} --strips 4 --images-per-strip 12.5)
  iso_simulate_bad("rejects --images-per-strip 2"
    "iso_simulate: option --images-per-strip: value '2' out of range \\[3, 10000\\]"
    --scenario block --out ${_bad} --strips 4 --images-per-strip 2)
  iso_simulate_bad("rejects a block of more than 20000 images"
    "iso_simulate: options --strips 200 --images-per-strip 101: block scenario: strips x images_per_strip = 200 x 101 = 20200 images is above the limit of 20000"
    --scenario block --out ${_bad} --strips 200 --images-per-strip 101)
  iso_simulate_bad("rejects an unknown --camera"
    "iso_simulate: option --camera: value 'fisheye624' is not a camera model" --scenario cr1 --out ${_bad} --camera fisheye624)
endif()
