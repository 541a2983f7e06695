# Compiler profile-guided optimization (PGO) of the RTL core's models (docs/fpga.md "Speed";
# Verilator's manual, "Benchmarking & Optimization", suggests it for a model that runs many
# simulations). The build makes an instrumented copy of the checked and fast models
# (-fprofile-generate), runs it through the harness on a training program (pgo_train.cpp:
# examples/mixed.nc, not the benchmark's paper case), and compiles the real models with the
# counts it recorded (-fprofile-use): GCC then lays out each clock's evaluation for the
# branches the design really takes. With -fprofile-partial-training
# code the training never ran (the board model, FST tracing) is optimized as without a profile.
# Release builds with GCC only: the sanitizers, Debug and other compilers build without it.
if(CMAKE_BUILD_TYPE STREQUAL "Release" AND NOT BDDA_SANITIZE AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  set(bdda_rtl_pgo_default ON)
else()
  set(bdda_rtl_pgo_default OFF)
endif()
option(BDDA_RTL_PGO "Profile-guided optimization of the RTL models (Release, GCC)"
       ${bdda_rtl_pgo_default})
set(BDDA_RTL_PGO_ON ${BDDA_RTL_PGO})
if(BDDA_RTL_PGO_ON AND NOT (CMAKE_BUILD_TYPE STREQUAL "Release" AND NOT BDDA_SANITIZE AND
                             CMAKE_CXX_COMPILER_ID STREQUAL "GNU"))
  message(STATUS "bdda: BDDA_RTL_PGO needs a Release build with GCC and no sanitizer: off")
  set(BDDA_RTL_PGO_ON OFF)
endif()

# bdda_rtl_pgo(TRAIN_MODEL t MODEL m PROGRAM file.nc): t holds the verilated sources (verilate()
# was called on it); m compiles the same sources with the profile of a training run. The
# harness itself (our code, -Werror) is not profiled: it is a twentieth of the time per clock.
function(bdda_rtl_pgo)
  cmake_parse_arguments(arg "" "TRAIN_MODEL;MODEL;PROGRAM" "" ${ARGN})
  set(here ${CMAKE_CURRENT_SOURCE_DIR})
  set(objects ${CMAKE_CURRENT_BINARY_DIR}/CMakeFiles)
  # The same source files (same paths: GCC's profile checks each function's file and line).
  get_target_property(sources ${arg_TRAIN_MODEL} SOURCES)
  list(FILTER sources INCLUDE REGEX "\\.(c|cpp)$")
  target_sources(${arg_MODEL} PRIVATE ${sources})
  get_target_property(model_includes ${arg_TRAIN_MODEL} INCLUDE_DIRECTORIES)
  target_include_directories(${arg_MODEL} PUBLIC ${model_includes})

  # The training driver with the harness, on the instrumented models.
  set(trainer ${arg_TRAIN_MODEL}_run)
  add_executable(${trainer} ${here}/pgo_train.cpp ${here}/harness.cpp ${here}/fst_output.cpp)
  target_include_directories(${trainer} PRIVATE ${here}/include)
  target_include_directories(${trainer} SYSTEM PRIVATE ${model_includes})
  target_link_libraries(${trainer} PRIVATE ${arg_TRAIN_MODEL} bdda_golden bdda_io bdda_warnings
                                           fmt::fmt)
  # The same code generation as the optimized objects (their control flow must match the counts).
  get_target_property(pic ${arg_MODEL} POSITION_INDEPENDENT_CODE)
  set_property(TARGET ${arg_TRAIN_MODEL} PROPERTY POSITION_INDEPENDENT_CODE ${pic})
  target_compile_options(${arg_TRAIN_MODEL} PRIVATE -fprofile-generate)
  if(BDDA_RTL_IPO)  # the training library holds LTO objects only: its program links with LTO
    set_property(TARGET ${arg_TRAIN_MODEL} ${trainer} PROPERTY INTERPROCEDURAL_OPTIMIZATION TRUE)
  endif()
  target_link_options(${trainer} PRIVATE -fprofile-generate)
  # No compiler launcher on the two models: GCC keys each function's counts to the source path
  # it was given, and ccache rewrites paths (base_dir) for the instrumented compile but passes
  # them unchanged for -fprofile-use, which it does not cache: the counts would not match.
  set_property(TARGET ${arg_TRAIN_MODEL} ${arg_MODEL} PROPERTY CXX_COMPILER_LAUNCHER "")

  # Run it; each object's counts (NAME.gcda beside NAME.o) go where the optimized build's object
  # of the same source looks for them.
  set(stamp ${CMAKE_CURRENT_BINARY_DIR}/pgo_profile.stamp)
  set(copy -DTRAIN_MODEL_DIR=${objects}/${arg_TRAIN_MODEL}.dir
           -DMODEL_DIR=${objects}/${arg_MODEL}.dir)
  add_custom_command(
    OUTPUT ${stamp}
    COMMAND ${CMAKE_COMMAND} ${copy} -DSTEP=clear -P ${here}/pgo_profile.cmake
    COMMAND $<TARGET_FILE:${trainer}> ${arg_PROGRAM}
    COMMAND ${CMAKE_COMMAND} ${copy} -DSTEP=copy -P ${here}/pgo_profile.cmake
    COMMAND ${CMAKE_COMMAND} -E touch ${stamp}
    DEPENDS ${trainer} ${arg_PROGRAM} ${here}/pgo_profile.cmake
    COMMENT "PGO: training run of the instrumented RTL models on ${arg_PROGRAM}"
    VERBATIM)
  add_custom_target(${arg_TRAIN_MODEL}_profile DEPENDS ${stamp})
  add_dependencies(${arg_MODEL} ${arg_TRAIN_MODEL}_profile)
  # A file without counts (the board model) compiles as without a profile.
  target_compile_options(${arg_MODEL} PRIVATE -fprofile-use -fprofile-partial-training
                                              -Wno-missing-profile)
endfunction()
