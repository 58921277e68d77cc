# Runs one example under valgrind memcheck (tests/valgrind/CMakeLists.txt) and fails unless the
# example exits 0, valgrind reports no error and no definitely, indirectly or possibly lost block,
# and the example's output matches PASS and not FAIL (each when given).
#   cmake -DVALGRIND=... -DSUPPRESSIONS=... -DPROGRAM=... [-DPASS=regex] [-DFAIL=regex]
#         -P run_valgrind.cmake
execute_process(
  COMMAND "${VALGRIND}" --error-exitcode=1 --leak-check=full
          --show-leak-kinds=definite,indirect,possible
          --errors-for-leak-kinds=definite,indirect,possible
          --track-origins=yes --num-callers=30 "--suppressions=${SUPPRESSIONS}" "${PROGRAM}"
  RESULT_VARIABLE status
  OUTPUT_VARIABLE out
  ERROR_VARIABLE err)
message("${out}")
message("${err}")
if(err MATCHES "ERROR SUMMARY: [1-9]")
  message(FATAL_ERROR "valgrind reported memory errors or leaks (above)")
endif()
if(NOT status EQUAL 0)
  message(FATAL_ERROR "exit status ${status} under valgrind")
endif()
if(NOT err MATCHES "ERROR SUMMARY: 0 errors")
  message(FATAL_ERROR "no valgrind ERROR SUMMARY in the output: did valgrind run?")
endif()
if(DEFINED PASS AND NOT PASS STREQUAL "" AND NOT out MATCHES "${PASS}")
  message(FATAL_ERROR "the output does not match the example's own check: ${PASS}")
endif()
if(DEFINED FAIL AND NOT FAIL STREQUAL "" AND out MATCHES "${FAIL}")
  message(FATAL_ERROR "the output matches the example's failure text: ${FAIL}")
endif()
