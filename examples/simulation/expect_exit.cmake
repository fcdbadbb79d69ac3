# CTest driver: runs PROGRAM with ARGS (a ;-list), prints "exit code N: <stderr>" and fails unless the
# exit code is EXPECT_RC (the test's PASS_REGULAR_EXPRESSION then checks the printed message).
execute_process(COMMAND "${PROGRAM}" ${ARGS} RESULT_VARIABLE rc OUTPUT_VARIABLE so ERROR_VARIABLE se)
message("exit code ${rc}: ${se}${so}")
if(NOT rc EQUAL EXPECT_RC)
  message(FATAL_ERROR "expected exit code ${EXPECT_RC}, got ${rc}")
endif()
