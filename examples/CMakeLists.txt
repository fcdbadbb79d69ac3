# Examples: one tiny program per method, each registered as a CTest smoke test.

# One precompiled header for all programs (Eigen and the method/simulation facades: ~10 s of parsing
# per program otherwise). Reusing it needs the same compile definitions everywhere, so every program
# that uses it also links iso_example_flags. The sources still include what they use: build with
# -DISO_EXAMPLE_PCH=OFF to check that they compile without it.
option(ISO_EXAMPLE_PCH "Precompile Eigen and the method/simulation facades once for all examples" ON)
add_library(iso_example_flags INTERFACE)
target_link_libraries(iso_example_flags INTERFACE iso::iso iso::planning iso_solve_instances)
if(ISO_EXAMPLE_PCH)
  file(WRITE "${CMAKE_CURRENT_BINARY_DIR}/iso_example_pch.cpp" "// anchor of the examples' precompiled header\n")
  add_library(iso_example_pch OBJECT "${CMAKE_CURRENT_BINARY_DIR}/iso_example_pch.cpp")
  target_link_libraries(iso_example_pch PRIVATE iso_example_flags)
  target_precompile_headers(iso_example_pch PRIVATE <Eigen/Dense> <iso/method.hpp> <iso/simulation.hpp>)
endif()
# iso_example_use_pch(<target>): the shared precompiled header (not for programs linking Ceres,
# whose glog definitions differ).
function(iso_example_use_pch target)
  target_link_libraries(${target} PRIVATE iso_example_flags)
  if(ISO_EXAMPLE_PCH)
    target_precompile_headers(${target} REUSE_FROM iso_example_pch)
  endif()
endfunction()

# iso_add_example(<name> <source> [LIBS ...] [ARGS ...])
function(iso_add_example name source)
  cmake_parse_arguments(E "" "" "LIBS;ARGS" ${ARGN})
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE ${E_LIBS} iso_solve_instances)  # engine compiled once
  if(NOT "iso::ceres" IN_LIST E_LIBS)
    iso_example_use_pch(${name})
  endif()
  if(ISO_BUILD_TESTS)
    add_test(NAME "example: ${name}" COMMAND ${name} ${E_ARGS})
  endif()
endfunction()

add_subdirectory(common)
add_subdirectory(adjust)
add_subdirectory(convert)
add_subdirectory(camera)
add_subdirectory(frames)
add_subdirectory(calibration)
add_subdirectory(orientation)
add_subdirectory(solve)
add_subdirectory(planning)
add_subdirectory(simulation)
