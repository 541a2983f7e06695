# End-to-end checks of the bdda CLI.
set(paper_sha 0b6302edd0577f262466a53f39fc89e1e73810df547aa676ca61287ce03ff2c8)
set(out ${CMAKE_CURRENT_BINARY_DIR})

add_test(NAME cli.golden_paper
         COMMAND bdda golden --case paper --trace ${out}/paper.csv --summary ${out}/paper.json)
add_test(NAME cli.golden_paper_sha256
         COMMAND ${CMAKE_COMMAND} -DFILE=${out}/paper.csv -DEXPECTED=${paper_sha}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_sha256.cmake)
set_tests_properties(cli.golden_paper_sha256 PROPERTIES DEPENDS cli.golden_paper)

add_test(NAME cli.golden_gcode_nurbs
         COMMAND bdda golden ${PROJECT_SOURCE_DIR}/examples/paper_nurbs.nc --trace ${out}/nurbs.csv)
add_test(NAME cli.golden_gcode_nurbs_sha256
         COMMAND ${CMAKE_COMMAND} -DFILE=${out}/nurbs.csv -DEXPECTED=${paper_sha}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_sha256.cmake)
set_tests_properties(cli.golden_gcode_nurbs_sha256 PROPERTIES DEPENDS cli.golden_gcode_nurbs)

add_test(NAME cli.golden_bad_gcode
         COMMAND bdda golden ${CMAKE_CURRENT_SOURCE_DIR}/bad.nc --trace ${out}/bad.csv)
set_tests_properties(cli.golden_bad_gcode PROPERTIES
  PASS_REGULAR_EXPRESSION "bad.nc:3:8: error: unsupported word 'S1200'")
add_test(NAME cli.golden_bad_taps COMMAND bdda golden --case paper --taps 12 --trace ${out}/x.csv)
set_tests_properties(cli.golden_bad_taps PROPERTIES
  PASS_REGULAR_EXPRESSION "filter taps must be a power of two")
add_test(NAME cli.golden_needs_program COMMAND bdda golden --trace ${out}/x.csv)
set_tests_properties(cli.golden_needs_program PROPERTIES WILL_FAIL TRUE)
add_test(NAME cli.paper_report COMMAND bdda paper --out ${out}/report)
set_tests_properties(cli.paper_report PROPERTIES PASS_REGULAR_EXPRESSION "report/index.md")
set_property(TEST cli.golden_paper cli.golden_paper_sha256 cli.golden_gcode_nurbs
             cli.golden_gcode_nurbs_sha256 cli.golden_bad_gcode cli.golden_bad_taps
             cli.golden_needs_program cli.paper_report PROPERTY LABELS cli)

# The board on other steps, feeds, taps and programs: exit 0 only when the trace equals golden.
foreach(run "paper_du6;--case;paper;--du;6e-4" "paper_du2;--case;paper;--du;2e-4"
            "mixed_taps8;${PROJECT_SOURCE_DIR}/examples/mixed.nc;--taps;8;--feed-mm-min;9000"
            "nurbs_taps32;${PROJECT_SOURCE_DIR}/examples/paper_nurbs.nc;--taps;32;--feed-mm-min;6000")
  list(POP_FRONT run name)
  add_test(NAME cli.board_${name} COMMAND bdda board ${run} --trace ${out}/board_${name}.csv)
  set_property(TEST cli.board_${name} PROPERTY LABELS cli)
endforeach()

# The timing budget: the measured maximum feed within 2 % of the predicted one, both where the
# ring binds (2 ms: exactly F (N + 1) / 2 <= B - 1, so 963) and where the cycles bind (0.1 ms).
add_test(NAME cli.budget_paper
         COMMAND bdda budget --case paper --out ${out}/budget --summary ${out}/budget.json)
add_test(NAME cli.budget_paper_check
         COMMAND ${CMAKE_COMMAND} -DFILE=${out}/budget.json -DMAX_DIFF_PCT=2 -DEXPECT_F=963
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_budget.cmake)
set_tests_properties(cli.budget_paper_check PROPERTIES DEPENDS cli.budget_paper)
add_test(NAME cli.budget_cycle_bound
         COMMAND bdda budget --case paper --dt-ms 0.1 --out ${out}/budget_fast
                 --summary ${out}/budget_fast.json)
add_test(NAME cli.budget_cycle_bound_check
         COMMAND ${CMAKE_COMMAND} -DFILE=${out}/budget_fast.json -DMAX_DIFF_PCT=2
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_budget.cmake)
set_tests_properties(cli.budget_cycle_bound_check PROPERTIES DEPENDS cli.budget_cycle_bound)
set_property(TEST cli.budget_paper cli.budget_paper_check cli.budget_cycle_bound
             cli.budget_cycle_bound_check PROPERTY LABELS cli)
