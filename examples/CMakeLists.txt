# Examples: one tiny program per method, each registered as a CTest smoke test.
# iso_add_example(<name> <source> [LIBS ...] [ARGS ...])
function(iso_add_example name source)
  cmake_parse_arguments(E "" "" "LIBS;ARGS" ${ARGN})
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE ${E_LIBS})
  if(ISO_BUILD_TESTS)
    add_test(NAME "example: ${name}" COMMAND ${name} ${E_ARGS})
  endif()
endfunction()

iso_add_example(iso_demo demo/iso_demo.cpp LIBS iso::iso)
