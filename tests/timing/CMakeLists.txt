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
# pulses of 2625, 2625 and 3000 ns = 105, 105 and 120 cycles, 100 us apart. As ISR cycles (the
# flag rises after the entry, 2 cycles by rule 9, and the vector's JUMP, 3 by rule 2): 110 /
# 115 / 125 (min / mean / max). The default profile predicts 103 / 103.6 / 118; of the two
# varied parameters EXTERNAL_BASE_CYCLES = 2 (116 / 116.9 / 133 in the sensitivity run) is
# closer, INTERRUPT_ENTRY_CYCLES moves the prediction and the reading of the flag alike.
bdda_check(NAME timing.budget_compare LABELS timing SETUP timing_compare
           COMMAND bdda budget --case paper --dt-ms 0.1 --no-measure
                   --timing ${data}/vary_entry_ext.json --compare ${data}/capture_hand.csv
                   --out ${out}/compare
           OUTPUT "flag high 105.0 / 110.0 / 120.0 cycles"
                  "\\| ISR cycles min / mean / max \\| 110.0 / 115.0 / 125.0 \\| 103 / 103.6 / 118 \\|"
                  "\\| tick period \\(ms\\) min / mean / max \\| 0.100000 / 0.100000 / 0.100000 \\| 0.1 \\|"
                  "Fit: `EXTERNAL_BASE_CYCLES` \\(rule 18\\) = 2 instead of 1. Residuals \\(measured - fitted ISR cycles\\) min / mean / max: -6.0 / -1.9 / -8.0"
           CREATES ${out}/compare/calibrated.json)
# End to end: the board model under EXTERNAL_BASE_CYCLES = 2, with the firmware's ISR flag
# (-D BDDA_ISR_FLAG), its VCD's FLAG0 exported as a sigrok CSV, fed back to the budget of the
# default rules: the fit recovers EXTERNAL_BASE_CYCLES = 2 with no residual.
bdda_check(NAME timing.board_flags_csv LABELS timing SETUP timing_flags
           COMMAND bdda board --case paper --trace ${out}/flags_board.csv
                   --timing ${data}/external2.json --flags-csv ${out}/flags.csv
           CREATES ${out}/flags.csv)
bdda_check(NAME timing.budget_compare_round_trip LABELS timing REQUIRES timing_flags
           COMMAND bdda budget --case paper --no-measure --timing ${data}/vary_entry_ext.json
                   --compare ${out}/flags.csv --out ${out}/round_trip
           OUTPUT "Fit: `EXTERNAL_BASE_CYCLES` \\(rule 18\\) = 2 instead of 1. Residuals \\(measured - fitted ISR cycles\\) min / mean / max: [-+]0.0 / [-+]0.0 / [-+]0.0"
                  "\\| tick period \\(ms\\) min / mean / max \\| 1.99999[0-9] / 2.000000 / 2.00000[0-9] \\| 2 \\|")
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
