# Micro-benchmarks (Google Benchmark): one iso_bench executable from bench/*_bench.cpp.
# Not CTest cases; CI builds it and runs a one-iteration smoke. Ratios against Ceres are measured
# in the same run (see README, Performance).
file(GLOB bench_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*_bench.cpp")
add_executable(iso_bench ${bench_sources})
target_link_libraries(iso_bench PRIVATE iso::iso iso_instances benchmark::benchmark benchmark::benchmark_main)
if(ISO_HAVE_CERES)
  target_link_libraries(iso_bench PRIVATE Ceres::ceres)
  target_compile_definitions(iso_bench PRIVATE ISO_BENCH_HAVE_CERES=1)
endif()
if(TARGET iso_example_orient)
  # The aerial benchmark times iso's orientation through the programs' backend instantiations.
  target_link_libraries(iso_bench PRIVATE iso_example_orient)
  target_compile_definitions(iso_bench PRIVATE ISO_BENCH_HAVE_EXAMPLE_ORIENT=1)
endif()
