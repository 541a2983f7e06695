# The sanitizer build in `make test` (issue 18: "CI runs it"): asan.quick builds the `asan`
# preset (ASan + LeakSanitizer + UBSan, Debug, build-asan/) and runs its tests labelled golden
# and robust, i.e. `scripts/asan-check --quick` (README, "Set-up"). It is one test of the normal
# build, as fuzz.build is for the clang build (tests/fuzz); the whole asan suite is
# `scripts/asan-check` without --quick.
if(BDDA_SANITIZE)
  return()  # the asan build itself: it does not build itself again
endif()
option(BDDA_ASAN_IN_TESTS "ctest runs the asan preset's quick subset (test asan.quick)" ON)
if(NOT BDDA_ASAN_IN_TESTS)
  return()
endif()
add_test(NAME asan.quick COMMAND ${PROJECT_SOURCE_DIR}/scripts/asan-check --quick -j 2)
# Measured (README): the build dominates; 45 min is the CI job's whole limit.
set_tests_properties(asan.quick PROPERTIES LABELS asan TIMEOUT 2700 PROCESSORS 2)
