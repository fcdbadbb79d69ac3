cmake_minimum_required(VERSION 3.24)
project(iso VERSION 0.1.0 DESCRIPTION "Integrated sensor orientation: header-only C++17 templates" LANGUAGES CXX)

list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")
include(IsoModule)

if(CMAKE_CURRENT_SOURCE_DIR STREQUAL CMAKE_SOURCE_DIR)
  set(_iso_top ON)
else()
  set(_iso_top OFF)
endif()
option(ISO_BUILD_TESTS "Build the iso tests" ${_iso_top})
option(ISO_BUILD_BENCH "Build the iso benchmarks (needs Google Benchmark)" ${_iso_top})
option(ISO_BUILD_EXAMPLES "Build the iso examples and command-line tools" ${_iso_top})
option(ISO_INSTALL "Generate the install rules" ${_iso_top})
set(ISO_WITH_CERES "AUTO" CACHE STRING "Build the optional iso::ceres backend module: AUTO, ON or OFF")
set_property(CACHE ISO_WITH_CERES PROPERTY STRINGS AUTO ON OFF)

option(ISO_CHECK_HEADERS "Test that every public header compiles on its own (with the tests)" ${ISO_BUILD_TESTS})
if(ISO_BUILD_TESTS AND ISO_CHECK_HEADERS)
  # Every public header gets a verify target compiling it alone (test "headers: ...").
  set(CMAKE_VERIFY_INTERFACE_HEADER_SETS ON)
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(GeographicLib REQUIRED)
find_package(nlohmann_json 3 REQUIRED)  # project files and JSON reports (modules io, report)

set(ISO_HAVE_CERES OFF)
if(NOT ISO_WITH_CERES STREQUAL "OFF")
  if(ISO_WITH_CERES STREQUAL "ON")
    find_package(Ceres REQUIRED)
  else()
    find_package(Ceres QUIET)
  endif()
  if(Ceres_FOUND)
    set(ISO_HAVE_CERES ON)
  endif()
endif()
message(STATUS "iso: Ceres backend module iso::ceres: ${ISO_HAVE_CERES}")

# ---- The module DAG (DESIGN.md section 2): the single place where it is declared. ---------------
iso_add_module(core LINK Eigen3::Eigen)
iso_add_module(lie         DEPENDS core)
iso_add_module(camera      DEPENDS core)
iso_add_module(geodesy     DEPENDS core lie THIRD_PARTY GeographicLib LINK GeographicLib::GeographicLib)
iso_add_module(solve       DEPENDS core lie THIRD_PARTY sys immintrin.h)
iso_add_module(trajectory  DEPENDS core lie)
iso_add_module(frames      DEPENDS core lie geodesy)
iso_add_module(observation DEPENDS core lie camera frames trajectory)
iso_add_module(method      DEPENDS core lie camera geodesy solve trajectory frames observation)
iso_add_module(imu         DEPENDS core lie solve)
iso_add_module(simulation  DEPENDS core lie camera geodesy solve trajectory frames observation method imu)
iso_add_module(planning    DEPENDS core lie camera geodesy frames method simulation)
iso_add_module(io          DEPENDS core lie camera geodesy solve trajectory frames observation method imu simulation
                           THIRD_PARTY nlohmann LINK nlohmann_json::nlohmann_json)
iso_add_module(report      DEPENDS core lie camera geodesy solve trajectory frames observation method imu simulation planning io
                           THIRD_PARTY nlohmann LINK nlohmann_json::nlohmann_json)
if(ISO_HAVE_CERES)
  iso_add_module(ceres     DEPENDS core lie solve THIRD_PARTY ceres LINK Ceres::ceres)
else()
  set_property(GLOBAL APPEND PROPERTY ISO_MODULE_TABLE "ceres|core,lie,solve|ceres")
endif()
iso_write_module_table()

# ---- Optional CHOLMOD (SuiteSparse) for the sparse reduced camera system. -------------------------
# With ISO_WITH_CHOLMOD (default ON when cholmod.h and libcholmod are found), iso::solve defines
# ISO_HAVE_CHOLMOD and factorises a sparse reduced system with CHOLMOD's supernodal Cholesky
# (Eigen/CholmodSupport); without it, Eigen's SimplicialLDLT (header-only). Build tree only: an
# installed iso stays header-only (a consumer may define ISO_HAVE_CHOLMOD and link CHOLMOD itself).
find_path(ISO_CHOLMOD_INCLUDE_DIR cholmod.h PATH_SUFFIXES suitesparse)
find_library(ISO_CHOLMOD_LIBRARY cholmod)
if(ISO_CHOLMOD_INCLUDE_DIR AND ISO_CHOLMOD_LIBRARY)
  set(_iso_cholmod_found ON)
else()
  set(_iso_cholmod_found OFF)
endif()
option(ISO_WITH_CHOLMOD "Factorise sparse reduced systems with SuiteSparse CHOLMOD (defines ISO_HAVE_CHOLMOD)" ${_iso_cholmod_found})
set(ISO_HAVE_CHOLMOD OFF)
if(ISO_WITH_CHOLMOD AND TARGET iso_solve)
  if(NOT _iso_cholmod_found)
    message(FATAL_ERROR "ISO_WITH_CHOLMOD=ON but cholmod.h / libcholmod were not found "
                        "(ISO_CHOLMOD_INCLUDE_DIR='${ISO_CHOLMOD_INCLUDE_DIR}', ISO_CHOLMOD_LIBRARY='${ISO_CHOLMOD_LIBRARY}')")
  endif()
  set(ISO_HAVE_CHOLMOD ON)
  target_compile_definitions(iso_solve INTERFACE "$<BUILD_INTERFACE:ISO_HAVE_CHOLMOD=1>")
  target_include_directories(iso_solve SYSTEM INTERFACE "$<BUILD_INTERFACE:${ISO_CHOLMOD_INCLUDE_DIR}>")
  target_link_libraries(iso_solve INTERFACE "$<BUILD_INTERFACE:${ISO_CHOLMOD_LIBRARY}>")
endif()
message(STATUS "iso: CHOLMOD for the sparse reduced system: ${ISO_HAVE_CHOLMOD}")

# ---- The engines compiled once (include/iso/method/instantiate.hpp, which includes solve's). ------
# iso_instances holds the explicit instantiations of the solve engine (iteration loop, Schur
# elimination, factorisations, covariances, statistics, snooping, datum) and of the method layer's
# adjustment engine (every observation type of every camera model, the stochastic output, the
# reports; one for all backends through method::AnyBackend). Everything that links it sees
# `extern template` declarations (ISO_SOLVE_EXTERN_TEMPLATES, ISO_METHOD_EXTERN_TEMPLATES) and
# does not compile them again: iso's tests, examples and benchmarks, and, installed as the opt-in
# component iso::instances, an integrator's program (docs/engineering.md has the measured times).
# The header-only targets are unchanged: without iso::instances every TU instantiates what it calls.
option(ISO_EXTERN_TEMPLATES "Compile the engines once (library iso_instances) for iso's programs and the install" ON)
if(ISO_EXTERN_TEMPLATES AND (ISO_BUILD_TESTS OR ISO_BUILD_EXAMPLES OR ISO_BUILD_BENCH OR ISO_INSTALL))
  file(CONFIGURE OUTPUT "${PROJECT_BINARY_DIR}/iso_instances.cpp"
       CONTENT "// generated: the one explicit instantiation of the engines\n#include <iso/method/instantiate.hpp>\n")
  add_library(iso_instances STATIC "${PROJECT_BINARY_DIR}/iso_instances.cpp")
  add_library(iso::instances ALIAS iso_instances)
  set_target_properties(iso_instances PROPERTIES EXPORT_NAME instances POSITION_INDEPENDENT_CODE ON)
  target_link_libraries(iso_instances PUBLIC iso::method)
  target_compile_definitions(iso_instances PUBLIC ISO_SOLVE_EXTERN_TEMPLATES ISO_METHOD_EXTERN_TEMPLATES)
  if(ISO_HAVE_CHOLMOD)
    # the installed library was compiled with CHOLMOD: its users see the same declarations and link it
    target_compile_definitions(iso_instances INTERFACE "$<INSTALL_INTERFACE:ISO_HAVE_CHOLMOD=1>")
    target_include_directories(iso_instances SYSTEM INTERFACE "$<INSTALL_INTERFACE:${ISO_CHOLMOD_INCLUDE_DIR}>")
    target_link_libraries(iso_instances PUBLIC "$<INSTALL_INTERFACE:${ISO_CHOLMOD_LIBRARY}>")
  endif()
else()
  add_library(iso_instances INTERFACE)
endif()

# Umbrella target iso::iso (every module but the optional ceres backend) and its header iso/iso.hpp.
add_library(iso_iso INTERFACE)
add_library(iso::iso ALIAS iso_iso)
set_target_properties(iso_iso PROPERTIES EXPORT_NAME iso)
target_sources(iso_iso INTERFACE FILE_SET HEADERS BASE_DIRS "${PROJECT_SOURCE_DIR}/include"
  FILES "${PROJECT_SOURCE_DIR}/include/iso/iso.hpp")
foreach(m IN LISTS ISO_MODULES)
  if(m AND NOT m STREQUAL "ceres")
    target_link_libraries(iso_iso INTERFACE iso::${m})
  endif()
endforeach()

# ---- Install: headers, isoTargets (+ isoCeresTargets), isoConfig, version file, finder. ------------
if(ISO_INSTALL)
  include(GNUInstallDirs)
  include(CMakePackageConfigHelpers)
  set(ISO_CMAKE_DIR "${CMAKE_INSTALL_DATADIR}/iso/cmake")
  set(_core_targets iso_iso)
  foreach(m IN LISTS ISO_MODULES)
    if(m AND NOT m STREQUAL "ceres")
      list(APPEND _core_targets iso_${m})
    endif()
  endforeach()
  install(TARGETS ${_core_targets} EXPORT isoTargets FILE_SET HEADERS DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}
          FILE_SET instances DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
  install(EXPORT isoTargets NAMESPACE iso:: DESTINATION ${ISO_CMAKE_DIR})
  if(ISO_EXTERN_TEMPLATES)
    # opt-in component: find_package(iso COMPONENTS instances), link iso::instances
    install(TARGETS iso_instances EXPORT isoInstancesTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
    install(EXPORT isoInstancesTargets NAMESPACE iso:: DESTINATION ${ISO_CMAKE_DIR})
  endif()
  if(ISO_HAVE_CERES AND TARGET iso_ceres)
    install(TARGETS iso_ceres EXPORT isoCeresTargets FILE_SET HEADERS DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
    install(EXPORT isoCeresTargets NAMESPACE iso:: DESTINATION ${ISO_CMAKE_DIR})
  endif()
  configure_package_config_file(cmake/isoConfig.cmake.in "${PROJECT_BINARY_DIR}/isoConfig.cmake"
    INSTALL_DESTINATION ${ISO_CMAKE_DIR})
  write_basic_package_version_file("${PROJECT_BINARY_DIR}/isoConfigVersion.cmake"
    COMPATIBILITY SameMinorVersion ARCH_INDEPENDENT)
  install(FILES "${PROJECT_BINARY_DIR}/isoConfig.cmake" "${PROJECT_BINARY_DIR}/isoConfigVersion.cmake"
    cmake/FindGeographicLib.cmake DESTINATION ${ISO_CMAKE_DIR})
  install(FILES LICENSE README.md DESTINATION ${CMAKE_INSTALL_DATADIR}/doc/iso)
endif()

# ---- Data for tests (never committed; CI has ../shared beside the clone). ------------------------
if(EXISTS "${PROJECT_SOURCE_DIR}/../shared/data")
  get_filename_component(_iso_default_data "${PROJECT_SOURCE_DIR}/../shared/data" ABSOLUTE)
else()
  set(_iso_default_data "")
endif()
set(ISO_DATA_DIR "${_iso_default_data}" CACHE PATH "Folder with the shared reference data (tests that need it are SKIPPED without it)")

if(ISO_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(ISO_BUILD_EXAMPLES)
  if(ISO_BUILD_TESTS)
    enable_testing()
  endif()
  add_subdirectory(examples)
endif()
if(ISO_BUILD_BENCH)
  find_package(benchmark QUIET)
  if(benchmark_FOUND)
    add_subdirectory(bench)
  else()
    message(STATUS "iso: Google Benchmark not found, bench/ is not built")
  endif()
endif()
