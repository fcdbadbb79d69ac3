# Examples of module solve: BAL adjustment with each backend, a resection with its covariance, and
# the iso_bal command-line tool (benchmark driver for bench/bal_table.sh).
set(_solve_libs iso::iso)
set(_solve_defs "")
if(TARGET iso::ceres)
  list(APPEND _solve_libs iso::ceres)
  set(_solve_defs ISO_EXAMPLE_HAVE_CERES=1)
endif()
iso_add_example(iso_solve_bal_backends bal_backends.cpp LIBS ${_solve_libs})
iso_add_example(iso_solve_resection resection.cpp LIBS iso::iso)
iso_add_example(iso_bal iso_bal.cpp LIBS ${_solve_libs} ARGS --max-iterations 5 --json)
if(ISO_BUILD_TESTS)
  # Bad options are usage errors: exit 2 with a message naming the option and the value.
  foreach(bad "--threads|abc|--threads expects an integer in .1, 256., got 'abc'"
              "--threads|0|--threads expects an integer in .1, 256., got '0'"
              "--max-iterations|12x|--max-iterations expects an integer in .0, 100000., got '12x'"
              "--linear|cholesky|--linear expects dense-schur, sparse-schur or pcg-schur, got 'cholesky'"
              "--backend|g2o|--backend expects iso or ceres, got 'g2o'")
    string(REPLACE "|" ";" parts "${bad}")
    list(GET parts 0 _opt)
    list(GET parts 1 _val)
    list(GET parts 2 _regex)
    add_test(NAME "example: iso_bal rejects ${_opt} ${_val}"
      COMMAND "${CMAKE_COMMAND}" "-DCMD=$<TARGET_FILE:iso_bal>|${_opt}|${_val}" -DEXPECT_RC=2
              "-DEXPECT_REGEX=${_regex}" -P "${PROJECT_SOURCE_DIR}/cmake/expect_exit.cmake")
  endforeach()
endif()
foreach(t iso_solve_bal_backends iso_bal)
  if(_solve_defs)
    target_compile_definitions(${t} PRIVATE ${_solve_defs})
  endif()
endforeach()
