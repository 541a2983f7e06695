file(GLOB rtl_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
add_executable(rtl_tests ${rtl_tests})
target_link_libraries(rtl_tests PRIVATE bdda_rtl bdda_golden bdda_warnings GTest::gtest_main fmt::fmt)
target_compile_definitions(rtl_tests PRIVATE BDDA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(rtl_tests PROPERTIES LABELS rtl)

# The Icarus run of the same RTL (icarus_test.cpp) compiles the testbench at test time.
find_program(BDDA_IVERILOG iverilog)
find_program(BDDA_VVP vvp)
if(BDDA_IVERILOG AND BDDA_VVP)
  list(JOIN BDDA_RTL_SOURCES " " rtl_source_list)
  target_compile_definitions(rtl_tests PRIVATE BDDA_IVERILOG="${BDDA_IVERILOG}"
    BDDA_VVP="${BDDA_VVP}" BDDA_ICARUS_SOURCES="${BDDA_ICARUS_TB} ${rtl_source_list}")
endif()

add_test(NAME rtl.cli
         COMMAND ${CMAKE_COMMAND} -DBDDA=$<TARGET_FILE:bdda> -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
                 -DWORK=${CMAKE_CURRENT_BINARY_DIR}/cli
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/cli_rtl.cmake)
set_tests_properties(rtl.cli PROPERTIES LABELS rtl)

if(BDDA_IVERILOG AND BDDA_VVP)
  add_test(NAME rtl.icarus_fpga_top
           COMMAND ${CMAKE_COMMAND} -DIVERILOG=${BDDA_IVERILOG} -DVVP=${BDDA_VVP}
                   "-DSOURCES=${PROJECT_SOURCE_DIR}/testbench/tb_fpga_top.v;${BDDA_FPGA_SOURCES}"
                   -DWORK=${CMAKE_CURRENT_BINARY_DIR}/icarus_fpga_top
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/icarus_fpga_top.cmake)
  set_tests_properties(rtl.icarus_fpga_top PROPERTIES LABELS rtl)
endif()
