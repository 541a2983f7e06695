# SHARC (ADSP-21062) toolchain: instruction table, assembler, disassembler, image I/O.
file(GLOB sharc_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(bdda_sharc STATIC ${sharc_sources})
target_include_directories(bdda_sharc PUBLIC ${PROJECT_SOURCE_DIR}/include
                                      PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(bdda_sharc PUBLIC bdda_base PRIVATE bdda_warnings)
bdda_cli_link(bdda_sharc)
