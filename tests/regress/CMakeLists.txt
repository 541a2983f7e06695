# bdda regress: the library's tests, and the campaigns through the CLI (label `regress`).
file(GLOB regress_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
add_executable(regress_tests ${regress_tests})
target_link_libraries(regress_tests PRIVATE bdda_regress bdda_warnings GTest::gtest_main fmt::fmt)
gtest_discover_tests(regress_tests PROPERTIES LABELS regress)

set(work ${CMAKE_CURRENT_BINARY_DIR})
# The CI campaign: 1000 small cases through all four paths (about 5 minutes on 2 cores), with
# the coverage floors of docs/regress.md.
add_test(NAME regress.campaign
         COMMAND ${CMAKE_COMMAND} -DBDDA=$<TARGET_FILE:bdda> -DWORK=${work}/campaign -DCOUNT=1000
                 -DSEED=2026 -DJOBS=2 -DFIRMWARE_FLOOR=98 -DPROTOCOL_FLOOR=100
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/campaign.cmake)
set_tests_properties(regress.campaign PROPERTIES LABELS regress TIMEOUT 1200 RUN_SERIAL TRUE)
add_test(NAME regress.mismatch_is_saved_replayed_and_shrunk
         COMMAND ${CMAKE_COMMAND} -DBDDA=$<TARGET_FILE:bdda> -DWORK=${work}/mismatch
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/mismatch.cmake)
add_test(NAME regress.same_seed_same_cases_and_shards_partition
         COMMAND ${CMAKE_COMMAND} -DBDDA=$<TARGET_FILE:bdda> -DWORK=${work}/shards
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/shards.cmake)
set_tests_properties(regress.mismatch_is_saved_replayed_and_shrunk
                     regress.same_seed_same_cases_and_shards_partition
                     PROPERTIES LABELS regress TIMEOUT 600)
# CI's subset of the mutation score: one mutation per area (a DDA loop, the ISR filter, a
# protocol check, a command); `bdda regress --mutations` runs them all.
foreach(mutation MUT_XYZ_X_GT MUT_ISR_NO_FRAC MUT_NO_FEED_BUDGET MUT_ABORT_IGNORED MUT_SQRT_ROUND_GE)
  add_test(NAME regress.mutant.${mutation}
           COMMAND ${CMAKE_COMMAND} -DBDDA=$<TARGET_FILE:bdda> -DWORK=${work}/${mutation}
                   -DMUTATION=${mutation} -DCOUNT=200 -P ${CMAKE_CURRENT_SOURCE_DIR}/mutant.cmake)
  set_tests_properties(regress.mutant.${mutation} PROPERTIES LABELS regress TIMEOUT 600)
endforeach()
# Two of the run-time switched ones: the host's split rule (caught by the golden path's contract
# §2 check) and the FPGA's DPRAM engine (caught by the starve kind: the underrun not reported).
foreach(mutation_and_path "MUT_HOST_SPLIT_TRUNCATE|golden" "MUT_FPGA_UNDERRUN_UNREPORTED|fpga")
  string(REPLACE "|" ";" mutation_and_path "${mutation_and_path}")
  list(GET mutation_and_path 0 mutation)
  list(GET mutation_and_path 1 path)
  add_test(NAME regress.mutant.${mutation}
           COMMAND ${CMAKE_COMMAND} -DBDDA=$<TARGET_FILE:bdda> -DWORK=${work}/${mutation}
                   -DMUTATION=${mutation} -DPATH=${path} -DCOUNT=300
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/mutant.cmake)
  set_tests_properties(regress.mutant.${mutation} PROPERTIES LABELS regress TIMEOUT 600)
endforeach()

# Verilator line and toggle coverage of rtl/ (the coverage build bdda_rtl_cov).
add_executable(regress_rtl_coverage ${CMAKE_CURRENT_SOURCE_DIR}/rtl_coverage.cpp)
target_link_libraries(regress_rtl_coverage PRIVATE bdda_regress bdda_rtl_cov bdda_warnings)
find_program(BDDA_VERILATOR_COVERAGE verilator_coverage REQUIRED)
add_test(NAME regress.rtl_coverage
         COMMAND ${CMAKE_COMMAND} -DDRIVER=$<TARGET_FILE:regress_rtl_coverage>
                 -DVCOV=${BDDA_VERILATOR_COVERAGE} -DWORK=${work}/rtl_coverage -DCOUNT=300
                 -DLINE_FLOOR=90 -DTOGGLE_FLOOR=90 -P ${CMAKE_CURRENT_SOURCE_DIR}/rtl_coverage.cmake)
set_tests_properties(regress.rtl_coverage PROPERTIES LABELS regress TIMEOUT 900)

# The RTL mutations (`ifdef MUT_RTL_* in rtl/), each under the Icarus run of tests/rtl.
foreach(mutation MUT_RTL_DDA_GT MUT_RTL_DDA_SIGN MUT_RTL_ISR_V_LOW_BIT)
  add_test(NAME regress.rtl_mutant.${mutation}
           COMMAND ${CMAKE_COMMAND} -DRTL_TESTS=$<TARGET_FILE:rtl_tests> -DMUTATION=${mutation}
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/rtl_mutant.cmake)
  set_tests_properties(regress.rtl_mutant.${mutation} PROPERTIES LABELS regress TIMEOUT 600)
endforeach()

# summary.html (docs/regress.md "Outputs"): written beside summary.md with the failures and
# links to their case files, and rendered in headless Chromium like the paper's page.
add_test(NAME regress.summary_html
         COMMAND ${CMAKE_COMMAND} -DBDDA=$<TARGET_FILE:bdda> -DWORK=${work}/html
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/summary_html.cmake)
set_tests_properties(regress.summary_html PROPERTIES LABELS regress TIMEOUT 600
                     FIXTURES_SETUP regress_html)
find_program(CHROMIUM NAMES chromium chromium-browser REQUIRED)
find_program(IDENTIFY NAMES identify-im6.q16 identify REQUIRED)
add_test(NAME regress.summary_html_in_chromium
         COMMAND ${CMAKE_COMMAND} -DCHROMIUM=${CHROMIUM} -DIDENTIFY=${IDENTIFY}
                 -DHTML=${work}/html/summary.html -DWORK=${work}/html_check -DMIN_IMAGES=0
                 "-DNEEDED=class=\"good\">equal, 3 cases<|class=\"bad\">FAILED: "
                 -P ${PROJECT_SOURCE_DIR}/tests/report/html_in_chromium.cmake)
set_tests_properties(regress.summary_html_in_chromium PROPERTIES LABELS regress TIMEOUT 600
                     FIXTURES_REQUIRED regress_html)

# Board-level faults (docs/faults.md): the firmware with a FAULT_ switch on the DSP board is
# refused with a named error, exit 1, and the three samples before the fault are golden.
foreach(fault_and_error "FAULT_ILLEGAL_OPCODE|ISS stopped: SHARC core stopped at PC 0x[0-9A-F]+ \\(word 0xFFFFFFFFFFFF\\): illegal instruction"
        "FAULT_PC_STACK_OVERFLOW|error DSP stack overflow \\(arg [0-9]+\\)"
        "FAULT_LOOP_STACK_OVERFLOW|error DSP stack overflow \\(arg [0-9]+\\)")
  string(REPLACE "|" ";" fault_and_error "${fault_and_error}")
  list(GET fault_and_error 0 fault)
  list(GET fault_and_error 1 error)
  add_test(NAME regress.board_fault.${fault}
           COMMAND ${CMAKE_COMMAND} -DBDDA=$<TARGET_FILE:bdda> -DWORK=${work}/${fault}
                   -DFIRMWARE=${PROJECT_SOURCE_DIR}/firmware/bdda.asm -DFAULT=${fault}
                   "-DEXPECT=${error}" -P ${CMAKE_CURRENT_SOURCE_DIR}/board_fault.cmake)
  set_tests_properties(regress.board_fault.${fault} PROPERTIES LABELS regress TIMEOUT 300)
endforeach()
