# The top level does not look up Google Benchmark; do it here (harmless if another part also does).
if(NOT TARGET benchmark::benchmark)
  find_package(benchmark REQUIRED)
endif()
add_executable(bench_iss iss_bench.cpp)
target_link_libraries(bench_iss PRIVATE bdda_sharc_iss bdda_sharc bdda_warnings benchmark::benchmark)
