# iso_add_module(<name> [DEPENDS <module>...] [THIRD_PARTY <include-prefix>...] [LINK <target>...])
#
# Declares module <name>: the INTERFACE target iso_<name> (alias iso::<name>) with a header file set
# holding include/iso/<name>.hpp and include/iso/<name>/**. DEPENDS lists the iso modules whose
# headers <name> may include directly; THIRD_PARTY the include prefixes of external libraries it may
# include (Eigen is allowed everywhere; a platform header without folder by its full name, e.g.
# immintrin.h); LINK the imported targets it needs.
# The declaration is the single source of truth of the module DAG: it is written to
# ${PROJECT_BINARY_DIR}/iso_modules.txt and read by the layering check (tests/support/layering_check).
# A module whose facade header does not exist yet is recorded but creates no target.

set(ISO_MODULES "" CACHE INTERNAL "declared iso modules with a facade")
set_property(GLOBAL PROPERTY ISO_MODULE_TABLE "")

function(iso_add_module name)
  cmake_parse_arguments(M "" "" "DEPENDS;THIRD_PARTY;LINK" ${ARGN})
  string(REPLACE ";" "," deps_csv "${M_DEPENDS}")
  string(REPLACE ";" "," tp_csv "${M_THIRD_PARTY}")
  set_property(GLOBAL APPEND PROPERTY ISO_MODULE_TABLE "${name}|${deps_csv}|${tp_csv}")

  set(root "${PROJECT_SOURCE_DIR}/include")
  if(NOT EXISTS "${root}/iso/${name}.hpp")
    return()
  endif()

  file(GLOB_RECURSE headers CONFIGURE_DEPENDS "${root}/iso/${name}/*.hpp")
  # Explicit-instantiation headers (instantiate.hpp) go to the file set "instances": installed like
  # the others but not compiled alone by the header check, because the build compiles each of them
  # anyway (iso_instances) and compiling the engine twice costs minutes.
  set(instances ${headers})
  list(FILTER headers EXCLUDE REGEX "/instantiate\\.hpp$")
  list(FILTER instances INCLUDE REGEX "/instantiate\\.hpp$")
  add_library(iso_${name} INTERFACE)
  add_library(iso::${name} ALIAS iso_${name})
  set_target_properties(iso_${name} PROPERTIES EXPORT_NAME ${name})
  target_sources(iso_${name} INTERFACE
    FILE_SET HEADERS BASE_DIRS "${root}" FILES "${root}/iso/${name}.hpp" ${headers})
  if(instances)
    target_sources(iso_${name} INTERFACE FILE_SET instances TYPE HEADERS BASE_DIRS "${root}" FILES ${instances})
    set_property(TARGET iso_${name} PROPERTY INTERFACE_HEADER_SETS_TO_VERIFY HEADERS)
  endif()
  target_compile_features(iso_${name} INTERFACE cxx_std_17)
  foreach(dep IN LISTS M_DEPENDS)
    # A dependency without a facade yet (module under construction) has no target to link.
    if(TARGET iso_${dep})
      target_link_libraries(iso_${name} INTERFACE iso::${dep})
    endif()
  endforeach()
  target_link_libraries(iso_${name} INTERFACE ${M_LINK})
  set(ISO_MODULES "${ISO_MODULES};${name}" CACHE INTERNAL "declared iso modules with a facade")
endfunction()

# Writes the module table for the layering check.
function(iso_write_module_table)
  get_property(table GLOBAL PROPERTY ISO_MODULE_TABLE)
  string(REPLACE ";" "\n" text "${table}")
  file(WRITE "${PROJECT_BINARY_DIR}/iso_modules.txt" "${text}\n")
endfunction()
