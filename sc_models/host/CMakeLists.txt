# The host PC model (library bdda_sc_host), speaking firmware/dpram_protocol.h.
add_library(bdda_sc_host STATIC host.cpp dpram_protocol_names.cpp)
target_include_directories(bdda_sc_host PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..
                                               ${PROJECT_SOURCE_DIR}/firmware)
target_link_libraries(bdda_sc_host PUBLIC bdda_sc_idt7024 bdda_systemc PRIVATE bdda_warnings)
