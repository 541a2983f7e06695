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

# Every tool of the FPGA flow is required (issue 10: no test may go silently unregistered).
function(bdda_require_program var name)
  find_program(${var} ${name})
  if(NOT ${var})
    message(FATAL_ERROR "${name} not found: the FPGA tests and `make fpga` need it. "
                        "Run scripts/setup (it installs the Debian packages of the build).")
  endif()
endfunction()
bdda_require_program(BDDA_VERILATOR verilator)
bdda_require_program(BDDA_YOSYS yosys)
bdda_require_program(BDDA_IVERILOG iverilog)
bdda_require_program(BDDA_VVP vvp)
bdda_require_program(BDDA_NEXTPNR nextpnr-ice40)
bdda_require_program(BDDA_ICEPACK icepack)

set(BDDA_FPGA_SOURCES ${BDDA_RTL_SOURCES} ${CMAKE_CURRENT_SOURCE_DIR}/fpga/bdda_fpga_top.v
    CACHE INTERNAL "Verilog sources of the synthesis top")

# The board variant (the FPGA in the DSP's place on the IDT7024): the core, the DPRAM protocol
# engine and the SRAM port controller. The protocol's constants come from firmware/dpram_protocol.h
# through a Verilog header generated here (BDDA_RTL_INCLUDE_DIR).
set(BDDA_RTL_INCLUDE_DIR ${PROJECT_BINARY_DIR}/rtl_generated CACHE INTERNAL "generated Verilog headers")
set(BDDA_DPRAM_H ${PROJECT_SOURCE_DIR}/firmware/dpram_protocol.h)
set(BDDA_DPRAM_VH ${BDDA_RTL_INCLUDE_DIR}/bdda_dpram_protocol.vh)
set(BDDA_LIMITS_VH ${BDDA_RTL_INCLUDE_DIR}/bdda_limits.vh CACHE INTERNAL "")
include(${CMAKE_CURRENT_SOURCE_DIR}/fpga/dpram_protocol_vh.cmake)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${BDDA_DPRAM_H})
# The parameters every build of the core gets (the harness's model, lint, gate netlist): the
# ring and the taps of firmware/bdda_limits.h, ticks from tick_in.
set(BDDA_CORE_PARAMETERS -GCLOCKS_PER_TICK=0 -GRING_LOG2=${BDDA_RING_LOG2}
    -GMAX_TAPS_LOG2=${BDDA_TAPS_LOG2_MAX} CACHE INTERNAL "")
set(BDDA_BOARD_RTL_SOURCES ${BDDA_RTL_SOURCES} ${CMAKE_CURRENT_SOURCE_DIR}/fpga/bdda_sram_port.v
    ${CMAKE_CURRENT_SOURCE_DIR}/fpga/bdda_dpram_engine.v
    ${CMAKE_CURRENT_SOURCE_DIR}/fpga/bdda_board_top.v
    CACHE INTERNAL "Verilog sources of the board variant's top")

# verilator -Wall must be clean for the core (with the defaults and with the harness's
# parameters) and for the synthesis top.
add_test(NAME rtl.lint
         COMMAND ${BDDA_VERILATOR} --lint-only -Wall -I${BDDA_RTL_INCLUDE_DIR} --top-module bdda_top
                 ${BDDA_RTL_SOURCES})
add_test(NAME rtl.lint_harness_parameters
         COMMAND ${BDDA_VERILATOR} --lint-only -Wall --top-module bdda_top -I${BDDA_RTL_INCLUDE_DIR}
                 ${BDDA_CORE_PARAMETERS} ${BDDA_RTL_SOURCES})
add_test(NAME rtl.lint_fpga_top
         COMMAND ${BDDA_VERILATOR} --lint-only -Wall -I${BDDA_RTL_INCLUDE_DIR}
                 --top-module bdda_fpga_top ${BDDA_FPGA_SOURCES})
add_test(NAME rtl.lint_board_top
         COMMAND ${BDDA_VERILATOR} --lint-only -Wall -I${BDDA_RTL_INCLUDE_DIR}
                 --top-module bdda_board_top ${BDDA_BOARD_RTL_SOURCES})
set_tests_properties(rtl.lint rtl.lint_harness_parameters rtl.lint_fpga_top
                     rtl.lint_board_top PROPERTIES LABELS rtl)

add_test(NAME rtl.synth_ice40
         COMMAND ${CMAKE_COMMAND} -DYOSYS=${BDDA_YOSYS} "-DSOURCES=${BDDA_FPGA_SOURCES}"
                 -DINCLUDE_DIR=${BDDA_RTL_INCLUDE_DIR}
                 -DWORK=${CMAKE_CURRENT_BINARY_DIR}/synth_check
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/fpga/synth_check.cmake)
set_tests_properties(rtl.synth_ice40 PROPERTIES LABELS rtl TIMEOUT 120)
# The board top: Yosys reads and elaborates it (`make fpga` places and routes it).
string(REPLACE ";" " " board_source_list "${BDDA_BOARD_RTL_SOURCES}")
add_test(NAME rtl.yosys_board_top
         COMMAND ${BDDA_YOSYS} -q -p "read_verilog -I${BDDA_RTL_INCLUDE_DIR} ${board_source_list}; hierarchy -check -top bdda_board_top; proc")
set_tests_properties(rtl.yosys_board_top PROPERTIES LABELS rtl)

add_test(NAME rtl.icarus_board_top
         COMMAND ${BDDA_IVERILOG} -g2005 -I${BDDA_RTL_INCLUDE_DIR} -s bdda_board_top
                 -o ${CMAKE_CURRENT_BINARY_DIR}/board_top.vvp ${BDDA_BOARD_RTL_SOURCES})
set_tests_properties(rtl.icarus_board_top PROPERTIES LABELS rtl)

# `make fpga` / `cmake --build build --target fpga`: the board top placed and routed on the
# iCE40-HX8K breakout board's pins and packed into a bitstream, and the core; everything under
# build/rtl/fpga (report.md). Not part of the default build: nextpnr takes minutes.
add_custom_target(fpga
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/fpga/synth.sh ${CMAKE_CURRENT_BINARY_DIR}/fpga
          ${BDDA_RTL_INCLUDE_DIR}
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
  COMMENT "Yosys synth_ice40 + nextpnr-ice40 (HX8K ct256, breakout board pins) + icepack -> build/rtl/fpga"
  USES_TERMINAL)

# Gate-level netlists (issue 17): what synth_ice40 makes of the core (with the harness's
# parameters) and of the board top, written back as Verilog of iCE40 cells. tests/rtl and
# tests/fpga verilate them with the cell models of Yosys's share directory and run them through
# the same harness and board model as the RTL.
get_filename_component(yosys_bin_dir ${BDDA_YOSYS} DIRECTORY)
find_file(BDDA_ICE40_CELLS_SIM cells_sim.v
          PATHS ${yosys_bin_dir}/../share/yosys/ice40 /usr/share/yosys/ice40 NO_DEFAULT_PATH)
if(NOT BDDA_ICE40_CELLS_SIM)
  message(FATAL_ERROR "Yosys's iCE40 cell models (share/yosys/ice40/cells_sim.v) not found next "
                      "to ${BDDA_YOSYS}. Run scripts/setup.")
endif()
set(BDDA_GATE_DIR ${CMAKE_CURRENT_BINARY_DIR}/gate CACHE INTERNAL "gate-level netlists")
set(BDDA_CORE_GATE_V ${BDDA_GATE_DIR}/bdda_top_gate.v CACHE INTERNAL "")
set(BDDA_BOARD_GATE_V ${BDDA_GATE_DIR}/bdda_board_top_gate.v CACHE INTERNAL "")
string(REPLACE ";" " " core_source_list "${BDDA_RTL_SOURCES}")
set(core_gate_script "read_verilog -I${BDDA_RTL_INCLUDE_DIR} ${core_source_list}; chparam -set CLOCKS_PER_TICK 0 -set RING_LOG2 ${BDDA_RING_LOG2} -set MAX_TAPS_LOG2 ${BDDA_TAPS_LOG2_MAX} bdda_top; synth_ice40 -top bdda_top; write_verilog -noattr ${BDDA_CORE_GATE_V}")
set(board_gate_script "read_verilog -I${BDDA_RTL_INCLUDE_DIR} ${board_source_list}; synth_ice40 -top bdda_board_top; write_verilog -noattr ${BDDA_BOARD_GATE_V}")
# Verilator's CMake function reads its sources at configure time: the first configure makes the
# netlists (about a minute of Yosys); the build remakes them when the RTL changes.
file(MAKE_DIRECTORY ${BDDA_GATE_DIR})
foreach(gate core board)
  if(gate STREQUAL "core")
    set(netlist ${BDDA_CORE_GATE_V})
  else()
    set(netlist ${BDDA_BOARD_GATE_V})
  endif()
  if(NOT EXISTS ${netlist})
    message(STATUS "Yosys synth_ice40: ${netlist}")
    execute_process(COMMAND ${BDDA_YOSYS} -q -p "${${gate}_gate_script}" RESULT_VARIABLE rc
                    ERROR_VARIABLE err)
    if(NOT rc EQUAL 0)
      message(FATAL_ERROR "Yosys failed on the ${gate} netlist (${rc}): ${err}")
    endif()
  endif()
endforeach()
add_custom_command(
  OUTPUT ${BDDA_CORE_GATE_V}
  COMMAND ${BDDA_YOSYS} -q -l ${BDDA_GATE_DIR}/bdda_top_gate.log -p "${core_gate_script}"
  DEPENDS ${BDDA_RTL_SOURCES} ${BDDA_LIMITS_VH}
  COMMENT "Yosys synth_ice40: gate-level netlist of bdda_top"
  VERBATIM)
add_custom_command(
  OUTPUT ${BDDA_BOARD_GATE_V}
  COMMAND ${BDDA_YOSYS} -q -l ${BDDA_GATE_DIR}/bdda_board_top_gate.log -p "${board_gate_script}"
  DEPENDS ${BDDA_BOARD_RTL_SOURCES} ${BDDA_DPRAM_VH}
  COMMENT "Yosys synth_ice40: gate-level netlist of bdda_board_top"
  VERBATIM)
add_custom_target(bdda_gate_netlists DEPENDS ${BDDA_CORE_GATE_V} ${BDDA_BOARD_GATE_V})
