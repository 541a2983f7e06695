# cmake -DBDDA=... -DOUT=... -P paper_passes.cmake
# `bdda paper` on the paper case: exit 0, prints both report paths, writes them, and the report
# says PASSED with every path equal to golden, with a GTKWave screenshot of each path's waves.
execute_process(COMMAND ${BDDA} paper --out ${OUT} RESULT_VARIABLE rc OUTPUT_VARIABLE out
                ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "bdda paper exited ${rc}:\n${out}\n${err}")
endif()
foreach(file index.md index.html)
  string(FIND "${out}" "${OUT}/${file}" at)
  if(at EQUAL -1 OR NOT EXISTS ${OUT}/${file})
    message(FATAL_ERROR "bdda paper did not write or name ${OUT}/${file}:\n${out}")
  endif()
endforeach()
file(READ ${OUT}/index.md md)
foreach(needed "**PASSED**" "| DSP board (SystemC) | 4e-4 | equal, 3176 samples |"
               "| RTL (Verilator) | 4e-4 | equal, 3176 samples |"
               "| Contract §4 |" "waves/dsp_board_systemc.vcd"
               "](screens/dsp_board_systemc.png)" "](screens/rtl_verilator.png)"
               "](screens/fpga_board_systemc.png)")
  string(FIND "${md}" "${needed}" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "${OUT}/index.md lacks '${needed}'")
  endif()
endforeach()
foreach(bad "DIFFERS: " "FAILED")
  string(FIND "${md}" "| ${bad}" at)
  if(NOT at EQUAL -1)
    message(FATAL_ERROR "${OUT}/index.md has a '${bad}' verdict although bdda paper exited 0")
  endif()
endforeach()
