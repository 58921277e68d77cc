# Python example, run as a test against the build tree's porebed package.
if(NOT PB_WITH_PYTHON)
  return()
endif()

add_test(NAME example_python
  COMMAND ${Python3_EXECUTABLE} "${CMAKE_CURRENT_SOURCE_DIR}/direct.py"
  WORKING_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}")
set(_pb_example_env "PYTHONPATH=${PB_PYTHON_BUILD_DIR}" "PYTHONDONTWRITEBYTECODE=1")
if(PB_SANITIZE)
  # libstdc++ too, or ASan's __cxa_throw interceptor finds nothing to wrap and aborts.
  execute_process(COMMAND ${CMAKE_C_COMPILER} -print-file-name=libasan.so
                  OUTPUT_VARIABLE _pb_libasan OUTPUT_STRIP_TRAILING_WHITESPACE)
  execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libstdc++.so
                  OUTPUT_VARIABLE _pb_libstdcxx OUTPUT_STRIP_TRAILING_WHITESPACE)
  list(APPEND _pb_example_env "LD_PRELOAD=${_pb_libasan}:${_pb_libstdcxx}" "ASAN_OPTIONS=detect_leaks=0")
endif()
# PASS_REGULAR_EXPRESSION replaces the exit-code check, so also fail on a traceback.
set_tests_properties(example_python PROPERTIES
  ENVIRONMENT "${_pb_example_env}"
  PASS_REGULAR_EXPRESSION "S0_carman = [0-9.e+-]+ 1/m"
  FAIL_REGULAR_EXPRESSION "Traceback|Error"
  LABELS "python;examples")

# Bed generation by the Radius Expansion Method (a small bed; writes bed.csv and bed.vtk here).
add_test(NAME example_python_generate_bed
  COMMAND ${Python3_EXECUTABLE} "${CMAKE_CURRENT_SOURCE_DIR}/generate_bed.py" "${CMAKE_CURRENT_BINARY_DIR}"
  WORKING_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}")
set_tests_properties(example_python_generate_bed PROPERTIES
  ENVIRONMENT "${_pb_example_env}"
  PASS_REGULAR_EXPRESSION "porosity_box = [0-9.e+-]+ 1"
  FAIL_REGULAR_EXPRESSION "Traceback|Error|failed"
  LABELS "python;examples"
  TIMEOUT 300)

# Geometric tortuosity by the Path Tracking Method on that bed (writes tau_map.csv, tau_map.svg
# and tau_paths.vtk here).
add_test(NAME example_python_tortuosity
  COMMAND ${Python3_EXECUTABLE} "${CMAKE_CURRENT_SOURCE_DIR}/tortuosity.py" "${CMAKE_CURRENT_BINARY_DIR}"
  WORKING_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}")
set_tests_properties(example_python_tortuosity PROPERTIES
  ENVIRONMENT "${_pb_example_env}"
  PASS_REGULAR_EXPRESSION "tau_mean = [0-9.e+-]+ 1"
  FAIL_REGULAR_EXPRESSION "Traceback|Error|failed:"
  LABELS "python;examples"
  TIMEOUT 300)

# Permeability from the pore network of a jittered simple cubic bed, and the shortest-path
# tortuosity (writes network.vtk here).
add_test(NAME example_python_permeability
  COMMAND ${Python3_EXECUTABLE} "${CMAKE_CURRENT_SOURCE_DIR}/permeability.py" "${CMAKE_CURRENT_BINARY_DIR}"
  WORKING_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}")
set_tests_properties(example_python_permeability PROPERTIES
  ENVIRONMENT "${_pb_example_env}"
  PASS_REGULAR_EXPRESSION "K_over_ergun = [0-9.e+-]+ 1"
  FAIL_REGULAR_EXPRESSION "Traceback|Error|failed:"
  LABELS "python;examples"
  TIMEOUT 300)

# Packed-bed closures at run time from a Phi model: the paper's built-in set A, a few zones and a
# field of cells (closure_cells on numpy arrays).
add_test(NAME example_python_runtime_closure
  COMMAND ${Python3_EXECUTABLE} "${CMAKE_CURRENT_SOURCE_DIR}/runtime_closure.py"
  WORKING_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}")
set_tests_properties(example_python_runtime_closure PROPERTIES
  ENVIRONMENT "${_pb_example_env}"
  PASS_REGULAR_EXPRESSION "cells: [0-9]+ ok"
  FAIL_REGULAR_EXPRESSION "Traceback|Error|failed:|checks failed"
  LABELS "python;examples"
  TIMEOUT 120)
