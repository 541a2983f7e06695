find_package(benchmark REQUIRED)
add_executable(bench_golden golden_bench.cpp)
target_link_libraries(bench_golden PRIVATE bdda_golden bdda_warnings benchmark::benchmark)
