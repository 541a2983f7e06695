find_package(benchmark REQUIRED)
add_executable(bench_rtl rtl_bench.cpp)
target_link_libraries(bench_rtl PRIVATE bdda_rtl bdda_golden bdda_warnings benchmark::benchmark)
