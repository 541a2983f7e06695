# The FPGA variant's Verilog (one module per file). testbench/ verilates it; rtl/fpga/ synthesizes
# it for an iCE40 HX8K. The synthesis with place and route is the custom target `fpga` (not part
# of the default build: nextpnr takes a while); a Yosys-only synthesis check is a test.
set(BDDA_RTL_SOURCES
    ${CMAKE_CURRENT_SOURCE_DIR}/bdda_sdp_ram.v
    ${CMAKE_CURRENT_SOURCE_DIR}/bdda_isqrt.v
    ${CMAKE_CURRENT_SOURCE_DIR}/bdda_segment.v
    ${CMAKE_CURRENT_SOURCE_DIR}/bdda_dda.v
    ${CMAKE_CURRENT_SOURCE_DIR}/bdda_reader.v
    ${CMAKE_CURRENT_SOURCE_DIR}/bdda_isr.v
    ${CMAKE_CURRENT_SOURCE_DIR}/bdda_top.v
    CACHE INTERNAL "Verilog sources of bdda_top")

find_program(BDDA_VERILATOR verilator)
find_program(BDDA_YOSYS yosys)
find_program(BDDA_NEXTPNR nextpnr-ice40)

if(BDDA_VERILATOR)
  add_test(NAME rtl.lint
           COMMAND ${BDDA_VERILATOR} --lint-only -Wall --top-module bdda_top ${BDDA_RTL_SOURCES})
  set_tests_properties(rtl.lint PROPERTIES LABELS rtl)
endif()

if(BDDA_YOSYS AND BDDA_NEXTPNR)
  add_custom_target(fpga
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/fpga/synth.sh ${CMAKE_CURRENT_BINARY_DIR}/fpga
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
    COMMENT "Yosys synth_ice40 + nextpnr-ice40 (HX8K), writes docs/fpga.md"
    USES_TERMINAL)
endif()
