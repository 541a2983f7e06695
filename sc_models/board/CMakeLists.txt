# Board-level models (library bdda_sc_board): the configuration, the DSP-side address decoder,
# the VCD trace file, the board top (ADSP-21062 + IDT7024 + timer + host) and the run helper.
add_library(bdda_sc_board STATIC external_bus.cpp vcd_trace.cpp board.cpp board_run.cpp)
target_include_directories(bdda_sc_board PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(bdda_sc_board PUBLIC bdda_sc_adsp21062 bdda_sc_host bdda_sc_timer
                                           bdda_sc_idt7024 bdda_sharc bdda_systemc
                                    PRIVATE bdda_warnings)
bdda_cli_link(bdda_sc_board)
