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
