# The top level does not look up Google Benchmark; do it here (harmless if another part also does).
if(NOT TARGET benchmark::benchmark)
  find_package(benchmark REQUIRED)
endif()
add_executable(iss_bench iss_bench.cpp)
target_link_libraries(iss_bench PRIVATE bdda_sharc_iss bdda_sharc bdda_warnings benchmark::benchmark)
