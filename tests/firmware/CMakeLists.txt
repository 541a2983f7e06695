# The real firmware (firmware/bdda.asm) on the SystemC board: its error paths, each in its own
# process (one SystemC elaboration per process), against the golden model.
add_executable(firmware_fault_tests fault_test.cpp)
target_link_libraries(firmware_fault_tests PRIVATE bdda_sc_gtest_main bdda_sc_board bdda_golden
                      bdda_warnings)
target_compile_definitions(firmware_fault_tests PRIVATE
                           BDDA_FIRMWARE_IMAGE="${BDDA_FIRMWARE_IMAGE_bdda}")
add_dependencies(firmware_fault_tests firmware_bdda)
gtest_discover_tests(firmware_fault_tests PROPERTIES LABELS firmware
                     ENVIRONMENT SYSTEMC_DISABLE_COPYRIGHT_MESSAGE=1)
