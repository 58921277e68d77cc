# ABI stability (issue 8, item 6). tests/abi/porebed-0.1.0 keeps the header of the previous
# release (0.1.0, ABI 1) and symbols-0.1.0.txt the symbols its library exported. Within an ABI
# version a program built against an older header must link and run against the current library:
# - abi_old_header_<example>: the C examples, compiled against the OLD header only and linked to
#   the current libporebed.so (by file, so no include path of the current build leaks in), run
#   with the same expected output as the examples' own tests;
# - abi_header_compat: every old symbol is still exported, every old prototype, constant and
#   callback typedef is unchanged (tests/abi/check_header_compat.py), and a self-test that the
#   check catches each kind of break.
# When a release is made, replace porebed-0.1.0 and symbols-0.1.0.txt by that release's files.
set(PB_ABI_OLD_INCLUDE "${CMAKE_CURRENT_SOURCE_DIR}/porebed-0.1.0")
find_library(PB_ABI_MATH_LIBRARY m)

foreach(example direct tortuosity permeability)
  set(target porebed_abi_old_header_${example})
  add_executable(${target} ${PROJECT_SOURCE_DIR}/examples/c/${example}.c old_header_guard.c)
  target_include_directories(${target} BEFORE PRIVATE ${PB_ABI_OLD_INCLUDE})
  target_link_libraries(${target} PRIVATE $<TARGET_FILE:porebed>
                        $<$<BOOL:${PB_ABI_MATH_LIBRARY}>:${PB_ABI_MATH_LIBRARY}>)
  add_dependencies(${target} porebed)
  set_target_properties(${target} PROPERTIES BUILD_RPATH "$<TARGET_FILE_DIR:porebed>")
  add_test(NAME abi_old_header_${example} COMMAND ${target} WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
endforeach()
# The same checks of the output as the examples' own tests (examples/c/CMakeLists.txt).
set_tests_properties(abi_old_header_direct PROPERTIES PASS_REGULAR_EXPRESSION "S0_carman += 969\\.7")
set_tests_properties(abi_old_header_tortuosity PROPERTIES PASS_REGULAR_EXPRESSION "paths_ok +400")
set_tests_properties(abi_old_header_permeability PROPERTIES PASS_REGULAR_EXPRESSION "written network\\.vtk")

add_test(NAME abi_header_compat
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_header_compat.py
                 ${PB_ABI_OLD_INCLUDE}/porebed/porebed.h ${PROJECT_SOURCE_DIR}/capi/include/porebed/porebed.h
                 ${CMAKE_CURRENT_SOURCE_DIR}/symbols-0.1.0.txt ${PROJECT_SOURCE_DIR}/capi/porebed.symbols)
add_test(NAME abi_header_compat_self_test
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_header_compat.py --self-test
                 ${PB_ABI_OLD_INCLUDE}/porebed/porebed.h ${PROJECT_SOURCE_DIR}/capi/include/porebed/porebed.h
                 ${CMAKE_CURRENT_SOURCE_DIR}/symbols-0.1.0.txt ${PROJECT_SOURCE_DIR}/capi/porebed.symbols)
set_tests_properties(abi_header_compat_self_test PROPERTIES PASS_REGULAR_EXPRESSION "4 of 4 kinds of break detected")
