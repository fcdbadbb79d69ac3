# iso tests: one doctest executable per module (tests/<module>/*.cpp), one CTest entry per test case,
# plus the layering, self-contained-header and install/consumer checks.
find_package(doctest REQUIRED)
include(doctest)

add_library(iso_test_main OBJECT support/doctest_main.cpp)
target_link_libraries(iso_test_main PUBLIC doctest::doctest)

add_library(iso_test_support INTERFACE)
target_include_directories(iso_test_support INTERFACE "${CMAKE_CURRENT_SOURCE_DIR}/..")
target_link_libraries(iso_test_support INTERFACE doctest::doctest)
target_compile_definitions(iso_test_support INTERFACE "ISO_DATA_DIR=\"${ISO_DATA_DIR}\"")
if(ISO_HAVE_CERES)
  # Tests instantiate kernels with ceres::Jet (header-only part of Ceres) when it is available.
  target_link_libraries(iso_test_support INTERFACE Ceres::ceres)
  target_compile_definitions(iso_test_support INTERFACE ISO_TEST_HAVE_CERES=1)
endif()

# The one test instantiation of method::orient (LM + dense Schur), linked into every test program.
# With the examples, the tests reuse the programs' instantiation (examples/common) instead of
# compiling the same backend a second time.
if(ISO_BUILD_EXAMPLES)
  add_library(iso_test_orient STATIC support/orient_from_examples.cpp)
  target_link_libraries(iso_test_orient PUBLIC iso::method iso_test_support iso_example_orient iso_instances)
else()
  add_library(iso_test_orient STATIC support/orient.cpp)
  target_link_libraries(iso_test_orient PUBLIC iso::method iso_test_support iso_instances)
endif()

option(ISO_TEST_PCH "Precompile doctest, Eigen and the module facade for each test executable" ON)
set(ISO_TEST_UNITY_BATCH "4" CACHE STRING
  "Test TUs of a module compiled together (CMake unity build) per batch; 0 or 1 turns it off")

# iso_add_module_tests(<module>): builds tests/<module>/*.cpp into iso_<module>_tests.
function(iso_add_module_tests m)
  file(GLOB sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/${m}/*.cpp")
  if(NOT sources OR NOT TARGET iso_${m})
    return()
  endif()
  add_executable(iso_${m}_tests ${sources} $<TARGET_OBJECTS:iso_test_main>)
  # Tests may use any module (the layering rules bind headers, not tests).
  if(m STREQUAL "ceres")
    # The Ceres tests instantiate the engine in their own TU (no ISO_SOLVE_EXTERN_TEMPLATES): linked
    # with libceres, the shared engine instance crashed under ASan with mismatched Eigen
    # aligned_malloc/free (heap-buffer-overflow in ReducedSystemT::build; see docs/engineering.md).
    target_link_libraries(iso_${m}_tests PRIVATE iso::iso iso::${m} iso_test_support)
  else()
    # The engine compiled once (iso_instances) and the one orient instantiation.
    target_link_libraries(iso_${m}_tests PRIVATE iso::iso iso::${m} iso_test_support iso_test_orient iso_instances)
  endif()
  if(ISO_TEST_PCH AND NOT m STREQUAL "ceres")
    # Precompiled: doctest, Eigen and the module's facade. Every test TU of the module includes
    # most of it; parsing it once per executable instead of once per TU saves about a third of the
    # test build (the facades of method and io alone take ~10 s of parsing). Not for the ceres
    # tests: glog's CHECK would follow doctest's in the wrong order.
    target_precompile_headers(iso_${m}_tests PRIVATE <doctest/doctest.h> <Eigen/Dense> <iso/${m}.hpp>)
  endif()
  if(ISO_TEST_UNITY_BATCH GREATER 1)
    # Unity batches: a header-only library's inline functions (simulate(), the readers, resect_image,
    # Eigen's kernels) are compiled in every TU that calls them; compiling a module's test files
    # in batches of a few pays that once per batch. Test files keep their helpers in distinct
    # names (anonymous namespaces are shared inside a batch).
    set_target_properties(iso_${m}_tests PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE ${ISO_TEST_UNITY_BATCH})
  endif()
  doctest_discover_tests(iso_${m}_tests TEST_PREFIX "${m}/"
    PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 900 LABELS "${m}")
endfunction()

# Two translation units on purpose (same-named observation types in anonymous namespaces): never
# in one unity batch.
set_source_files_properties(solve/type_key_a_test.cpp solve/type_key_b_test.cpp
  PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)

foreach(m core lie camera geodesy solve trajectory frames observation method imu simulation planning io report ceres)
  iso_add_module_tests(${m})
endforeach()

# COLMAP's own program (Debian: apt-get install colmap) for the io tests that let it read iso's models
# and read what it writes (tests/io/colmap_program_test.cpp); those tests report SKIPPED without it.
find_program(ISO_COLMAP_EXECUTABLE colmap DOC "COLMAP command-line program for the io interoperability tests")
if(TARGET iso_io_tests)
  if(ISO_COLMAP_EXECUTABLE)
    target_compile_definitions(iso_io_tests PRIVATE "ISO_COLMAP_EXECUTABLE=\"${ISO_COLMAP_EXECUTABLE}\"")
  else()
    message(STATUS "iso: colmap not found, the COLMAP interoperability tests will be skipped")
  endif()
endif()

# ---- Module boundaries ----------------------------------------------------------------------------
add_executable(iso_layering_check support/layering_check.cpp)
add_test(NAME "layering: module DAG, detail/ privacy and third-party includes"
  COMMAND iso_layering_check "${PROJECT_BINARY_DIR}/iso_modules.txt" "${PROJECT_SOURCE_DIR}/include")
add_test(NAME "layering: the check catches the three deliberate violations of the fixture"
  COMMAND iso_layering_check "${CMAKE_CURRENT_SOURCE_DIR}/support/layering_fixture/modules.txt"
          "${CMAKE_CURRENT_SOURCE_DIR}/support/layering_fixture/include")
set_tests_properties("layering: the check catches the three deliberate violations of the fixture"
  PROPERTIES PASS_REGULAR_EXPRESSION "layering: 4 headers checked, 3 violations")

# (ISO_CHECK_HEADERS: on in the dev preset; the ASan preset turns it off, its C++20 coverage comes
# from the tests, which include every header.)
if(ISO_CHECK_HEADERS)
  # Every public header compiles on its own: CMake verify-interface-header-sets, one TU per header.
  add_test(NAME "headers: every public header compiles on its own"
    COMMAND "${CMAKE_COMMAND}" --build "${PROJECT_BINARY_DIR}" -j 2 --target all_verify_interface_header_sets)
  # The longest test (~190 headers, ~4 s of parsing each): COST makes CTest start it first, so the
  # short tests fill the other slot instead of waiting at the end.
  set_tests_properties("headers: every public header compiles on its own" PROPERTIES TIMEOUT 1800 COST 10000)
  add_test(NAME "headers: fixture with a non-self-contained header fails"
    COMMAND "${CMAKE_CTEST_COMMAND}" --build-and-test "${CMAKE_CURRENT_SOURCE_DIR}/support/header_fixture"
            "${CMAKE_CURRENT_BINARY_DIR}/header_fixture" --build-generator "${CMAKE_GENERATOR}"
            --build-target all_verify_interface_header_sets
            --build-options "-DCMAKE_CXX_COMPILER=${CMAKE_CXX_COMPILER}")
  set_tests_properties("headers: fixture with a non-self-contained header fails"
    PROPERTIES PASS_REGULAR_EXPRESSION "needs_vector.hpp[^\n]*error")
endif()

# ---- Install and consume ---------------------------------------------------------------------------
if(ISO_INSTALL)
  set(_prefix "${CMAKE_CURRENT_BINARY_DIR}/install-tree")
  add_test(NAME "install: cmake --install into a staging prefix"
    COMMAND "${CMAKE_COMMAND}" --install "${PROJECT_BINARY_DIR}" --prefix "${_prefix}")
  set_tests_properties("install: cmake --install into a staging prefix" PROPERTIES FIXTURES_SETUP iso_installed COST 5000)
  set(_common "-DCMAKE_CXX_COMPILER=${CMAKE_CXX_COMPILER}" "-DCMAKE_CXX_FLAGS=${CMAKE_CXX_FLAGS}")
  add_test(NAME "install: consumer builds with find_package(iso)"
    COMMAND "${CMAKE_CTEST_COMMAND}" --build-and-test "${CMAKE_CURRENT_SOURCE_DIR}/install"
            "${CMAKE_CURRENT_BINARY_DIR}/consumer-package" --build-generator "${CMAKE_GENERATOR}"
            --build-options ${_common} "-DCMAKE_PREFIX_PATH=${_prefix}" -DISO_CONSUMER_MODE=package
            --test-command iso_consumer)
  set_tests_properties("install: consumer builds with find_package(iso)" PROPERTIES FIXTURES_REQUIRED iso_installed
    PASS_REGULAR_EXPRESSION "iso consumer ok" COST 4000)
  if(ISO_HAVE_CERES)
    add_test(NAME "install: consumer builds with find_package(iso COMPONENTS ceres)"
      COMMAND "${CMAKE_CTEST_COMMAND}" --build-and-test "${CMAKE_CURRENT_SOURCE_DIR}/install"
              "${CMAKE_CURRENT_BINARY_DIR}/consumer-package-ceres" --build-generator "${CMAKE_GENERATOR}"
              --build-options ${_common} "-DCMAKE_PREFIX_PATH=${_prefix}" -DISO_CONSUMER_MODE=package
              -DISO_CONSUMER_WITH_CERES=ON --test-command iso_consumer)
    set_tests_properties("install: consumer builds with find_package(iso COMPONENTS ceres)" PROPERTIES
      FIXTURES_REQUIRED iso_installed PASS_REGULAR_EXPRESSION "iso consumer ok \\(ceres\\)" COST 4000)
  endif()
  if(ISO_EXTERN_TEMPLATES)
    add_test(NAME "install: one-TU orient consumer with iso::instances (compile time printed)"
      COMMAND "${CMAKE_COMMAND}" "-DSRC=${CMAKE_CURRENT_SOURCE_DIR}/install" "-DBIN=${CMAKE_CURRENT_BINARY_DIR}/consumer-orient"
              "-DPREFIX=${_prefix}" "-DCXX=${CMAKE_CXX_COMPILER}" "-DFLAGS=${CMAKE_CXX_FLAGS}" "-DGENERATOR=${CMAKE_GENERATOR}"
              -P "${CMAKE_CURRENT_SOURCE_DIR}/install/timed_consumer.cmake")
    set_tests_properties("install: one-TU orient consumer with iso::instances (compile time printed)" PROPERTIES
      FIXTURES_REQUIRED iso_installed PASS_REGULAR_EXPRESSION "iso orient consumer ok" COST 4000)
  endif()
  add_test(NAME "install: consumer builds with add_subdirectory(iso)"
    COMMAND "${CMAKE_CTEST_COMMAND}" --build-and-test "${CMAKE_CURRENT_SOURCE_DIR}/install"
            "${CMAKE_CURRENT_BINARY_DIR}/consumer-subdirectory" --build-generator "${CMAKE_GENERATOR}"
            --build-options ${_common} -DISO_CONSUMER_MODE=subdirectory "-DISO_SOURCE_DIR=${PROJECT_SOURCE_DIR}"
            --test-command iso_consumer)
  set_tests_properties("install: consumer builds with add_subdirectory(iso)" PROPERTIES PASS_REGULAR_EXPRESSION "iso consumer ok" COST 4000)
endif()
