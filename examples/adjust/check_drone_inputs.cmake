# CTest driver: iso_adjust on the io fixture block with its GNSS/IMU input in each format
# (tests/io/data/drone: iso's table, senseFly geoinfo, ODM geo.txt, exiftool -n -csv DJI; written from
# the fixture by tests/io/drone_metadata_test.cpp, which also compares every estimate to 1e-6). Each
# run must succeed and print the same adjustment line (sigma0 to 4 decimals, redundancy, rejections,
# check points) as the run on iso's table, and its JSON report the same sigma0 to 1e-6 relative.
# Variables: ADJUST (program), DIR (the projects), OUT (work folder).
file(REMOVE_RECURSE "${OUT}")
set(reference "")
set(reference_sigma0 "")
foreach(format iso sensefly odm_geo exiftool_dji)
  execute_process(COMMAND "${ADJUST}" "${DIR}/project_${format}.json" --quiet --json "${OUT}/${format}.json"
                  RESULT_VARIABLE rc OUTPUT_VARIABLE so ERROR_VARIABLE se)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "iso_adjust on project_${format}.json failed (${rc}):\n${so}${se}")
  endif()
  if(NOT se MATCHES "sigma0 [0-9.]+, redundancy [0-9]+, [0-9]+ rejected, [0-9]+ check points")
    message(FATAL_ERROR "no adjustment line in the output of project_${format}.json:\n${se}")
  endif()
  set(line "${CMAKE_MATCH_0}")
  file(READ "${OUT}/${format}.json" json)
  string(JSON sigma0 GET "${json}" sigma0)
  message(STATUS "${format}: ${line} (sigma0 ${sigma0})")
  if(format STREQUAL "iso")
    set(reference "${line}")
    set(reference_sigma0 "${sigma0}")
    continue()
  endif()
  if(NOT line STREQUAL reference)
    message(FATAL_ERROR "${format}: '${line}' differs from the iso table's '${reference}'")
  endif()
  # |sigma0 - reference| <= 1e-6 sigma0, with CMake's floating-point comparisons: the reference
  # scaled by (1 +- 1e-6) is formed as text (sigma0 is a plain decimal in (0, 100)).
  if(NOT reference_sigma0 MATCHES "^[0-9]+\\.[0-9]+$")
    message(FATAL_ERROR "unexpected sigma0 text '${reference_sigma0}'")
  endif()
  string(REGEX REPLACE "^([0-9]+)\\.([0-9]+)$" "\\1" int_part "${reference_sigma0}")
  string(REGEX REPLACE "^([0-9]+)\\.([0-9]+)$" "\\2" frac_part "${reference_sigma0}")
  string(SUBSTRING "${frac_part}000000000" 0 9 frac9)  # reference in units of 1e-9
  math(EXPR ref_n "${int_part} * 1000000000 + 1${frac9} - 1000000000")
  math(EXPR tol_n "${ref_n} / 1000000 + 1")
  math(EXPR low_n "${ref_n} - ${tol_n}")
  math(EXPR high_n "${ref_n} + ${tol_n}")
  foreach(bound low high)
    math(EXPR i "${${bound}_n} / 1000000000")
    math(EXPR f "${${bound}_n} % 1000000000 + 1000000000")
    string(SUBSTRING "${f}" 1 9 f)
    set(${bound} "${i}.${f}")
  endforeach()
  if(sigma0 LESS low OR sigma0 GREATER high)
    message(FATAL_ERROR "${format}: sigma0 ${sigma0} differs from the iso table's ${reference_sigma0} by more than 1e-6 relative")
  endif()
endforeach()
