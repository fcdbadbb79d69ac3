# iso_simulate: a simulated block with known truth written as an iso project (module simulation +
# io::write_project). CTest: the cr1 scenario with a 6.2 ms delay; fw1 with a 10 ms delay adjusted by
# iso_adjust (method IV), which must recover delay_s within 1 ms (Tab. 7.18: method IV recovers the
# injected delay to about 1 ms); bad arguments (exit code 1, one line naming the option and the value).
iso_add_example(iso_simulate iso_simulate.cpp LIBS iso::io iso::simulation
  ARGS --scenario cr1 --out ${CMAKE_CURRENT_BINARY_DIR}/cr1_project --delay-ms 6.2)
if(ISO_BUILD_TESTS)
  add_test(NAME "example: iso_adjust recovers the 10 ms delay of iso_simulate fw1"
    COMMAND ${CMAKE_COMMAND} -DSIMULATE=$<TARGET_FILE:iso_simulate> -DADJUST=$<TARGET_FILE:iso_adjust>
            -DSCENARIO=fw1 -DDELAY_MS=10 -DLOW=0.009 -DHIGH=0.011 -DOUT=${CMAKE_CURRENT_BINARY_DIR}/fw1_delay
            -P ${CMAKE_CURRENT_SOURCE_DIR}/check_delay.cmake)
  set_tests_properties("example: iso_adjust recovers the 10 ms delay of iso_simulate fw1" PROPERTIES TIMEOUT 300)
  # Each bad argument: exit code 1 and the message, both checked by cmake/expect_exit.cmake.
  function(iso_simulate_bad name regex)
    string(JOIN "|" _cmd "$<TARGET_FILE:iso_simulate>" ${ARGN})
    add_test(NAME "example: iso_simulate ${name}"
      COMMAND ${CMAKE_COMMAND} "-DCMD=${_cmd}" -DEXPECT_RC=1 "-DEXPECT_REGEX=${regex}"
              -P "${PROJECT_SOURCE_DIR}/cmake/expect_exit.cmake")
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
endif()
