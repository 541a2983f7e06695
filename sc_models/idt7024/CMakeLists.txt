# IDT7024 4K x 16 dual-port RAM model (library bdda_sc_idt7024).
add_library(bdda_sc_idt7024 STATIC idt7024.cpp)
target_include_directories(bdda_sc_idt7024 PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..
                                                  ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(bdda_sc_idt7024 PUBLIC bdda_systemc PRIVATE bdda_warnings)
