find_package(benchmark REQUIRED)
add_executable(sharc_bench sharc_bench.cpp)
target_link_libraries(sharc_bench PRIVATE bdda_sharc bdda_warnings benchmark::benchmark)
