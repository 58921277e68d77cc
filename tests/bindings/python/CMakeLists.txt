# Tests of the Python binding: the unittest suite and the symbol coverage check.
if(NOT PB_WITH_PYTHON)
  return()
endif()

set(_pb_py_test_env
  "PYTHONPATH=${PB_PYTHON_BUILD_DIR}"
  "PYTHONDONTWRITEBYTECODE=1")   # no __pycache__ in the source tree
if(PB_SANITIZE)
  # The module is instrumented but python3 is not: the ASan runtime must be loaded first.
  # libstdc++ too, or ASan's __cxa_throw interceptor finds nothing to wrap and aborts.
  execute_process(COMMAND ${CMAKE_C_COMPILER} -print-file-name=libasan.so
                  OUTPUT_VARIABLE _pb_libasan OUTPUT_STRIP_TRAILING_WHITESPACE)
  execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libstdc++.so
                  OUTPUT_VARIABLE _pb_libstdcxx OUTPUT_STRIP_TRAILING_WHITESPACE)
  list(APPEND _pb_py_test_env "LD_PRELOAD=${_pb_libasan}:${_pb_libstdcxx}" "ASAN_OPTIONS=detect_leaks=0")
endif()

add_test(NAME python_binding
  COMMAND ${Python3_EXECUTABLE} -m unittest -v test_python_binding
  WORKING_DIRECTORY "${CMAKE_CURRENT_SOURCE_DIR}")
set_tests_properties(python_binding PROPERTIES
  ENVIRONMENT "${_pb_py_test_env}"
  LABELS "python;bindings"
  # About 1 min here; the limit only catches a hang (CI's machine has run it 5x slower).
  TIMEOUT 900)

add_test(NAME python_binding_coverage
  COMMAND ${Python3_EXECUTABLE} "${CMAKE_CURRENT_SOURCE_DIR}/check_coverage.py"
          "${PROJECT_SOURCE_DIR}/capi/porebed.symbols"
          "${PROJECT_SOURCE_DIR}/bindings/python/porebed"
  WORKING_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}")
set_tests_properties(python_binding_coverage PROPERTIES
  ENVIRONMENT "${_pb_py_test_env}"
  LABELS "python;bindings"
  TIMEOUT 60)

# Every public function, class, method and property of the package has a docstring.
add_test(NAME python_docs
  COMMAND ${Python3_EXECUTABLE} "${CMAKE_CURRENT_SOURCE_DIR}/check_docs.py"
          "${PROJECT_SOURCE_DIR}/bindings/python/porebed"
  WORKING_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}")
# The type stubs (porebed/*.pyi, py.typed) cover every exported name with its signature.
add_test(NAME python_stubs
  COMMAND ${Python3_EXECUTABLE} "${CMAKE_CURRENT_SOURCE_DIR}/check_stubs.py"
          "${PROJECT_SOURCE_DIR}/bindings/python/porebed"
  WORKING_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}")
set_tests_properties(python_docs python_stubs PROPERTIES
  ENVIRONMENT "${_pb_py_test_env}"
  LABELS "python;bindings"
  TIMEOUT 60)
