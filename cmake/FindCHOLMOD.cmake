# FindCHOLMOD
# -----------
# Finds CHOLMOD from SuiteSparse (Debian's libsuitesparse-dev ships no CMake config and no .pc).
#
# Imported target:
#   CHOLMOD::CHOLMOD   cholmod + suitesparseconfig, include dir = the suitesparse folder
#                      (Eigen's CholmodSupport includes <cholmod.h> directly).
# Result variables:
#   CHOLMOD_FOUND, CHOLMOD_INCLUDE_DIR, CHOLMOD_LIBRARY, SUITESPARSE_CONFIG_LIBRARY, CHOLMOD_VERSION

find_path(CHOLMOD_INCLUDE_DIR cholmod.h PATH_SUFFIXES suitesparse)
find_library(CHOLMOD_LIBRARY cholmod)
find_library(SUITESPARSE_CONFIG_LIBRARY suitesparseconfig)

# SuiteSparse 5 keeps the version in cholmod_core.h, SuiteSparse 7 in cholmod.h.
foreach(_header cholmod.h cholmod_core.h)
  if(NOT CHOLMOD_VERSION AND CHOLMOD_INCLUDE_DIR AND EXISTS "${CHOLMOD_INCLUDE_DIR}/${_header}")
    file(STRINGS "${CHOLMOD_INCLUDE_DIR}/${_header}" _cholmod_version_lines
         REGEX "^#define CHOLMOD_(MAIN|SUB|SUBSUB)_VERSION[ \t]+[0-9]+")
    if(_cholmod_version_lines)
      foreach(_part MAIN SUB SUBSUB)
        string(REGEX REPLACE ".*#define CHOLMOD_${_part}_VERSION[ \t]+([0-9]+).*" "\\1"
               _cholmod_${_part} "${_cholmod_version_lines}")
      endforeach()
      set(CHOLMOD_VERSION "${_cholmod_MAIN}.${_cholmod_SUB}.${_cholmod_SUBSUB}")
    endif()
  endif()
endforeach()

include(FindPackageHandleStandardArgs)
find_package_handle_standard_args(CHOLMOD
  REQUIRED_VARS CHOLMOD_LIBRARY SUITESPARSE_CONFIG_LIBRARY CHOLMOD_INCLUDE_DIR
  VERSION_VAR CHOLMOD_VERSION)

if(CHOLMOD_FOUND AND NOT TARGET CHOLMOD::CHOLMOD)
  add_library(CHOLMOD::CHOLMOD UNKNOWN IMPORTED)
  set_target_properties(CHOLMOD::CHOLMOD PROPERTIES
    IMPORTED_LOCATION "${CHOLMOD_LIBRARY}"
    INTERFACE_INCLUDE_DIRECTORIES "${CHOLMOD_INCLUDE_DIR}"
    INTERFACE_LINK_LIBRARIES "${SUITESPARSE_CONFIG_LIBRARY}")
endif()
mark_as_advanced(CHOLMOD_INCLUDE_DIR CHOLMOD_LIBRARY SUITESPARSE_CONFIG_LIBRARY)
