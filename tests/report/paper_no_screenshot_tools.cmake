# cmake -DBDDA=... -DWORK=... -DGNUPLOT=... -P paper_no_screenshot_tools.cmake
# `bdda paper` where xvfb-run and GTKWave are not installed (PATH holds gnuplot only): the
# waves are written, and the report says the screenshots were not taken and why, in both the
# Markdown and the HTML page, rather than leaving them out silently.
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK}/bin)
file(CREATE_LINK ${GNUPLOT} ${WORK}/bin/gnuplot SYMBOLIC)
execute_process(COMMAND ${CMAKE_COMMAND} -E env PATH=${WORK}/bin
                        ${BDDA} paper --out ${WORK}/report --path "RTL (Verilator)"
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "bdda paper exited ${rc}:\n${out}\n${err}")
endif()
set(said "GTKWave screenshots not taken: `xvfb-run` is not installed")
file(READ ${WORK}/report/index.md md)
file(READ ${WORK}/report/index.html html)
foreach(text "${md}" "${html}")
  string(FIND "${text}" "${said}" at)
  string(FIND "${text}" "<code>xvfb-run</code> is not installed" at_html)
  if(at EQUAL -1 AND at_html EQUAL -1)
    message(FATAL_ERROR "the report does not say why there are no screenshots:\n${text}")
  endif()
endforeach()
if(EXISTS ${WORK}/report/screens)
  message(FATAL_ERROR "screens/ was made although no screenshot could be taken")
endif()
