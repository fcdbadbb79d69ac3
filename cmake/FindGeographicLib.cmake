# FindGeographicLib: locate GeographicLib (Debian's libgeographiclib-dev ships no CMake config).
# Result: imported target GeographicLib::GeographicLib, GeographicLib_FOUND, GeographicLib_VERSION.
# A config package, when one is installed (upstream builds), is preferred.

find_package(GeographicLib CONFIG QUIET NO_MODULE)
if(GeographicLib_FOUND AND TARGET GeographicLib::GeographicLib)
  return()
endif()

find_path(GeographicLib_INCLUDE_DIR NAMES GeographicLib/Config.h)
find_library(GeographicLib_LIBRARY NAMES GeographicLib Geographic)

if(GeographicLib_INCLUDE_DIR AND EXISTS "${GeographicLib_INCLUDE_DIR}/GeographicLib/Config.h")
  file(STRINGS "${GeographicLib_INCLUDE_DIR}/GeographicLib/Config.h" _gl_ver
       REGEX "^#define GEOGRAPHICLIB_VERSION_STRING")
  string(REGEX REPLACE ".*\"([0-9.]+)\".*" "\\1" GeographicLib_VERSION "${_gl_ver}")
endif()

include(FindPackageHandleStandardArgs)
find_package_handle_standard_args(GeographicLib
  REQUIRED_VARS GeographicLib_LIBRARY GeographicLib_INCLUDE_DIR
  VERSION_VAR GeographicLib_VERSION)

if(GeographicLib_FOUND AND NOT TARGET GeographicLib::GeographicLib)
  add_library(GeographicLib::GeographicLib UNKNOWN IMPORTED)
  set_target_properties(GeographicLib::GeographicLib PROPERTIES
    IMPORTED_LOCATION "${GeographicLib_LIBRARY}"
    INTERFACE_INCLUDE_DIRECTORIES "${GeographicLib_INCLUDE_DIR}")
endif()
mark_as_advanced(GeographicLib_INCLUDE_DIR GeographicLib_LIBRARY)
