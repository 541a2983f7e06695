file(GLOB iss_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
add_executable(iss_tests ${iss_tests})
target_include_directories(iss_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(iss_tests PRIVATE bdda_sharc_iss bdda_warnings GTest::gtest_main)
gtest_discover_tests(iss_tests PROPERTIES LABELS iss)

# The standalone runner end to end: assemble, run to IDLE, print cycles and registers.
add_test(NAME iss_cli.sharc_run_idle
         COMMAND bdda sharc-run ${CMAKE_CURRENT_SOURCE_DIR}/data/run_smoke.asm)
set_tests_properties(iss_cli.sharc_run_idle PROPERTIES LABELS iss
  PASS_REGULAR_EXPRESSION "stopped: idle, no interrupt pending\ncycles: 23\n.*R0 =0000000F00")
add_test(NAME iss_cli.sharc_run_trace
         COMMAND bdda sharc-run ${CMAKE_CURRENT_SOURCE_DIR}/data/run_smoke.asm --trace --max-cycles 100)
set_tests_properties(iss_cli.sharc_run_trace PROPERTIES LABELS iss
  PASS_REGULAR_EXPRESSION "         6  020082  LCNTR = 5, DO \\(PC, 3\\) UNTIL LCE;")
add_test(NAME iss_cli.sharc_run_bad_irq
         COMMAND bdda sharc-run ${CMAKE_CURRENT_SOURCE_DIR}/data/run_smoke.asm --irq 10:7)
set_tests_properties(iss_cli.sharc_run_bad_irq PROPERTIES LABELS iss WILL_FAIL TRUE)
