# iso_simulate: a simulated block with known truth written as an iso project (module simulation +
# io::write_project). CTest: the cr1 scenario with a 6.2 ms delay, and bad arguments (exit code 1,
# one-line message naming the option and the value).
iso_add_example(iso_simulate iso_simulate.cpp LIBS iso::io iso::simulation
  ARGS --scenario cr1 --out ${CMAKE_CURRENT_BINARY_DIR}/cr1_project --delay-ms 6.2)
if(ISO_BUILD_TESTS)
  add_test(NAME "example: iso_simulate rejects non-numeric --delay-ms"
    COMMAND iso_simulate --scenario cr1 --out ${CMAKE_CURRENT_BINARY_DIR}/bad_project --delay-ms 6.2ms)
  set_tests_properties("example: iso_simulate rejects non-numeric --delay-ms" PROPERTIES
    PASS_REGULAR_EXPRESSION "iso_simulate: option --delay-ms: value '6\\.2ms' is not a finite number")
  add_test(NAME "example: iso_simulate rejects a negative --seed"
    COMMAND iso_simulate --scenario cr1 --out ${CMAKE_CURRENT_BINARY_DIR}/bad_project --seed -3)
  set_tests_properties("example: iso_simulate rejects a negative --seed" PROPERTIES
    PASS_REGULAR_EXPRESSION "iso_simulate: option --seed: value '-3' out of range \\[0, 4294967295\\]")
  add_test(NAME "example: iso_simulate rejects an unknown option"
    COMMAND iso_simulate --scenario cr1 --out ${CMAKE_CURRENT_BINARY_DIR}/bad_project --wind 3)
  set_tests_properties("example: iso_simulate rejects an unknown option" PROPERTIES
    PASS_REGULAR_EXPRESSION "iso_simulate: unknown option '--wind'")
  add_test(NAME "example: iso_simulate fails with exit code 1 on |delay| > 1000 ms"
    COMMAND iso_simulate --scenario cr1 --out ${CMAKE_CURRENT_BINARY_DIR}/bad_project --delay-ms 1500)
  set_tests_properties("example: iso_simulate fails with exit code 1 on |delay| > 1000 ms" PROPERTIES WILL_FAIL ON)
endif()
