# Profile files of the RTL models' PGO (pgo.cmake), cmake -P with STEP and the object dirs:
#   clear: remove the counts of earlier training runs (the instrumented code adds to them);
#   copy:  give each optimized object under MODEL_DIR the counts of the instrumented object of
#          the same source under TRAIN_MODEL_DIR.
foreach(var STEP TRAIN_MODEL_DIR MODEL_DIR)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "pgo_profile.cmake: ${var} is not set")
  endif()
endforeach()

if(STEP STREQUAL "clear")
  file(GLOB_RECURSE old ${TRAIN_MODEL_DIR}/*.gcda)
  if(old)
    file(REMOVE ${old})
  endif()
elseif(STEP STREQUAL "copy")
  set(count 0)
  file(GLOB_RECURSE profiles RELATIVE ${TRAIN_MODEL_DIR} ${TRAIN_MODEL_DIR}/*.gcda)
  foreach(profile ${profiles})
    get_filename_component(dir ${MODEL_DIR}/${profile} DIRECTORY)
    file(MAKE_DIRECTORY ${dir})
    file(COPY_FILE ${TRAIN_MODEL_DIR}/${profile} ${MODEL_DIR}/${profile})
    math(EXPR count "${count} + 1")
  endforeach()
  # The training must have written the counts of the models' evaluation (else the run did not
  # execute the instrumented code, and the optimized build would silently go without a profile).
  file(GLOB_RECURSE model_profiles ${TRAIN_MODEL_DIR}/*DepSet*.gcda)
  if(NOT model_profiles)
    message(FATAL_ERROR "pgo_profile.cmake: the training run wrote no counts of the models "
                        "under ${TRAIN_MODEL_DIR}")
  endif()
  message(STATUS "PGO: ${count} profiles copied")
else()
  message(FATAL_ERROR "pgo_profile.cmake: STEP must be clear or copy, not '${STEP}'")
endif()
