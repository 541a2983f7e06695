# SystemC model benchmarks. One executable per model: SystemC elaborates once per process.
find_package(benchmark REQUIRED)

add_library(bdda_sc_bench_main OBJECT sc_bench_main.cpp)
target_link_libraries(bdda_sc_bench_main PUBLIC bdda_systemc benchmark::benchmark
                                         PRIVATE bdda_warnings)

function(bdda_sc_bench name source)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE bdda_sc_bench_main ${ARGN} bdda_warnings)
endfunction()

bdda_sc_bench(bench_sc_dpram dpram_bench.cpp bdda_sc_idt7024)
bdda_sc_bench(bench_sc_timer timer_bench.cpp bdda_sc_timer)
bdda_sc_bench(bench_sc_protocol protocol_bench.cpp bdda_sc_host bdda_sc_timer)
# The protocol bench reuses the test bench (host + DPRAM + timer + fake DSP).
target_include_directories(bench_sc_protocol PRIVATE ${PROJECT_SOURCE_DIR}/tests/sc)

# The ADSP-21062 model on the board's bus with the timer: (a) idling between ticks, (b) computing.
foreach(mode idle_tick compute)
  bdda_sc_bench(bench_sc_board_${mode} board_bench.cpp bdda_sc_board)
  target_compile_definitions(bench_sc_board_${mode} PRIVATE BDDA_FIRMWARE_DIR="${BDDA_FIRMWARE_DIR}"
                             BDDA_BENCH_FIRMWARE="test_${mode}")
  add_dependencies(bench_sc_board_${mode} firmware_test_${mode})
endforeach()

# The whole board with the real firmware (firmware/bdda.asm) on a long program.
bdda_sc_bench(bench_sc_board_firmware board_firmware_bench.cpp bdda_sc_board)
target_compile_definitions(bench_sc_board_firmware PRIVATE
                           BDDA_FIRMWARE_IMAGE="${BDDA_FIRMWARE_IMAGE_bdda}")
add_dependencies(bench_sc_board_firmware firmware_bdda)
