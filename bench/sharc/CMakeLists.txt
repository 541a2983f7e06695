find_package(benchmark REQUIRED)
add_executable(bench_sharc sharc_bench.cpp)
target_link_libraries(bench_sharc PRIVATE bdda_sharc bdda_warnings benchmark::benchmark)
