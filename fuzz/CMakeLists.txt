# libFuzzer targets (docs/fuzzing.md). Configured only by the `fuzz` preset (BDDA_FUZZ=ON, clang):
# it builds the libraries the targets need — base, golden model, SHARC toolchain, ISS core — with
# -fsanitize=fuzzer-no-link,address,undefined and nothing else of the project (no SystemC, no
# Verilator), so the normal gcc build is untouched.
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "BDDA_FUZZ needs clang (libFuzzer): configure with CMAKE_CXX_COMPILER=clang++")
endif()

# Every sanitizer report is fatal: a UB report must fail the run like a crash does.
set(fuzz_flags -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer -g)
add_compile_options(-fsanitize=fuzzer-no-link ${fuzz_flags})
add_link_options(${fuzz_flags})

add_subdirectory(${PROJECT_SOURCE_DIR}/src/base ${CMAKE_BINARY_DIR}/base)
add_subdirectory(${PROJECT_SOURCE_DIR}/src/io ${CMAKE_BINARY_DIR}/io)
add_subdirectory(${PROJECT_SOURCE_DIR}/src/golden ${CMAKE_BINARY_DIR}/golden)
add_subdirectory(${PROJECT_SOURCE_DIR}/src/sharc ${CMAKE_BINARY_DIR}/sharc)
add_subdirectory(${PROJECT_SOURCE_DIR}/sc_models/adsp21062/core ${CMAKE_BINARY_DIR}/iss)

# bdda_fuzz_target(<name> <source> LIBS...): executable bin/fuzz_<name>.
function(bdda_fuzz_target name source)
  add_executable(fuzz_${name} ${source} ${ARGN})
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  target_link_libraries(fuzz_${name} PRIVATE bdda_warnings)
  target_include_directories(fuzz_${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}
                                                  ${PROJECT_SOURCE_DIR}/firmware)
  target_compile_definitions(fuzz_${name} PRIVATE
                             BDDA_FIRMWARE_SOURCE="${PROJECT_SOURCE_DIR}/firmware/bdda.asm"
                             BDDA_FIRMWARE_DIR="${PROJECT_SOURCE_DIR}/firmware")
endfunction()

bdda_fuzz_target(gcode gcode_fuzzer.cpp)
target_link_libraries(fuzz_gcode PRIVATE bdda_golden)
bdda_fuzz_target(nurbs nurbs_fuzzer.cpp)
target_link_libraries(fuzz_nurbs PRIVATE bdda_golden)
bdda_fuzz_target(asm asm_fuzzer.cpp)
target_link_libraries(fuzz_asm PRIVATE bdda_sharc)
bdda_fuzz_target(image image_fuzzer.cpp)
target_link_libraries(fuzz_image PRIVATE bdda_sharc)
bdda_fuzz_target(disasm disasm_fuzzer.cpp)
target_link_libraries(fuzz_disasm PRIVATE bdda_sharc)
bdda_fuzz_target(blocks blocks_fuzzer.cpp dpram_harness.cpp)
target_link_libraries(fuzz_blocks PRIVATE bdda_sharc_iss bdda_golden)
