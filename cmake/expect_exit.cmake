# cmake "-DCMD=program|arg1|arg2" -DEXPECT_RC=<n> -DEXPECT_REGEX=<regex> -P expect_exit.cmake
# Runs CMD and fails unless its exit code is EXPECT_RC and its stdout+stderr match EXPECT_REGEX
# (CTest alone checks either the exit code or a regular expression, not both).
# Optional -DREQUIRE_FILE=<path>: when it does not exist (the shared data is absent), prints
# "SKIPPED: ..." and returns; the test sets SKIP_REGULAR_EXPRESSION "SKIPPED:" to be reported as skipped.
if(DEFINED REQUIRE_FILE AND NOT EXISTS "${REQUIRE_FILE}")
  message("SKIPPED: ${REQUIRE_FILE} not found (configure with -DISO_DATA_DIR=.../shared/data)")
  return()
endif()
string(REPLACE "|" ";" CMD "${CMD}")  # '|' separates the arguments (';' would be split by add_test)
execute_process(COMMAND ${CMD} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
set(all "${out}${err}")
if(NOT "${rc}" STREQUAL "${EXPECT_RC}")
  message(FATAL_ERROR "exit code ${rc}, expected ${EXPECT_RC}; output:\n${all}")
endif()
if(NOT all MATCHES "${EXPECT_REGEX}")
  message(FATAL_ERROR "output does not match '${EXPECT_REGEX}':\n${all}")
endif()
message(STATUS "exit ${rc} as expected: ${all}")
