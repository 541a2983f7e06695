# The report writer and `bdda paper`: verdicts computed from numbers, the exit code, a broken
# path that must make it fail, and the HTML page rendered in a real browser.
file(GLOB report_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
add_executable(report_tests ${report_tests})
target_link_libraries(report_tests PRIVATE bdda_report bdda_warnings GTest::gtest_main)
gtest_discover_tests(report_tests PROPERTIES LABELS report)

set(out ${CMAKE_CURRENT_BINARY_DIR})
set(dsp_path "DSP board (SystemC)")

# The full paper run: exit 0, both reports written, every path equal. Its folder is removed
# first, so no later check can read a report of an earlier run.
add_test(NAME report.paper_clean COMMAND ${CMAKE_COMMAND} -E rm -rf ${out}/paper)
set_tests_properties(report.paper_clean PROPERTIES FIXTURES_SETUP paper_clean)
add_test(NAME report.paper
         COMMAND ${CMAKE_COMMAND} -DBDDA=$<TARGET_FILE:bdda> -DOUT=${out}/paper
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/paper_passes.cmake)
set_tests_properties(report.paper PROPERTIES FIXTURES_REQUIRED paper_clean
                     FIXTURES_SETUP paper_report)

# The HTML page in headless Chromium: not blank, every image decoded by the browser.
find_program(CHROMIUM NAMES chromium chromium-browser REQUIRED)
find_program(IDENTIFY NAMES identify-im6.q16 identify REQUIRED)
add_test(NAME report.paper_html_in_chromium
         COMMAND ${CMAKE_COMMAND} -DCHROMIUM=${CHROMIUM} -DIDENTIFY=${IDENTIFY}
                 -DHTML=${out}/paper/index.html -DWORK=${out}/html_check
                 "-DNEEDED=title=\"screens/dsp_board_systemc.png\"|title=\"screens/rtl_verilator.png\"|title=\"screens/fpga_board_systemc.png\""
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/html_in_chromium.cmake)
set_tests_properties(report.paper_html_in_chromium PROPERTIES FIXTURES_REQUIRED paper_report)

# A firmware with one mutated instruction (the Y compare of the two-axis DDA loop, IF GE ->
# IF GT) must make `bdda paper` fail and name the DSP board.
add_test(NAME report.paper_broken_firmware_fails
         COMMAND ${CMAKE_COMMAND} -DBDDA=$<TARGET_FILE:bdda> -DWORK=${out}/broken
                 -DFIRMWARE=${PROJECT_SOURCE_DIR}/firmware/bdda.asm "-DPATH_NAME=${dsp_path}"
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/paper_broken_firmware.cmake)
# The unmutated source through the same seam passes: the failure above is the mutation's.
add_test(NAME report.paper_firmware_source_passes
         COMMAND ${CMAKE_COMMAND} -DBDDA=$<TARGET_FILE:bdda> -DWORK=${out}/unbroken
                 -DFIRMWARE=${PROJECT_SOURCE_DIR}/firmware/bdda.asm "-DPATH_NAME=${dsp_path}"
                 -DMUTATE=OFF -P ${CMAKE_CURRENT_SOURCE_DIR}/paper_broken_firmware.cmake)

add_test(NAME report.paper_missing_firmware_fails
         COMMAND ${CMAKE_COMMAND} -DBDDA=$<TARGET_FILE:bdda> -DWORK=${out}/missing
                 "-DPATH_NAME=${dsp_path}" -P ${CMAKE_CURRENT_SOURCE_DIR}/paper_missing_firmware.cmake)

# No xvfb-run nor GTKWave: the report says the screenshots were not taken, and why.
find_program(GNUPLOT gnuplot REQUIRED)
add_test(NAME report.paper_no_screenshot_tools
         COMMAND ${CMAKE_COMMAND} -DBDDA=$<TARGET_FILE:bdda> -DWORK=${out}/no_screens
                 -DGNUPLOT=${GNUPLOT} -P ${CMAKE_CURRENT_SOURCE_DIR}/paper_no_screenshot_tools.cmake)

add_test(NAME report.paper_unknown_path
         COMMAND ${CMAKE_COMMAND} -DBDDA=$<TARGET_FILE:bdda> -DWORK=${out}/unknown
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/paper_unknown_path.cmake)

set_property(TEST report.paper_clean report.paper report.paper_html_in_chromium
             report.paper_broken_firmware_fails report.paper_firmware_source_passes
             report.paper_missing_firmware_fails report.paper_unknown_path
             report.paper_no_screenshot_tools PROPERTY LABELS report)

# Each GTKWave save file opened with the waves `bdda paper` wrote, in GTKWave under Xvfb: the
# named signals are there, the window shows transitions, the translated values read as the
# save file promises, and a screenshot (build/tests/report/screens/) is not uniform.
find_program(XVFB_RUN xvfb-run REQUIRED)
find_program(GTKWAVE gtkwave REQUIRED)
find_program(IMPORT import REQUIRED)
set(waves ${out}/paper/waves)
set(view ${XVFB_RUN} -a -s "-screen 0 1600x1000x24" ${CMAKE_CURRENT_SOURCE_DIR}/waves_in_gtkwave.sh)
set(state "SystemC.board.dsp.state[31:0]")
set(pc "SystemC.board.dsp.pc[31:0]")
set(label "[A-Za-z_][A-Za-z0-9_]*(\\+[0-9]+)?")
set(board_checks --at-marker ${state} ISR --values ${state} "MAIN|ISR|IDLE|HALTED" --varies ${state}
    --values ${pc} ${label} --varies ${pc} --present "SystemC.board.host.sample_x[31:0]"
    --present "SystemC.board.timer.irq" --present "SystemC.board.dpram.busy_r")
# waves/board.gtkw as committed, run from a folder where build/waves is this build's filters
# (the save file names them relative to the repository root).
add_test(NAME report.waves_board_gtkw_prepare
         COMMAND sh -c "rm -rf '${out}/gtkw_root' && mkdir -p '${out}/gtkw_root/build' && ln -s '${BDDA_WAVES_DIR}' '${out}/gtkw_root/build/waves'")
set_tests_properties(report.waves_board_gtkw_prepare PROPERTIES FIXTURES_SETUP gtkw_root)
add_test(NAME report.waves_board_gtkw
         COMMAND ${view} ${waves}/dsp_board_systemc.vcd ${PROJECT_SOURCE_DIR}/waves/board.gtkw
                 ${out}/gtkw_root ${out}/screens/board.png ${board_checks})
set_tests_properties(report.waves_board_gtkw PROPERTIES FIXTURES_REQUIRED "paper_report;gtkw_root")
# The copy `bdda paper` put next to its waves, pointing at the copied filters.
add_test(NAME report.waves_board_gtkw_report_copy
         COMMAND ${view} ${waves}/dsp_board_systemc.vcd ${waves}/board.gtkw ${out}/gtkw_copy
                 ${out}/screens/board_report_copy.png ${board_checks})
add_test(NAME report.waves_rtl_gtkw
         COMMAND ${view} ${waves}/rtl_verilator.fst ${PROJECT_SOURCE_DIR}/waves/rtl.gtkw
                 ${out}/gtkw_rtl ${out}/screens/rtl.png --at-marker TOP.bdda_top.rst 0
                 --present TOP.bdda_top.clk --varies "TOP.bdda_top.out_x[31:0]"
                 --varies "TOP.bdda_top.out_y[31:0]" --varies "TOP.bdda_top.isr.state[3:0]")
add_test(NAME report.waves_fpga_board_gtkw
         COMMAND ${view} ${waves}/fpga_board_systemc.fst ${PROJECT_SOURCE_DIR}/waves/fpga_board.gtkw
                 ${out}/gtkw_fpga ${out}/screens/fpga_board.png
                 --at-marker TOP.bdda_board_top.rst 0 --varies "TOP.bdda_board_top.out_x[31:0]"
                 --varies "TOP.bdda_board_top.engine.state[5:0]" --present TOP.bdda_board_top.timer_n)
set(gtkw_tests report.waves_board_gtkw report.waves_board_gtkw_report_copy report.waves_rtl_gtkw
    report.waves_fpga_board_gtkw)
set_tests_properties(report.waves_board_gtkw_report_copy report.waves_rtl_gtkw
                     report.waves_fpga_board_gtkw PROPERTIES FIXTURES_REQUIRED paper_report)
# One GTKWave at a time: each takes a while to draw on a loaded machine.
set_tests_properties(${gtkw_tests} PROPERTIES RESOURCE_LOCK gtkwave TIMEOUT 900)
set_property(TEST report.waves_board_gtkw_prepare ${gtkw_tests} PROPERTY LABELS report)
