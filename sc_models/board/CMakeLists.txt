# Board-level support (library bdda_sc_board): the configuration, the DSP-side address decoder
# and the VCD trace file.
# The board top with the ADSP-21062 model joins this library when the ISS is ready.
add_library(bdda_sc_board STATIC external_bus.cpp vcd_trace.cpp)
target_include_directories(bdda_sc_board PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(bdda_sc_board PUBLIC bdda_sc_host bdda_sc_timer bdda_sc_idt7024 bdda_systemc
                                    PRIVATE bdda_warnings)
