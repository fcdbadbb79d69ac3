# Builds tests/install (ISO_CONSUMER_MODE=orient: one TU calling orient, linked with the installed
# iso::instances) against the staging prefix, prints the compile time of that TU, runs it.
# Usage: cmake -DSRC=<tests/install> -DBIN=<dir> -DPREFIX=<prefix> -DCXX=<compiler> -DFLAGS=<flags>
#        -DGENERATOR=<gen> -P timed_consumer.cmake
# No timing assertion (CI machines differ): the number is printed for docs/engineering.md.
file(REMOVE_RECURSE "${BIN}")
execute_process(COMMAND "${CMAKE_COMMAND}" -S "${SRC}" -B "${BIN}" -G "${GENERATOR}" "-DCMAKE_CXX_COMPILER=${CXX}"
                        "-DCMAKE_CXX_FLAGS=${FLAGS}" -DCMAKE_BUILD_TYPE=Release "-DCMAKE_CXX_FLAGS_RELEASE=-O2 -DNDEBUG"
                        "-DCMAKE_PREFIX_PATH=${PREFIX}" -DISO_CONSUMER_MODE=orient
                RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "configuring the orient consumer failed (${rc})")
endif()
string(TIMESTAMP t0 "%s")
execute_process(COMMAND "${CMAKE_COMMAND}" --build "${BIN}" RESULT_VARIABLE rc)
string(TIMESTAMP t1 "%s")
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "building the orient consumer failed (${rc})")
endif()
math(EXPR seconds "${t1} - ${t0}")
message(STATUS "orient consumer (one TU: method + solve facades, orient and Adjustment, -O2, iso::instances) compiled and linked in ${seconds} s")
execute_process(COMMAND "${BIN}/iso_orient_consumer" RESULT_VARIABLE rc OUTPUT_VARIABLE out)
message(STATUS "${out}")
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "the orient consumer failed (exit ${rc})")
endif()
