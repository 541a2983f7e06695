# Timing profiles, cycles by cause and the budget's sensitivity (issue 15,
# docs/sharc-timing.md §1b, docs/timing-budget.md).
set(out ${CMAKE_CURRENT_BINARY_DIR})
set(data ${CMAKE_CURRENT_SOURCE_DIR}/data)

bdda_check(NAME timing.board_causes LABELS timing SETUP timing_board
           COMMAND bdda board ${PROJECT_SOURCE_DIR}/examples/mixed.nc --trace ${out}/board.csv
                   --summary ${out}/board.json --timing ${PROJECT_SOURCE_DIR}/data/timing/default.json
           CREATES ${out}/board.json)
add_test(NAME timing.board_causes_check
         COMMAND ${CMAKE_COMMAND} -DFILE=${out}/board.json
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_causes.cmake)
set_tests_properties(timing.board_causes_check PROPERTIES FIXTURES_REQUIRED timing_board
                     LABELS timing)

bdda_check(NAME timing.board_out_of_range LABELS timing EXIT 1
           COMMAND bdda board ${PROJECT_SOURCE_DIR}/examples/mixed.nc --trace ${out}/bad.csv
                   --timing ${data}/entry_out_of_range.json
           OUTPUT "entry_out_of_range.json:2: error: parameter INTERRUPT_ENTRY_CYCLES = 9 is outside its range \\[1, 4\\]")

bdda_check(NAME timing.budget_sensitivity LABELS timing SETUP timing_sensitivity
           COMMAND bdda budget --case paper --dt-ms 0.1 --no-measure --sensitivity
                   --timing ${data}/vary_entry.json --out ${out}/sensitivity
           OUTPUT "## Sensitivity to the guessed timing rules"
                  "\\| 9 \\| `INTERRUPT_ENTRY_CYCLES` \\| 2 \\(1-4\\)"
           CREATES ${out}/sensitivity/budget.json ${out}/sensitivity/tornado.dat)
add_test(NAME timing.budget_sensitivity_check
         COMMAND ${CMAKE_COMMAND} -DFILE=${out}/sensitivity/budget.json
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_sensitivity.cmake)
set_tests_properties(timing.budget_sensitivity_check PROPERTIES
                     FIXTURES_REQUIRED timing_sensitivity LABELS timing)

# Calibration (docs/timing-budget.md): a hand-made sigrok CSV at 40 MHz with three ISR flag
# pulses of 2625, 2625 and 3000 ns = 105, 105 and 120 cycles (min / mean / max 105 / 110 / 120)
# 100 us apart. The default profile predicts 103 / 103.6 / 118; INTERRUPT_ENTRY_CYCLES = 4
# adds 2 to every ISR (rule 9): 105 / 105.6 / 120, the best of the two varied parameters
# (EXTERNAL_BASE_CYCLES = 2 gives 116 / 116.9 / 133), residual mean +4.4.
bdda_check(NAME timing.budget_compare LABELS timing SETUP timing_compare
           COMMAND bdda budget --case paper --dt-ms 0.1 --no-measure
                   --timing ${data}/vary_entry_ext.json --compare ${data}/capture_hand.csv
                   --out ${out}/compare
           OUTPUT "\\| ISR cycles min / mean / max \\| 105.0 / 110.0 / 120.0 \\| 103 / 103.6 / 118 \\|"
                  "\\| tick period \\(ms\\) min / mean / max \\| 0.100000 / 0.100000 / 0.100000 \\| 0.1 \\|"
                  "Fit: `INTERRUPT_ENTRY_CYCLES` \\(rule 9\\) = 4 instead of 2. Residuals \\(measured - fitted ISR cycles\\) min / mean / max: \\+0.0 / \\+4.4 / \\+0.0"
           CREATES ${out}/compare/calibrated.json)
# The calibrated profile is a valid profile file: run_smoke.asm's cycles do not depend on rule 9.
bdda_check(NAME timing.calibrated_profile_loads LABELS timing REQUIRES timing_compare
           COMMAND bdda sharc-run ${PROJECT_SOURCE_DIR}/tests/iss/data/run_smoke.asm
                   --timing ${out}/compare/calibrated.json
           OUTPUT "cycles: 23\n")
foreach(bad "bad_value.csv:5:2: error: channel D0: '2' is not 0 or 1"
            "bad_columns.csv:4: error: 2 columns, the label line has 3"
            "backwards.csv:5:1: error: time goes backwards \\('25'\\)"
            "no_rate.csv:1:1: error: the time column 'Time \\(sample_rate\\)' needs the sample rate")
  string(REGEX MATCH "^[a-z_]+" name "${bad}")
  bdda_check(NAME timing.capture_${name} LABELS timing EXIT 1
             COMMAND bdda budget --case paper --no-measure --compare ${data}/capture_${name}.csv
                     --out ${out}/capture_${name}
             OUTPUT "capture_${bad}")
endforeach()
