# Examples are built against the build tree here and run as tests; tests/install builds the C
# and Fortran ones again against an installed prefix.
add_subdirectory(c)
if(PB_WITH_FORTRAN)
  add_subdirectory(fortran)
endif()
if(PB_WITH_PYTHON)
  add_subdirectory(python)
endif()
add_subdirectory(julia)
add_subdirectory(openfoam)
