# The real firmware (firmware/bdda.asm) on the SystemC board, against the golden model: its
# error paths, its commands, random programs, slow clocks; each test in its own process (one
# SystemC elaboration per process). Every test records the instruction addresses the DSP ran
# (firmware_run.h) and the coverage gate checks that together they ran every instruction.
set(BDDA_FIRMWARE_COVERAGE_DIR ${CMAKE_CURRENT_BINARY_DIR}/coverage)

# Empties the coverage folder before any firmware test runs (no file of an earlier run counts).
add_test(NAME firmware.coverage_clean
         COMMAND ${CMAKE_COMMAND} -E rm -rf ${BDDA_FIRMWARE_COVERAGE_DIR})
set_tests_properties(firmware.coverage_clean PROPERTIES FIXTURES_SETUP firmware_coverage_clean
                     LABELS firmware)

function(bdda_firmware_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE bdda_sc_gtest_main bdda_sc_board bdda_golden
                        bdda_warnings)
  target_compile_definitions(${name} PRIVATE
                             BDDA_FIRMWARE_IMAGE="${BDDA_FIRMWARE_IMAGE_bdda}"
                             BDDA_FIRMWARE_COVERAGE_DIR="${BDDA_FIRMWARE_COVERAGE_DIR}")
  add_dependencies(${name} firmware_bdda)
  gtest_discover_tests(${name} PROPERTIES LABELS firmware
                       ENVIRONMENT SYSTEMC_DISABLE_COPYRIGHT_MESSAGE=1
                       FIXTURES_REQUIRED firmware_coverage_clean
                       FIXTURES_SETUP firmware_coverage)
endfunction()

bdda_firmware_test(firmware_fault_tests fault_test.cpp)
# The stack-overflow tests assemble the firmware with a fault switch (docs/faults.md).
target_link_libraries(firmware_fault_tests PRIVATE bdda_sharc)
target_compile_definitions(firmware_fault_tests PRIVATE
                           BDDA_FIRMWARE_SOURCE_DIR="${PROJECT_SOURCE_DIR}/firmware")
bdda_firmware_test(firmware_command_tests command_test.cpp)
bdda_firmware_test(firmware_random_tests random_program_test.cpp)
bdda_firmware_test(firmware_clock_tests clock_test.cpp)

# The gate: after every test above (they are its fixture's set-up), from the listing and map of
# the firmware built with the project.
add_executable(firmware_coverage_gate coverage_gate_test.cpp)
target_link_libraries(firmware_coverage_gate PRIVATE GTest::gtest_main bdda_warnings)
target_compile_definitions(firmware_coverage_gate PRIVATE
                           BDDA_FIRMWARE_DIR="${BDDA_FIRMWARE_DIR}"
                           BDDA_FIRMWARE_COVERAGE_DIR="${BDDA_FIRMWARE_COVERAGE_DIR}")
add_dependencies(firmware_coverage_gate firmware_bdda)
add_test(NAME firmware.coverage_gate COMMAND firmware_coverage_gate)
set_tests_properties(firmware.coverage_gate PROPERTIES FIXTURES_REQUIRED firmware_coverage
                     LABELS firmware)
