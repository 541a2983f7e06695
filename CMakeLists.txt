cmake_minimum_required(VERSION 3.25)
project(bdda VERSION 0.1.0 LANGUAGES C CXX)

# Debian's libsystemc 2.3.4 is built as C++17 (sc_api_version_2_3_4_cxx201703L):
# any other standard fails to link, so the whole project is C++17.
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(BDDA_SANITIZE "Build with AddressSanitizer and UBSan" OFF)
option(BDDA_BUILD_BENCH "Build the Google Benchmarks in bench/" ON)

set(THREADS_PREFER_PTHREAD_FLAG ON)
find_package(Threads REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(fmt REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(CLI11 CONFIG REQUIRED)
find_package(GTest REQUIRED)
# SHA-256 of traces (the contract's digest) from libcrypto (Debian: libssl-dev).
find_package(OpenSSL REQUIRED COMPONENTS Crypto)
find_package(PkgConfig REQUIRED)
# Debian's SystemC has no CMake package, only pkg-config's systemc.pc.
pkg_check_modules(SYSTEMC REQUIRED IMPORTED_TARGET systemc)
add_library(bdda_systemc INTERFACE)
target_link_libraries(bdda_systemc INTERFACE PkgConfig::SYSTEMC Threads::Threads)
# SystemC headers are not -Werror clean: include them as system headers.
get_target_property(systemc_includes PkgConfig::SYSTEMC INTERFACE_INCLUDE_DIRECTORIES)
if(systemc_includes)
  target_include_directories(bdda_systemc SYSTEM INTERFACE ${systemc_includes})
endif()

# Warnings as errors on our own code only (never on generated or third-party code).
add_library(bdda_warnings INTERFACE)
target_compile_options(bdda_warnings INTERFACE -Wall -Wextra -Werror)

if(BDDA_SANITIZE)
  # -O1, as the AddressSanitizer documentation recommends: -O0 made the ISS-heavy tests 25x slower
  # than Release (the whole preset did not fit in a session), -O1 keeps every check and the
  # stack traces usable. Debug's assertions stay on (no NDEBUG).
  add_compile_options(-O1 -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  # gcc 12 with -fsanitize at -O1 warns maybe-uninitialized inside libstdc++'s std::regex
  # (bits/std_function.h, regex_automaton.h: _State's move of an unset std::function), a known
  # false positive of the instrumented code; the Release build keeps the warning.
  add_compile_options(-Wno-maybe-uninitialized)
  add_link_options(-fsanitize=address,undefined)
endif()

enable_testing()

# Parts call bdda_cli_link(lib...) so that the bdda CLI links their libraries.
function(bdda_cli_link)
  set_property(GLOBAL APPEND PROPERTY BDDA_CLI_LIBRARIES ${ARGN})
endfunction()
include(GoogleTest)

# The limits (B as log2, taps as log2, feed, block |delta|) from their one definition,
# firmware/bdda_limits.h: CMake variables BDDA_RING_LOG2, BDDA_TAPS_LOG2_MAX, ... for the
# Verilator and Yosys parameters (docs/contract.md §5, table of limits), their names in
# BDDA_LIMIT_NAMES (rtl/fpga/dpram_protocol_vh.cmake writes them as Verilog defines).
file(STRINGS ${CMAKE_CURRENT_SOURCE_DIR}/firmware/bdda_limits.h bdda_limit_lines
     REGEX "^#define BDDA_[A-Z0-9_]+ ")
set(BDDA_LIMIT_NAMES "")
foreach(line IN LISTS bdda_limit_lines)
  if(NOT line MATCHES "^#define (BDDA_[A-Z0-9_]+) +([0-9]+)( |/|$)")
    message(FATAL_ERROR "firmware/bdda_limits.h: not a plain decimal define: ${line}")
  endif()
  set(${CMAKE_MATCH_1} ${CMAKE_MATCH_2})
  list(APPEND BDDA_LIMIT_NAMES ${CMAKE_MATCH_1})
endforeach()
foreach(limit BDDA_RING_LOG2 BDDA_TAPS_LOG2_MAX BDDA_FEED_MAX BDDA_BLOCK_DELTA_MAX)
  if(NOT DEFINED ${limit})
    message(FATAL_ERROR "firmware/bdda_limits.h does not define ${limit}")
  endif()
endforeach()
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS
                                       ${CMAKE_CURRENT_SOURCE_DIR}/firmware/bdda_limits.h)

# src/, sc_models/, tests/, bench/: a part registers itself simply by having a CMakeLists.txt in
# a folder of its own there; the parts are added in name order.
macro(bdda_add_parts)
  file(GLOB part_lists CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*/CMakeLists.txt)
  list(SORT part_lists)
  foreach(part_list ${part_lists})
    get_filename_component(part_dir ${part_list} DIRECTORY)
    add_subdirectory(${part_dir})
  endforeach()
endmacro()

# The `fuzz` preset (clang): only the libFuzzer targets and the libraries they need (fuzz/).
option(BDDA_FUZZ "Build only the libFuzzer targets of fuzz/ (clang)" OFF)
if(BDDA_FUZZ)
  add_subdirectory(fuzz)
  return()
endif()

add_subdirectory(src)
foreach(part sc_models rtl testbench firmware waves)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${part}/CMakeLists.txt)
    add_subdirectory(${part})
  endif()
endforeach()
if(BDDA_SANITIZE AND TARGET bdda_rtl_model)
  # Verilator's bundled FST writer (gtkwave/fstapi.c, #included by verilated_fst_c.cpp) packs
  # values into byte buffers through unaligned uint32_t stores (fstapi.c: `*(uint32_t *)(pnt) =
  # ...` in fstWriterEmitValueChange) on purpose; x86 allows them, and UBSan's alignment check
  # stops every --fst run. Third-party code: only that check, only in that file, is off.
  set_source_files_properties(${VERILATOR_ROOT}/include/verilated_fst_c.cpp
                              TARGET_DIRECTORY bdda_rtl_model
                              PROPERTIES COMPILE_OPTIONS -fno-sanitize=alignment)
  # The same on purpose in Verilator's trace buffer: the generated *__Trace__*.cpp files load
  # 64-bit signal values (QData) from the uint32_t change buffer at 4-byte offsets
  # (verilated_trace.h, chgQData); and fstapi.c's variable-length encoding of signed time and
  # value deltas shifts negative numbers left (fstapi.c:1663, fstWriterFlushContextPrivate2),
  # well defined on gcc (two's complement) and in C++20. Verilated and Verilator code only: these
  # two checks (alignment, shift-base) are off for the model libraries, which hold nothing of
  # ours (testbench/CMakeLists.txt).
  foreach(model bdda_rtl_model bdda_rtl_cov_model)
    if(TARGET ${model})
      target_compile_options(${model} PRIVATE -fno-sanitize=alignment,shift-base)
    endif()
  endforeach()
endif()
add_subdirectory(apps)
add_subdirectory(tests)
if(BDDA_BUILD_BENCH)
  add_subdirectory(bench)
endif()
