# The paper reproduction report: plots (gnuplot) and the Markdown table.
file(GLOB report_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(bdda_report STATIC ${report_sources})
target_include_directories(bdda_report PUBLIC ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(bdda_report PUBLIC bdda_golden bdda_sharc PRIVATE bdda_io bdda_warnings
                                                                     fmt::fmt)
bdda_cli_link(bdda_report)
# Where `bdda paper` finds the GTKWave save files and the filters the build makes (waves/).
target_compile_definitions(bdda_report PRIVATE BDDA_GTKW_SAVE_DIR="${PROJECT_SOURCE_DIR}/waves"
                                               BDDA_GTKW_FILTER_DIR="${CMAKE_BINARY_DIR}/waves"
                                               BDDA_GTKW_SHOT="${PROJECT_SOURCE_DIR}/scripts/gtkwave-shot")
