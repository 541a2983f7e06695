# cmake -DCHROMIUM=... -DIDENTIFY=... -DHTML=index.html -DWORK=dir [-DMIN_IMAGES=n]
#       [-DNEEDED=text|text] -P html_in_chromium.cmake
# Opens the report page in headless Chromium as a reader would:
# 0. the page has at least MIN_IMAGES <img> (default 1), and each NEEDED text (e.g. a verdict
#    cell, `class="bad">FAILED`) is in the DOM the browser built;
# 1. a copy of the page with a probe script appended marks every <img> after load as decoded
#    (naturalWidth > 0) or not; --dump-dom prints the DOM after the script ran, and every image
#    of the page must be marked decoded (a missing or corrupt data URI gives naturalWidth 0);
# 2. a screenshot of the page must not be blank: its pixels' standard deviation is above 1 %
#    of full scale (a white or single-colour page has 0).
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK})
file(READ ${HTML} page)
if(NOT DEFINED MIN_IMAGES)
  set(MIN_IMAGES 1)
endif()
string(REGEX MATCHALL "<img " images "${page}")
list(LENGTH images n_images)
if(n_images LESS MIN_IMAGES)
  message(FATAL_ERROR "${HTML} has ${n_images} <img>, expected at least ${MIN_IMAGES}")
endif()
set(probe [=[<script>
window.addEventListener('load', () => {
  for (const img of document.images)
    img.setAttribute('data-decoded', img.complete && img.naturalWidth > 0 ? 'yes' : 'no');
  document.body.setAttribute('data-probe', 'done');
});
</script>
</body>]=])
string(REPLACE "</body>" "${probe}" probed "${page}")
file(WRITE ${WORK}/probed.html "${probed}")
set(flags --headless --no-sandbox --disable-gpu --no-first-run --disable-dev-shm-usage
          --user-data-dir=${WORK}/profile --virtual-time-budget=20000)
execute_process(COMMAND ${CHROMIUM} ${flags} --dump-dom file://${WORK}/probed.html
                RESULT_VARIABLE rc OUTPUT_VARIABLE dom ERROR_VARIABLE err TIMEOUT 180)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "chromium --dump-dom exited ${rc}:\n${err}")
endif()
string(FIND "${dom}" "data-probe=\"done\"" probed_at)
if(probed_at EQUAL -1)
  message(FATAL_ERROR "the probe script never ran (no load event in the dumped DOM)")
endif()
string(REPLACE "|" ";" needed "${NEEDED}")
foreach(text IN LISTS needed)
  string(FIND "${dom}" "${text}" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "the page Chromium rendered from ${HTML} lacks '${text}'")
  endif()
endforeach()
string(REGEX MATCHALL "data-decoded=\"yes\"" decoded "${dom}")
string(REGEX MATCHALL "data-decoded=\"no\"" broken "${dom}")
list(LENGTH decoded n_decoded)
list(LENGTH broken n_broken)
if(NOT n_broken EQUAL 0 OR NOT n_decoded EQUAL n_images)
  message(FATAL_ERROR "${HTML}: ${n_images} images, ${n_decoded} decoded, ${n_broken} broken")
endif()
message(STATUS "${n_decoded} of ${n_images} images decoded")

execute_process(COMMAND ${CHROMIUM} ${flags} --hide-scrollbars --window-size=1280,2400
                        --screenshot=${WORK}/page.png file://${HTML}
                RESULT_VARIABLE rc ERROR_VARIABLE err TIMEOUT 180)
if(NOT rc EQUAL 0 OR NOT EXISTS ${WORK}/page.png)
  message(FATAL_ERROR "chromium --screenshot exited ${rc}:\n${err}")
endif()
execute_process(COMMAND ${IDENTIFY} -format "%[fx:standard_deviation]" ${WORK}/page.png
                RESULT_VARIABLE rc OUTPUT_VARIABLE sd ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "identify failed on ${WORK}/page.png: ${err}")
endif()
if(sd LESS 0.01)
  message(FATAL_ERROR "${WORK}/page.png is blank (standard deviation ${sd})")
endif()
message(STATUS "screenshot ${WORK}/page.png, standard deviation ${sd}")
