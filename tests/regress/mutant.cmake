# cmake -DBDDA=bdda -DWORK=dir -DMUTATION=MUT_... -DCOUNT=n [-DPATH=golden|fpga] -P mutant.cmake
# One mutation must make its campaign fail (docs/regress.md "Mutation score"): a firmware
# mutation (-D switch of firmware/bdda.asm) on the board path; with PATH, a mutation switched at
# run time by BDDA_MUTATION (the host's split rule, the FPGA's DPRAM engine) on that path.
file(REMOVE_RECURSE ${WORK})
if(PATH)
  set(run ${CMAKE_COMMAND} -E env BDDA_MUTATION=${MUTATION} ${BDDA} regress --paths ${PATH})
else()
  set(PATH board)
  set(run ${BDDA} regress --paths board --firmware-define ${MUTATION})
endif()
execute_process(COMMAND ${run} --count ${COUNT} --seed 1 --jobs 2 --stop-on-failure --out ${WORK}
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 1 OR NOT err MATCHES "fails on ${PATH}")
  message(FATAL_ERROR "${MUTATION} survived ${COUNT} cases (exit ${rc}):\n${out}${err}")
endif()
string(REGEX MATCH "case-[0-9]+-[0-9]+ \\([a-z_0-9]+\\) fails on ${PATH}[^\n]*" first "${err}")
message(STATUS "${MUTATION}: ${first}")
