# Fortran examples: direct properties of the paper's Gaussian bed (direct.f90, test
# example_fortran), a 1D Darcy-Forchheimer column whose packed-bed closure comes from porebed at
# run time - pb_closure_runtime for a uniform bed, a Phi model (a model.json given as its
# argument, else the built-in paper-A) through pb_phi_model_closure_cells for a layered and a
# graded segregated bed (darcy_forchheimer_1d.f90, test example_fortran_darcy_forchheimer),
# a 500-sphere bed packed by the Radius Expansion Method
# with its report and indirect properties (generate_bed.f90, test example_fortran_generate_bed),
# the geometric tortuosity of such a bed by the Path Tracking Method on a 100 x 100 grid
# (tortuosity.f90, test example_fortran_tortuosity), and the permeability of a jittered simple
# cubic bed from its pore network (permeability.f90, test example_fortran_permeability).
#
# Built two ways: as part of the porebed build (examples/CMakeLists.txt, target porebed::fortran
# from bindings/fortran), and on its own against an installed porebed:
#   cmake -S examples/fortran -B build-example -DCMAKE_PREFIX_PATH=<prefix> && cmake --build build-example
if(CMAKE_SOURCE_DIR STREQUAL CMAKE_CURRENT_SOURCE_DIR)
  cmake_minimum_required(VERSION 3.20)
  project(porebed_example_fortran LANGUAGES Fortran C)
  find_package(porebed REQUIRED)
  if(NOT TARGET porebed::fortran)
    message(FATAL_ERROR "porebed was found at ${porebed_DIR} but without its Fortran module "
                        "(porebed::fortran); rebuild porebed with -DPB_WITH_FORTRAN=ON")
  endif()
  set(_pb_example_standalone TRUE)
else()
  set(_pb_example_standalone FALSE)
endif()

add_executable(porebed_example_fortran direct.f90)
target_link_libraries(porebed_example_fortran PRIVATE porebed::fortran)
# Keep this program's (empty) module output out of the binding's module directory.
set_target_properties(porebed_example_fortran PROPERTIES
  Fortran_MODULE_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}/mod")

add_executable(porebed_example_fortran_darcy_forchheimer darcy_forchheimer_1d.f90)
target_link_libraries(porebed_example_fortran_darcy_forchheimer PRIVATE porebed::fortran)
set_target_properties(porebed_example_fortran_darcy_forchheimer PROPERTIES
  Fortran_MODULE_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}/mod-darcy-forchheimer")

add_executable(porebed_example_fortran_generate_bed generate_bed.f90)
target_link_libraries(porebed_example_fortran_generate_bed PRIVATE porebed::fortran)
set_target_properties(porebed_example_fortran_generate_bed PROPERTIES
  Fortran_MODULE_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}/mod-generate-bed")

add_executable(porebed_example_fortran_tortuosity tortuosity.f90)
target_link_libraries(porebed_example_fortran_tortuosity PRIVATE porebed::fortran)
set_target_properties(porebed_example_fortran_tortuosity PROPERTIES
  Fortran_MODULE_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}/mod-tortuosity")

add_executable(porebed_example_fortran_permeability permeability.f90)
target_link_libraries(porebed_example_fortran_permeability PRIVATE porebed::fortran)
set_target_properties(porebed_example_fortran_permeability PROPERTIES
  Fortran_MODULE_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}/mod-permeability")

if(_pb_example_standalone)
  enable_testing()
endif()
add_test(NAME example_fortran COMMAND porebed_example_fortran)
set_tests_properties(example_fortran PROPERTIES PASS_REGULAR_EXPRESSION "S0_carman")
# Pass/fail by exit status (the program ends with `stop 1` when a check fails); a check that
# fails also prints "check FAIL".
add_test(NAME example_fortran_darcy_forchheimer COMMAND porebed_example_fortran_darcy_forchheimer)
set_tests_properties(example_fortran_darcy_forchheimer PROPERTIES
  FAIL_REGULAR_EXPRESSION "check FAIL")
# Pass/fail by exit status (`stop 1` after "check FAIL: ..." when a call fails or a centre lies
# outside the box); it writes no file unless given a path.
add_test(NAME example_fortran_generate_bed COMMAND porebed_example_fortran_generate_bed)
set_tests_properties(example_fortran_generate_bed PROPERTIES
  FAIL_REGULAR_EXPRESSION "check FAIL")
# Pass/fail by exit status (`stop 1` after "check FAIL: ..." when a call fails, no path is ok or
# the map's mean is not the summary's tau_mean), and the summary must be printed; it writes no
# file unless given --out PREFIX.
add_test(NAME example_fortran_tortuosity COMMAND porebed_example_fortran_tortuosity)
set_tests_properties(example_fortran_tortuosity PROPERTIES
  PASS_REGULAR_EXPRESSION "tau_mean = "
  FAIL_REGULAR_EXPRESSION "check FAIL")
# Pass/fail by exit status (`stop 1` after "check FAIL: ..." when a call fails or the inlet flux
# of the throat records does not give K), and K must be printed; no file unless --out FILE.
add_test(NAME example_fortran_permeability COMMAND porebed_example_fortran_permeability)
set_tests_properties(example_fortran_permeability PROPERTIES
  PASS_REGULAR_EXPRESSION "K_over_ergun = "
  FAIL_REGULAR_EXPRESSION "check FAIL")
