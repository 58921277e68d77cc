# OpenFOAM examples: a porousSimpleFoam case whose porosityProperties porebed writes from a Phi
# model (two_zone_bed/README.md). The test needs OpenFOAM (Debian package openfoam, not one of
# porebed's dependencies): run_case.sh exits 77 without it and ctest reports the test skipped.
add_test(NAME example_openfoam_two_zone_bed
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/two_zone_bed/run_case.sh $<TARGET_FILE:porebed_cli>
          ${CMAKE_CURRENT_BINARY_DIR}/two_zone_bed paper-A)
set_tests_properties(example_openfoam_two_zone_bed PROPERTIES
  SKIP_RETURN_CODE 77
  PASS_REGULAR_EXPRESSION "check ok"
  TIMEOUT 300
  LABELS "openfoam")
