# Build and run the examples against an installed (and moved) prefix.
if(PB_WITH_PYTHON)
  set(_pb_pydir "${PB_PYTHON_INSTALL_DIR}")
  set(_pb_python "${Python3_EXECUTABLE}")
else()
  set(_pb_pydir "-")
  set(_pb_python "-")
endif()
add_test(NAME install_tree
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run_install_test.sh
          ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/work
          ${CMAKE_INSTALL_LIBDIR} ${PB_WITH_FORTRAN} ${PB_WITH_PYTHON} ${_pb_python} ${_pb_pydir})
set_tests_properties(install_tree PROPERTIES RUN_SERIAL TRUE TIMEOUT 600)

# The documented Python install command (docs/python.md) into a fresh venv, from the source tree:
# builds the Python module again in its own directory (a few minutes, both cores), imports it
# from elsewhere, runs examples/python/direct.py, uninstalls. Skipped (77) without python3-venv.
if(PB_WITH_PYTHON)
  add_test(NAME python_install
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run_python_install_test.sh
            ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/python-work ${Python3_EXECUTABLE})
  set_tests_properties(python_install PROPERTIES
    RUN_SERIAL TRUE TIMEOUT 1800 SKIP_RETURN_CODE 77 LABELS "python;install")
endif()
