# The FPGA variant's harnesses: the Verilator C++ harness (library bdda_rtl, used by `bdda rtl`,
# the tests and the benchmark) and the Icarus testbench (tests/rtl).
find_package(verilator REQUIRED)

# The verilated models, in one library (one copy of the Verilator runtime per program: two
# libraries of verilated code in one program clash), apart from our code so that our warning
# flags never reach generated code. The checked model (bdda::rtl::Model::checked): FST tracing
# compiled in, the RTL's assertions (--assert), ticks from the harness (CLOCKS_PER_TICK = 0,
# tick_in), the ring and the taps of firmware/bdda_limits.h.
set(BDDA_RTL_VDIR ${CMAKE_CURRENT_BINARY_DIR}/verilated)
add_library(bdda_rtl_model STATIC)
# With profile-guided optimization (pgo.cmake) the core's two models are verilated onto the
# training library, which owns their generated sources; bdda_rtl_model compiles the same files.
include(${CMAKE_CURRENT_SOURCE_DIR}/pgo.cmake)
set(core_model_target bdda_rtl_model)
if(BDDA_RTL_PGO_ON)
  add_library(bdda_rtl_model_train STATIC)
  set(core_model_target bdda_rtl_model_train)
endif()
verilate(${core_model_target} TRACE_FST
  PREFIX Vbdda_top
  TOP_MODULE bdda_top
  DIRECTORY ${BDDA_RTL_VDIR}
  SOURCES ${BDDA_RTL_SOURCES}
  INCLUDE_DIRS ${BDDA_RTL_INCLUDE_DIR}
  VERILATOR_ARGS -Wall -O3 --x-assign unique --x-initial unique --timescale 1ns/1ns
                 --assert +define+BDDA_ASSERTIONS
                 ${BDDA_CORE_PARAMETERS})
# The same core for speed (bdda::rtl::Model::fast, bench_rtl): no tracing, no assertions, X as 0.
set(BDDA_RTL_FAST_VDIR ${CMAKE_CURRENT_BINARY_DIR}/verilated_fast)
verilate(${core_model_target}
  PREFIX Vbdda_top_fast
  TOP_MODULE bdda_top
  DIRECTORY ${BDDA_RTL_FAST_VDIR}
  SOURCES ${BDDA_RTL_SOURCES}
  INCLUDE_DIRS ${BDDA_RTL_INCLUDE_DIR}
  VERILATOR_ARGS -Wall -O3 --x-assign fast --x-initial fast --timescale 1ns/1ns
                 ${BDDA_CORE_PARAMETERS})
# The board variant's top (sc_models/fpga/ wraps it), in the same library so that the program
# has one copy of the Verilator runtime.
set(BDDA_BOARD_VDIR ${CMAKE_CURRENT_BINARY_DIR}/verilated_board)
verilate(bdda_rtl_model TRACE_FST
  PREFIX Vbdda_board_top
  TOP_MODULE bdda_board_top
  DIRECTORY ${BDDA_BOARD_VDIR}
  SOURCES ${BDDA_BOARD_RTL_SOURCES}
  INCLUDE_DIRS ${BDDA_RTL_INCLUDE_DIR}
  VERILATOR_ARGS -Wall -O3 --x-assign unique --x-initial unique --timescale 1ns/1ns
                 --assert +define+BDDA_ASSERTIONS)
set_target_properties(bdda_rtl_model PROPERTIES POSITION_INDEPENDENT_CODE ON)

# fst_output.cpp: FST waves through bdda_io's OutputFile, checked with the bundled FST reader.
add_library(bdda_rtl STATIC ${CMAKE_CURRENT_SOURCE_DIR}/harness.cpp
                            ${CMAKE_CURRENT_SOURCE_DIR}/fst_output.cpp)
target_include_directories(bdda_rtl PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
# Verilator's headers are not -Wextra clean: see them as system headers.
target_include_directories(bdda_rtl SYSTEM PRIVATE ${BDDA_RTL_VDIR} ${BDDA_RTL_FAST_VDIR}
                                                    ${VERILATOR_ROOT}/include)
target_link_libraries(bdda_rtl PUBLIC bdda_golden PRIVATE bdda_rtl_model bdda_io bdda_warnings
                                                          fmt::fmt)
bdda_cli_link(bdda_rtl)

# Link-time optimization of the models and the harness in Release builds (CMake's portable IPO
# switch; the compiler's own LTO flags): the harness's clock loop, the model's eval(), Verilator's
# scheduling and the rising edge's logic sit in different files, and inlining them into each
# other takes about 15 % off the time per clock (docs/fpga.md "Speed"). Programs that link these
# libraries are optimized at their link. Not with the sanitizers (their flags differ per file).
if(CMAKE_BUILD_TYPE STREQUAL "Release" AND NOT BDDA_SANITIZE)
  include(CheckIPOSupported)
  check_ipo_supported(RESULT bdda_ipo_supported OUTPUT bdda_ipo_output LANGUAGES CXX)
  if(bdda_ipo_supported)
    set_property(TARGET bdda_rtl_model bdda_rtl PROPERTY INTERPROCEDURAL_OPTIMIZATION TRUE)
    set(BDDA_RTL_IPO TRUE)
  else()
    message(STATUS "bdda: no link-time optimization of the RTL models: ${bdda_ipo_output}")
  endif()
endif()

if(BDDA_RTL_PGO_ON)
  bdda_rtl_pgo(TRAIN_MODEL bdda_rtl_model_train MODEL bdda_rtl_model
               PROGRAM ${PROJECT_SOURCE_DIR}/examples/mixed.nc)
endif()

# The coverage build of the same model (line and toggle coverage, `verilator_coverage`) and a
# harness compiled against it, for the regression campaign's RTL coverage (docs/regress.md).
set(BDDA_RTL_COV_VDIR ${CMAKE_CURRENT_BINARY_DIR}/verilated_cov)
add_library(bdda_rtl_cov_model STATIC)
verilate(bdda_rtl_cov_model COVERAGE TRACE_FST
  PREFIX Vbdda_top
  TOP_MODULE bdda_top
  DIRECTORY ${BDDA_RTL_COV_VDIR}
  SOURCES ${BDDA_RTL_SOURCES}
  INCLUDE_DIRS ${BDDA_RTL_INCLUDE_DIR}
  VERILATOR_ARGS -Wall -O1 --coverage-line --coverage-toggle --x-assign unique --x-initial unique
                 --timescale 1ns/1ns ${BDDA_CORE_PARAMETERS})
add_library(bdda_rtl_cov STATIC ${CMAKE_CURRENT_SOURCE_DIR}/harness.cpp)
target_compile_definitions(bdda_rtl_cov PRIVATE BDDA_RTL_COVERAGE VM_COVERAGE=1)
target_include_directories(bdda_rtl_cov PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_include_directories(bdda_rtl_cov SYSTEM PRIVATE ${BDDA_RTL_COV_VDIR} ${VERILATOR_ROOT}/include)
target_link_libraries(bdda_rtl_cov PUBLIC bdda_golden PRIVATE bdda_rtl_cov_model bdda_warnings fmt::fmt)

set(BDDA_ICARUS_TB ${CMAKE_CURRENT_SOURCE_DIR}/tb_bdda.v CACHE INTERNAL "Icarus testbench")
