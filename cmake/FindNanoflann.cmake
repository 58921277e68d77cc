# Debian's libnanoflann-dev ships only /usr/include/nanoflann.hpp, no CMake package
# (docs/method.md#dependencies). Provides Nanoflann::nanoflann (header-only) and Nanoflann_VERSION.
find_path(Nanoflann_INCLUDE_DIR nanoflann.hpp)
if(Nanoflann_INCLUDE_DIR)
  file(STRINGS "${Nanoflann_INCLUDE_DIR}/nanoflann.hpp" _pb_nf_version
       REGEX "#define NANOFLANN_VERSION 0x[0-9A-Fa-f]+")
  string(REGEX REPLACE ".*0x([0-9A-Fa-f])([0-9A-Fa-f])([0-9A-Fa-f]).*" "\\1.\\2.\\3"
         Nanoflann_VERSION "${_pb_nf_version}")
endif()
include(FindPackageHandleStandardArgs)
find_package_handle_standard_args(Nanoflann REQUIRED_VARS Nanoflann_INCLUDE_DIR
                                  VERSION_VAR Nanoflann_VERSION)
if(Nanoflann_FOUND AND NOT TARGET Nanoflann::nanoflann)
  add_library(Nanoflann::nanoflann INTERFACE IMPORTED)
  set_target_properties(Nanoflann::nanoflann PROPERTIES
                        INTERFACE_INCLUDE_DIRECTORIES "${Nanoflann_INCLUDE_DIR}")
endif()
mark_as_advanced(Nanoflann_INCLUDE_DIR)
