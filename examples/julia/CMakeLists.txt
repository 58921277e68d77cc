# Julia example: direct properties of the paper's Gaussian bed (examples/julia/direct.jl), run as
# test example_julia through the binding's runner, so it is skipped when julia is not on PATH.
# On its own: POREBED_LIBRARY=/path/to/libporebed.so julia examples/julia/direct.jl
add_test(NAME example_julia
  COMMAND bash "${PROJECT_SOURCE_DIR}/tests/bindings/julia/run_julia.sh"
          "${CMAKE_CURRENT_SOURCE_DIR}/direct.jl"
  WORKING_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}")
set_tests_properties(example_julia PROPERTIES
  SKIP_RETURN_CODE 77
  ENVIRONMENT "POREBED_LIBRARY=$<TARGET_FILE:porebed>"
  PASS_REGULAR_EXPRESSION "S0_carman += 969\\.7"
  TIMEOUT 600
  LABELS "julia")

# Julia example: closures, the OpenFOAM entry and the tortuosity correlations (closure.jl).
add_test(NAME example_julia_closure
  COMMAND bash "${PROJECT_SOURCE_DIR}/tests/bindings/julia/run_julia.sh"
          "${CMAKE_CURRENT_SOURCE_DIR}/closure.jl"
  WORKING_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}")
set_tests_properties(example_julia_closure PROPERTIES
  SKIP_RETURN_CODE 77
  ENVIRONMENT "POREBED_LIBRARY=$<TARGET_FILE:porebed>"
  PASS_REGULAR_EXPRESSION "type +DarcyForchheimer;"
  TIMEOUT 600
  LABELS "julia")

# Julia example: a packed bed by the Radius Expansion Method, its report and indirect properties,
# written as CSV and VTK (generate_bed.jl). It exits 1 after "check FAIL: ..." when the run does
# not converge or a check fails.
add_test(NAME example_julia_generate_bed
  COMMAND bash "${PROJECT_SOURCE_DIR}/tests/bindings/julia/run_julia.sh"
          "${CMAKE_CURRENT_SOURCE_DIR}/generate_bed.jl" "${CMAKE_CURRENT_BINARY_DIR}/julia_bed.csv"
  WORKING_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}")
set_tests_properties(example_julia_generate_bed PROPERTIES
  SKIP_RETURN_CODE 77
  ENVIRONMENT "POREBED_LIBRARY=$<TARGET_FILE:porebed>"
  PASS_REGULAR_EXPRESSION "porosity_box += 0\\.41"
  FAIL_REGULAR_EXPRESSION "check FAIL"
  TIMEOUT 900
  LABELS "julia")

# Julia example: geometric tortuosity by the Path Tracking Method on a 50 × 50 grid of a jittered
# simple cubic bed, its summary, the rule sets, and the map as CSV/SVG and the paths as VTK
# (tortuosity.jl). It exits 1 after "check FAIL: ..." when a check fails; an uncaught Julia
# exception ("ERROR: ...") fails it too, as the pass expression ignores the exit status.
add_test(NAME example_julia_tortuosity
  COMMAND bash "${PROJECT_SOURCE_DIR}/tests/bindings/julia/run_julia.sh"
          "${CMAKE_CURRENT_SOURCE_DIR}/tortuosity.jl" "${CMAKE_CURRENT_BINARY_DIR}/julia_tortuosity"
  WORKING_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}")
set_tests_properties(example_julia_tortuosity PROPERTIES
  SKIP_RETURN_CODE 77
  ENVIRONMENT "POREBED_LIBRARY=$<TARGET_FILE:porebed>"
  PASS_REGULAR_EXPRESSION "tau_mean += 1\\.2164"
  FAIL_REGULAR_EXPRESSION "check FAIL;ERROR: "
  TIMEOUT 600
  LABELS "julia")

# Julia example: permeability of a jittered simple cubic bed from its pore network, the summary,
# the shortest-path tau map, the inlet flux from the throats, and the network as VTK
# (permeability.jl). It exits 1 after "check FAIL: ..." when a check fails; an uncaught Julia
# exception ("ERROR: ...") fails it too, as the pass expression ignores the exit status.
add_test(NAME example_julia_permeability
  COMMAND bash "${PROJECT_SOURCE_DIR}/tests/bindings/julia/run_julia.sh"
          "${CMAKE_CURRENT_SOURCE_DIR}/permeability.jl" "${CMAKE_CURRENT_BINARY_DIR}/julia_network"
  WORKING_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}")
set_tests_properties(example_julia_permeability PROPERTIES
  SKIP_RETURN_CODE 77
  ENVIRONMENT "POREBED_LIBRARY=$<TARGET_FILE:porebed>"
  PASS_REGULAR_EXPRESSION "K_over_ergun += [0-9]"
  FAIL_REGULAR_EXPRESSION "check FAIL;ERROR: "
  TIMEOUT 600
  LABELS "julia")

# Julia example: closures at run time from a Phi model - the built-in paper-A evaluated for one
# zone and for many cells, the range policy, and a model of one's own written as JSON, read back
# and used with a network-calibrated law (runtime_closure.jl). It exits 1 after "check FAIL: ..."
# when a check fails; an uncaught Julia exception ("ERROR: ...") fails it too, as the pass
# expression ignores the exit status.
add_test(NAME example_julia_runtime_closure
  COMMAND bash "${PROJECT_SOURCE_DIR}/tests/bindings/julia/run_julia.sh"
          "${CMAKE_CURRENT_SOURCE_DIR}/runtime_closure.jl" "${CMAKE_CURRENT_BINARY_DIR}/julia_runtime_model"
  WORKING_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}")
set_tests_properties(example_julia_runtime_closure PROPERTIES
  SKIP_RETURN_CODE 77
  ENVIRONMENT "POREBED_LIBRARY=$<TARGET_FILE:porebed>"
  PASS_REGULAR_EXPRESSION "S0_carman += 969\\.12"
  FAIL_REGULAR_EXPRESSION "check FAIL;ERROR: "
  TIMEOUT 600
  LABELS "julia")
