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

set(BDDA_FPGA_SOURCES ${BDDA_RTL_SOURCES} ${CMAKE_CURRENT_SOURCE_DIR}/fpga/bdda_fpga_top.v
    CACHE INTERNAL "Verilog sources of the synthesis top")

# The board variant (the FPGA in the DSP's place on the IDT7024): the core, the DPRAM protocol
# engine and the SRAM port controller. The protocol's constants come from firmware/dpram_protocol.h
# through a Verilog header generated here (BDDA_RTL_INCLUDE_DIR).
set(BDDA_RTL_INCLUDE_DIR ${PROJECT_BINARY_DIR}/rtl_generated CACHE INTERNAL "generated Verilog headers")
set(BDDA_DPRAM_H ${PROJECT_SOURCE_DIR}/firmware/dpram_protocol.h)
set(BDDA_DPRAM_VH ${BDDA_RTL_INCLUDE_DIR}/bdda_dpram_protocol.vh)
include(${CMAKE_CURRENT_SOURCE_DIR}/fpga/dpram_protocol_vh.cmake)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${BDDA_DPRAM_H})
set(BDDA_BOARD_RTL_SOURCES ${BDDA_RTL_SOURCES} ${CMAKE_CURRENT_SOURCE_DIR}/fpga/bdda_sram_port.v
    ${CMAKE_CURRENT_SOURCE_DIR}/fpga/bdda_dpram_engine.v
    ${CMAKE_CURRENT_SOURCE_DIR}/fpga/bdda_board_top.v
    CACHE INTERNAL "Verilog sources of the board variant's top")

if(BDDA_VERILATOR)
  # verilator -Wall must be clean for the core (with the defaults and with the harness's
  # parameters) and for the synthesis top.
  add_test(NAME rtl.lint
           COMMAND ${BDDA_VERILATOR} --lint-only -Wall --top-module bdda_top ${BDDA_RTL_SOURCES})
  add_test(NAME rtl.lint_harness_parameters
           COMMAND ${BDDA_VERILATOR} --lint-only -Wall --top-module bdda_top -GCLOCKS_PER_TICK=0
                   -GRING_LOG2=13 -GMAX_TAPS_LOG2=8 ${BDDA_RTL_SOURCES})
  add_test(NAME rtl.lint_fpga_top
           COMMAND ${BDDA_VERILATOR} --lint-only -Wall --top-module bdda_fpga_top
                   ${BDDA_FPGA_SOURCES})
  add_test(NAME rtl.lint_board_top
           COMMAND ${BDDA_VERILATOR} --lint-only -Wall -I${BDDA_RTL_INCLUDE_DIR}
                   --top-module bdda_board_top ${BDDA_BOARD_RTL_SOURCES})
  set_tests_properties(rtl.lint rtl.lint_harness_parameters rtl.lint_fpga_top
                       rtl.lint_board_top PROPERTIES LABELS rtl)
endif()

if(BDDA_YOSYS)
  add_test(NAME rtl.synth_ice40
           COMMAND ${CMAKE_COMMAND} -DYOSYS=${BDDA_YOSYS} "-DSOURCES=${BDDA_FPGA_SOURCES}"
                   -DWORK=${CMAKE_CURRENT_BINARY_DIR}/synth_check
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/fpga/synth_check.cmake)
  set_tests_properties(rtl.synth_ice40 PROPERTIES LABELS rtl TIMEOUT 120)
  # The board top: Yosys reads and elaborates it (the full synth_ice40 numbers are in docs/fpga.md).
  string(REPLACE ";" " " board_source_list "${BDDA_BOARD_RTL_SOURCES}")
  add_test(NAME rtl.yosys_board_top
           COMMAND ${BDDA_YOSYS} -q -p "read_verilog -I${BDDA_RTL_INCLUDE_DIR} ${board_source_list}; hierarchy -check -top bdda_board_top; proc")
  set_tests_properties(rtl.yosys_board_top PROPERTIES LABELS rtl)
endif()

find_program(BDDA_IVERILOG_RTL iverilog)
if(BDDA_IVERILOG_RTL)
  add_test(NAME rtl.icarus_board_top
           COMMAND ${BDDA_IVERILOG_RTL} -g2005 -I${BDDA_RTL_INCLUDE_DIR} -s bdda_board_top
                   -o ${CMAKE_CURRENT_BINARY_DIR}/board_top.vvp ${BDDA_BOARD_RTL_SOURCES})
  set_tests_properties(rtl.icarus_board_top PROPERTIES LABELS rtl)
endif()

if(BDDA_YOSYS AND BDDA_NEXTPNR)
  add_custom_target(fpga
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/fpga/synth.sh ${CMAKE_CURRENT_BINARY_DIR}/fpga
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
    COMMENT "Yosys synth_ice40 + nextpnr-ice40 (HX8K), writes docs/fpga.md"
    USES_TERMINAL)
endif()
