add_test(NAME cli_direct
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/test_cli_direct.py $<TARGET_FILE:porebed_cli>)
add_test(NAME cli_fit_closure
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/test_cli_fit_closure.py $<TARGET_FILE:porebed_cli>)
add_test(NAME cli_bed
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/test_cli_bed.py $<TARGET_FILE:porebed_cli>)
add_test(NAME cli_tortuosity
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/test_cli_tortuosity.py $<TARGET_FILE:porebed_cli>)
add_test(NAME cli_permeability
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/test_cli_permeability.py $<TARGET_FILE:porebed_cli>)
# Issue 7's K / Ergun band on two generated 10 000-sphere REM beds (about 1 min; not in the
# sanitizer stage, see scripts/test). It packs on both cores, so it runs with no other test beside
# it (PROCESSORS 2): beside two other threaded tests it once took 9 min in CI.
add_test(NAME pore_rem_beds
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/test_pore_rem_beds.py $<TARGET_FILE:porebed_cli>)
set_tests_properties(pore_rem_beds PROPERTIES PROCESSORS 2 TIMEOUT 1500)
add_test(NAME cli_model
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/test_cli_model.py $<TARGET_FILE:porebed_cli>)
add_test(NAME cli_bed_files
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/test_cli_bed_files.py $<TARGET_FILE:porebed_cli>)
# A bed packed by real LIGGGHTS (Debian package liggghts), read by porebed; skipped without it.
add_test(NAME cli_liggghts_bed
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/test_liggghts_bed.py $<TARGET_FILE:porebed_cli>)
set_tests_properties(cli_liggghts_bed PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 900)
