# SystemC model tests: one executable per model, each with the sc_main GoogleTest runner.
# Every case runs as its own process (one SystemC elaboration per process, cosim.md §4.4).
add_library(bdda_sc_gtest_main OBJECT sc_gtest_main.cpp)
target_link_libraries(bdda_sc_gtest_main PUBLIC bdda_systemc GTest::gtest PRIVATE bdda_warnings)

function(bdda_sc_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE bdda_sc_gtest_main ${BDDA_SC_TEST_LIBS} bdda_warnings)
  gtest_discover_tests(${name} PROPERTIES LABELS sc
                       ENVIRONMENT SYSTEMC_DISABLE_COPYRIGHT_MESSAGE=1)
endfunction()

set(BDDA_SC_TEST_LIBS bdda_sc_idt7024)
bdda_sc_test(sc_idt7024_tests idt7024_test.cpp)

set(BDDA_SC_TEST_LIBS bdda_sc_timer)
bdda_sc_test(sc_timer_tests timer_test.cpp)

set(BDDA_SC_TEST_LIBS bdda_sc_host bdda_sc_timer)
bdda_sc_test(sc_host_tests host_test.cpp)

set(BDDA_SC_TEST_LIBS bdda_sc_board)
bdda_sc_test(sc_trace_tests trace_test.cpp)

# The protocol header and its document, without SystemC.
add_executable(sc_protocol_tests protocol_test.cpp)
target_include_directories(sc_protocol_tests PRIVATE ${PROJECT_SOURCE_DIR}/firmware)
target_compile_definitions(sc_protocol_tests PRIVATE BDDA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(sc_protocol_tests PRIVATE GTest::gtest_main bdda_warnings)
gtest_discover_tests(sc_protocol_tests PROPERTIES LABELS sc)

set(BDDA_SC_TEST_LIBS bdda_sc_board)
bdda_sc_test(sc_board_tests external_bus_test.cpp)
