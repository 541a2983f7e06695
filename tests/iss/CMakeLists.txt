file(GLOB iss_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
add_executable(iss_tests ${iss_tests})
target_include_directories(iss_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(iss_tests PRIVATE bdda_sharc_iss bdda_warnings GTest::gtest_main)
target_compile_definitions(iss_tests PRIVATE BDDA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(iss_tests PROPERTIES LABELS iss)

# The standalone runner end to end: assemble, run to IDLE, print cycles and registers.
bdda_check(NAME iss_cli.sharc_run_idle LABELS iss
           COMMAND bdda sharc-run ${CMAKE_CURRENT_SOURCE_DIR}/data/run_smoke.asm
           OUTPUT "stopped: idle, no interrupt pending\ncycles: 23\n.*R0 =0000000F00")
bdda_check(NAME iss_cli.sharc_run_trace LABELS iss
           COMMAND bdda sharc-run ${CMAKE_CURRENT_SOURCE_DIR}/data/run_smoke.asm --trace --max-cycles 100
           OUTPUT "         6  020082  LCNTR = 5, DO \\(PC, 3\\) UNTIL LCE;")
# Cycles by cause and timing profiles (docs/sharc-timing.md §1b): run_smoke.asm by hand has
# 21 instructions and one taken JUMP (rule 2: +2); with BRANCH_ABORT_CYCLES = 3, +3.
bdda_check(NAME iss_cli.sharc_run_causes LABELS iss
           COMMAND bdda sharc-run ${CMAKE_CURRENT_SOURCE_DIR}/data/run_smoke.asm --causes
           OUTPUT "cycles: 23\n" "base +21 .*rule 1\n  branch_abort +2 .*rule 2\n")
bdda_check(NAME iss_cli.sharc_run_timing LABELS iss
           COMMAND bdda sharc-run ${CMAKE_CURRENT_SOURCE_DIR}/data/run_smoke.asm --causes
                   --timing ${CMAKE_CURRENT_SOURCE_DIR}/data/timing_branch3.json
           OUTPUT "cycles: 24\n" "branch_abort +3 ")
bdda_check(NAME iss_cli.sharc_run_timing_out_of_range LABELS iss EXIT 1
           COMMAND bdda sharc-run ${CMAKE_CURRENT_SOURCE_DIR}/data/run_smoke.asm
                   --timing ${CMAKE_CURRENT_SOURCE_DIR}/data/timing_out_of_range.json
           OUTPUT "timing_out_of_range.json:2: error: parameter DAG_LOAD_USE_STALL = 7 is outside its range \\[0, 2\\]")
bdda_check(NAME iss_cli.sharc_run_timing_unknown LABELS iss EXIT 1
           COMMAND bdda sharc-run ${CMAKE_CURRENT_SOURCE_DIR}/data/run_smoke.asm
                   --timing ${CMAKE_CURRENT_SOURCE_DIR}/data/timing_unknown.json
           OUTPUT "timing_unknown.json:2: error: unknown timing parameter 'DAG_STALL'")
bdda_check(NAME iss_cli.sharc_run_bad_irq LABELS iss EXIT 1
           COMMAND bdda sharc-run ${CMAKE_CURRENT_SOURCE_DIR}/data/run_smoke.asm --irq 10:7
           OUTPUT "irq")

# The conformance suite (tests/iss/conformance/): self-checking SHARC programs, assembled at
# test time by the runner, one ctest each, plus the coverage walk over the instruction table.
add_executable(iss_conformance conformance/runner.cpp)
target_include_directories(iss_conformance PRIVATE ${PROJECT_SOURCE_DIR}/src/sharc)
target_link_libraries(iss_conformance PRIVATE bdda_sharc_iss bdda_warnings)
file(GLOB conformance_programs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/conformance/*.asm)
foreach(program ${conformance_programs})
  get_filename_component(name ${program} NAME_WE)
  add_test(NAME iss_conformance.${name} COMMAND iss_conformance run ${program})
  set_tests_properties(iss_conformance.${name} PROPERTIES LABELS iss)
endforeach()
add_test(NAME iss_conformance.coverage COMMAND iss_conformance coverage ${conformance_programs})
set_tests_properties(iss_conformance.coverage PROPERTIES LABELS iss)

# sharc-run refusals and exit statuses (issue 18): each checks the status and the message.
function(iss_cli_expect name exit match)
  bdda_check(NAME iss_cli.${name} LABELS iss EXIT ${exit} OUTPUT "${match}"
             COMMAND bdda sharc-run ${ARGN})
endfunction()
set(iss_data ${CMAKE_CURRENT_SOURCE_DIR}/data)
iss_cli_expect(sharc_run_negative_max_cycles 1 "--max-cycles needs a whole number of cycles"
               ${iss_data}/run_smoke.asm --max-cycles -1)
iss_cli_expect(sharc_run_zero_max_cycles 1 "--max-cycles needs a whole number of cycles"
               ${iss_data}/run_smoke.asm --max-cycles 0)
iss_cli_expect(sharc_run_negative_irq_cycle 1 "--irq needs CYCLE:PIN" ${iss_data}/run_smoke.asm
               --irq -5:2)
iss_cli_expect(sharc_run_negative_irq_pin 1 "--irq needs CYCLE:PIN" ${iss_data}/run_smoke.asm
               --irq 5:-1)
iss_cli_expect(sharc_run_cycle_limit 3 "cycle limit 1000 was reached before IDLE"
               ${iss_data}/forever.asm --max-cycles 1000)
iss_cli_expect(sharc_run_idle_exit_0 0 "stopped: idle, no interrupt pending" ${iss_data}/run_smoke.asm)
iss_cli_expect(sharc_run_past_24_bits 1 "PC 0x1000000 is past the 24-bit program address space"
               ${iss_data}/jump_far.asm)
iss_cli_expect(sharc_run_no_code 1 "holds no code" ${iss_data}/no_code.asm)
iss_cli_expect(sharc_run_pc_stack_underflow 1 "PC stack underflow: RTS with an empty PC stack"
               ${iss_data}/rts_empty.asm)
# The commit log names every kind of destination: MR registers, multiplier, shifter,
# multifunction results and MR transfers (expected writes worked out in the .asm).
iss_cli_expect(sharc_run_trace_destinations 0
               "MR0F=0000000F MR1F=00000000 MR2F=00000000.*R3=0000000F00.*R4=0000003000.*R9=0000000800 R5=0000000000.*MR1B=00000005.*R6=0000000F00"
               ${iss_data}/trace_destinations.asm --trace)
