# The FPGA board variant (library bdda_sc_fpga): the verilated bdda_board_top (rtl/fpga/, built
# as C++ into bdda_rtl_model by testbench/) in our own SC_MODULE on the IDT7024's right port, and
# the board top with host, DPRAM and timer.
add_library(bdda_sc_fpga STATIC fpga_bdda.cpp fpga_board.cpp)
target_include_directories(bdda_sc_fpga PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
# Verilator's headers are not -Wextra clean: see them as system headers.
target_include_directories(bdda_sc_fpga SYSTEM PRIVATE ${PROJECT_BINARY_DIR}/testbench/verilated_board
                                                       ${VERILATOR_ROOT}/include)
target_link_libraries(bdda_sc_fpga PUBLIC bdda_sc_host bdda_sc_timer bdda_sc_idt7024 bdda_systemc
                                   PRIVATE bdda_rtl_model bdda_warnings)
bdda_cli_link(bdda_sc_fpga)
