# cmake -DBDDA=bdda -DWORK=dir -P summary_html.cmake
# A campaign with a failure (the test seam --inject-fault rtl, docs/regress.md) writes
# summary.html beside summary.md, and the page names the failing path, links its saved case
# files and stays one file (no reference outside it but those links).
file(REMOVE_RECURSE ${WORK})
execute_process(COMMAND ${BDDA} regress --count 3 --seed 3 --paths golden,rtl --inject-fault rtl
                        --shrink-runs 3 --out ${WORK}
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 1)
  message(FATAL_ERROR "expected exit 1 for a campaign with a fault, got ${rc}\n${out}${err}")
endif()
foreach(file summary.md summary.html)
  if(NOT EXISTS ${WORK}/${file})
    message(FATAL_ERROR "bdda regress wrote no ${WORK}/${file}")
  endif()
endforeach()
file(READ ${WORK}/summary.html page)
file(GLOB saved RELATIVE ${WORK} ${WORK}/failures/*.json)
list(LENGTH saved n)
if(n EQUAL 0)
  message(FATAL_ERROR "no saved case in ${WORK}/failures")
endif()
foreach(file ${saved})
  string(FIND "${page}" "<a href=\"${file}\">" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "summary.html does not link ${file}")
  endif()
endforeach()
foreach(needed "<td class=\"good\">equal, 3 cases</td>" "<td>rtl</td><td class=\"bad\">FAILED: "
               "first divergence" "x expected")
  string(FIND "${page}" "${needed}" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "summary.html lacks '${needed}'")
  endif()
endforeach()
if(page MATCHES "(src|href)=\"(https?:|/)")
  message(FATAL_ERROR "summary.html refers to something outside its folder")
endif()
