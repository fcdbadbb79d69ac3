# CTest driver for iso_convert (no shell): runs the command on generated input and checks stdout,
# stderr and the exit status. Variables: EXE (the iso_convert executable), WORK (scratch folder),
# CASE (good | bad).
if(NOT EXE OR NOT WORK OR NOT CASE)
  message(FATAL_ERROR "check_convert.cmake needs -DEXE=... -DWORK=... -DCASE=...")
endif()
file(MAKE_DIRECTORY "${WORK}")

function(expect_match text regex what)
  if(NOT text MATCHES "${regex}")
    message(FATAL_ERROR "iso_convert ${what}: expected a match of '${regex}' in:\n${text}")
  endif()
endfunction()

if(CASE STREQUAL "good")
  # Known values (PROJ 9.1.1 cs2cs and GeographicLib CartConvert): Zurich ETH 47.376887 8.547670 450
  # -> ECEF 4279189.9915 643169.4831 4670570.8044; swisstopo example 46.044130556 8.730497222 650.6
  # -> LV95 2700000.0096 1100000.0223.
  file(WRITE "${WORK}/good.txt" "47.376887 8.547670 450.0\n")
  execute_process(COMMAND "${EXE}" --from EPSG:4326 --to EPSG:4978 INPUT_FILE "${WORK}/good.txt"
                  OUTPUT_VARIABLE out ERROR_VARIABLE err RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "iso_convert exited with ${rc}: ${err}")
  endif()
  expect_match("${out}" "^4279189\\.9915\t643169\\.4831 4670570\\.8044\n$" "ECEF")
  file(WRITE "${WORK}/good_lv95.txt" "46.044130556 8.730497222 650.60 swisstopo\n")
  execute_process(COMMAND "${EXE}" --from EPSG:4326 --to EPSG:2056 "${WORK}/good_lv95.txt"
                  OUTPUT_VARIABLE out ERROR_VARIABLE err RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "iso_convert exited with ${rc}: ${err}")
  endif()
  expect_match("${out}" "^2700000\\.009[5-7]\t1100000\\.022[2-4] [0-9.]+ swisstopo\n$" "LV95")
  # And back: LV95 -> WGS 84 returns the input to 1e-9 deg.
  file(WRITE "${WORK}/good_back.txt" "${out}")
  execute_process(COMMAND "${EXE}" --from EPSG:2056 --to EPSG:4326 INPUT_FILE "${WORK}/good_back.txt"
                  OUTPUT_VARIABLE back ERROR_VARIABLE err RESULT_VARIABLE rc)
  expect_match("${back}" "^46\\.04413055[5-7]\t8\\.73049722[1-3] 650\\.6000 swisstopo\n$" "LV95 inverse")
elseif(CASE STREQUAL "bad")
  file(WRITE "${WORK}/bad.txt" "47.376887 8.547670 450.0\n47.3 abc 450\n91.5 8.0 0\n46.2 6.1 420\n")
  execute_process(COMMAND "${EXE}" --from EPSG:4326 --to EPSG:2056 INPUT_FILE "${WORK}/bad.txt"
                  OUTPUT_VARIABLE out ERROR_VARIABLE err RESULT_VARIABLE rc)
  if(rc EQUAL 0)
    message(FATAL_ERROR "iso_convert accepted bad lines (exit 0):\n${out}")
  endif()
  expect_match("${err}" "stdin:2:2: field 'y': not a number \\(value 'abc'\\)" "bad number")
  expect_match("${err}" "stdin:3: .*latitude 91\\.5 deg" "bad latitude")
  # Lines 1 and 4 are still converted, the bad ones keep their place as '*'.
  expect_match("${out}" "^2683754\\.73[0-9]+\t1247930\\.52[0-9]+ [0-9.]+\n\\*\t\\* \\*\n\\*\t\\* \\*\n2[0-9]+\\.[0-9]+\t1[0-9]+\\.[0-9]+ [0-9.]+\n$" "good lines")
  # Unknown CRS: usage error 2 with the code in the message.
  execute_process(COMMAND "${EXE}" --from EPSG:4326 --to EPSG:9999 INPUT_FILE "${WORK}/bad.txt"
                  OUTPUT_VARIABLE out ERROR_VARIABLE err RESULT_VARIABLE rc)
  if(NOT rc EQUAL 2)
    message(FATAL_ERROR "unknown CRS: expected exit 2, got ${rc}")
  endif()
  expect_match("${err}" "unknown CRS 'EPSG:9999'" "unknown CRS")
else()
  message(FATAL_ERROR "unknown CASE ${CASE}")
endif()
