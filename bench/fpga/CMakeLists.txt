# The FPGA board variant (sc_models/fpga/) on the paper case: one SystemC elaboration per
# process, so one run per executable (the sc_main runner of bench/sc).
add_executable(bench_fpga_board fpga_board_bench.cpp)
target_link_libraries(bench_fpga_board PRIVATE bdda_sc_bench_main bdda_sc_fpga bdda_golden
                                               bdda_warnings)
