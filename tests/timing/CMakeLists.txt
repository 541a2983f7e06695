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
