# cmake "-DCMD=program|arg1|arg2" -DEXPECT_RC=<n> -DEXPECT_REGEX=<regex> -P expect_exit.cmake
# Runs CMD and fails unless its exit code is EXPECT_RC and its stdout+stderr match EXPECT_REGEX
# (CTest alone checks either the exit code or a regular expression, not both).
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
