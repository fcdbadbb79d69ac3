# iso_convert: CRS conversion command (cs2cs-like), see iso_convert.cpp.
iso_add_example(iso_convert iso_convert.cpp LIBS iso::geodesy Eigen3::Eigen
  ARGS --from EPSG:4326 --to EPSG:2056 "${CMAKE_CURRENT_SOURCE_DIR}/sample_points_wgs84.txt")
if(ISO_BUILD_TESTS)
  foreach(case good bad)
    add_test(NAME "convert: iso_convert ${case} input"
      COMMAND "${CMAKE_COMMAND}" "-DEXE=$<TARGET_FILE:iso_convert>" "-DWORK=${CMAKE_CURRENT_BINARY_DIR}/check_${case}"
              -DCASE=${case} -P "${CMAKE_CURRENT_SOURCE_DIR}/check_convert.cmake")
  endforeach()
endif()
