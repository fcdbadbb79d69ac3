# CTest driver: iso_simulate writes a project with an injected delay, iso_adjust adjusts it (the
# written project uses method IV) and writes its JSON report; the recovered parameter delay_s must be
# free and lie in [LOW, HIGH] s (if(LESS/GREATER) compare as floating-point numbers).
# Variables: SIMULATE, ADJUST (programs), SCENARIO, DELAY_MS, LOW, HIGH, OUT (work folder).
file(REMOVE_RECURSE "${OUT}")
execute_process(COMMAND "${SIMULATE}" --scenario "${SCENARIO}" --out "${OUT}/project" --delay-ms "${DELAY_MS}"
                RESULT_VARIABLE rc OUTPUT_VARIABLE so ERROR_VARIABLE se)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "iso_simulate failed (${rc}):\n${so}${se}")
endif()
message(STATUS "${so}")
execute_process(COMMAND "${ADJUST}" "${OUT}/project/project.json" --quiet --json "${OUT}/report.json"
                RESULT_VARIABLE rc OUTPUT_VARIABLE ao ERROR_VARIABLE ae)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "iso_adjust failed (${rc}):\n${ao}${ae}")
endif()
file(READ "${OUT}/report.json" json)
string(JSON free GET "${json}" parameters delay_s free)
string(JSON value GET "${json}" parameters delay_s value)
string(JSON sigma GET "${json}" parameters delay_s sigma)
if(NOT free)
  message(FATAL_ERROR "delay_s is not a free parameter of the adjustment (method of the written project?)")
endif()
message(STATUS "recovered delay_s = ${value} s (sigma ${sigma} s), injected ${DELAY_MS} ms, accepted [${LOW}, ${HIGH}] s")
if(value LESS LOW OR value GREATER HIGH)
  message(FATAL_ERROR "recovered delay_s = ${value} s outside [${LOW}, ${HIGH}] s")
endif()
