# The exported-symbol list, the binding coverage, the generated lists, and the coverage of the
# bad-input matrices (every function that can fail has rows in every binding's matrix).
add_test(NAME exported_symbols
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_exported_symbols.py
          ${CMAKE_NM} $<TARGET_FILE:porebed> ${PROJECT_SOURCE_DIR}/capi/porebed.symbols)
add_test(NAME binding_coverage
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_binding_coverage.py ${PROJECT_SOURCE_DIR})
add_test(NAME generated_lists_up_to_date
  COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/scripts/gen-lists --check)
add_test(NAME bad_input_matrix_coverage
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_matrix_coverage.py ${PROJECT_SOURCE_DIR})
