# cmake -DBDDA=bdda -DFIRMWARE=firmware/bdda.asm -DWORK=dir -DFAULT=FAULT_... -DEXPECT=regex
#       -P board_fault.cmake
# A fault the DSP board must refuse with a named error (docs/faults.md): the firmware assembled
# with the fault switch runs the paper's case on the board; bdda board must exit 1 naming the
# error, and the samples before it (FAULT_AFTER_TICKS = 3 ticks) must be the golden ones.
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK})
get_filename_component(fw_dir ${FIRMWARE} DIRECTORY)
execute_process(COMMAND ${BDDA} sharc-as ${FIRMWARE} -I ${fw_dir} -D ${FAULT} -o ${WORK}/fw.img
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "sharc-as -D ${FAULT} failed (${rc}):\n${out}${err}")
endif()
execute_process(COMMAND ${BDDA} board --case paper --firmware ${WORK}/fw.img
                        --trace ${WORK}/board.csv
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 1 OR NOT err MATCHES "${EXPECT}")
  message(FATAL_ERROR "${FAULT}: expected exit 1 and '${EXPECT}', got ${rc}:\n${out}${err}")
endif()
execute_process(COMMAND ${BDDA} golden --case paper --trace ${WORK}/golden.csv
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "bdda golden failed (${rc}):\n${out}${err}")
endif()
file(STRINGS ${WORK}/board.csv board)
file(STRINGS ${WORK}/golden.csv golden)
list(LENGTH board n)
if(NOT n EQUAL 4)  # the header and the samples of ticks 1-3
  message(FATAL_ERROR "${FAULT}: ${n} lines in board.csv, expected the header and 3 samples")
endif()
list(SUBLIST golden 0 4 head)
if(NOT board STREQUAL head)
  message(FATAL_ERROR "${FAULT}: the samples before the fault differ from golden:\n${board}\n${head}")
endif()
message(STATUS "${FAULT}: ${err}")
