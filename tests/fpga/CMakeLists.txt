# The FPGA board variant (sc_models/fpga/): host -> IDT7024 -> verilated RTL -> back, compared
# with the golden model. One SystemC elaboration per process (gtest_discover_tests runs each
# case alone; the sc_main runner of tests/sc forks when run by hand).
add_executable(fpga_board_tests board_test.cpp errors_test.cpp)
target_link_libraries(fpga_board_tests PRIVATE bdda_sc_gtest_main bdda_sc_fpga bdda_golden
                                               bdda_warnings)
target_include_directories(fpga_board_tests PRIVATE ${PROJECT_SOURCE_DIR}/firmware)
target_compile_definitions(fpga_board_tests PRIVATE BDDA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(fpga_board_tests PROPERTIES LABELS fpga
                     ENVIRONMENT SYSTEMC_DISABLE_COPYRIGHT_MESSAGE=1)

# The Verilog header generated from firmware/dpram_protocol.h, checked against the C header.
add_executable(fpga_constants_tests constants_test.cpp)
target_include_directories(fpga_constants_tests PRIVATE ${PROJECT_SOURCE_DIR}/firmware)
target_compile_definitions(fpga_constants_tests PRIVATE
  BDDA_DPRAM_H="${PROJECT_SOURCE_DIR}/firmware/dpram_protocol.h"
  BDDA_DPRAM_VH="${BDDA_RTL_INCLUDE_DIR}/bdda_dpram_protocol.vh")
target_link_libraries(fpga_constants_tests PRIVATE GTest::gtest_main bdda_warnings)
gtest_discover_tests(fpga_constants_tests PROPERTIES LABELS fpga)

add_test(NAME fpga.cli
         COMMAND ${CMAKE_COMMAND} -DBDDA=$<TARGET_FILE:bdda> -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
                 -DWORK=${CMAKE_CURRENT_BINARY_DIR}/cli
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/cli_board_fpga.cmake)
set_tests_properties(fpga.cli PROPERTIES LABELS fpga)
