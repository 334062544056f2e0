# The HTML report of real checks in headless Chromium.
#   cmake -DGLINT=<glint> -DSOURCE=<glint root> -DWORK=<dir> [-DMESHES=<dir>] -P html_in_chromium.cmake
# For each page: glint check --report WORK/<name>; a probe copy of index.html
# whose Content-Security-Policy allows one inline script (and nothing else
# more) marks how many <img> decoded; Chromium's --dump-dom must show all of
# them decoded and the expected text; a screenshot goes to WORK/<name>.png.
# Chromium reads both copies from WORK/<name>-alone, a folder holding that one
# file: the images are in the page (data: URIs), not beside it.
include("${CMAKE_CURRENT_LIST_DIR}/../crosscheck/require_chromium.cmake")
if(chromium_missing)
  return()
endif()
set(mesh_args)
if(DEFINED MESHES AND IS_DIRECTORY "${MESHES}")
  set(mesh_args --meshes "${MESHES}")
endif()
file(MAKE_DIRECTORY "${WORK}")

string(RANDOM LENGTH 8 profile_tag)
set(profile "${WORK}/chromium-profile-${profile_tag}")
set(chromium_flags --headless --no-sandbox --disable-gpu --disable-quic --no-first-run
    --disable-background-networking --disable-component-update --disable-sync --disable-dev-shm-usage
    --disable-extensions --hide-scrollbars --mute-audio "--user-data-dir=${profile}")

function(run_chromium out_var)
  file(REMOVE_RECURSE "${profile}")
  file(MAKE_DIRECTORY "${profile}")
  execute_process(COMMAND ${CMAKE_COMMAND} -E env "HOME=${profile}" "XDG_CONFIG_HOME=${profile}"
                          "XDG_CACHE_HOME=${profile}" "${CHROMIUM}" ${chromium_flags} ${ARGN}
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT 120)
  file(REMOVE_RECURSE "${profile}")
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "chromium ${ARGN} failed (${rc}):\n${err}")
  endif()
  set(${out_var} "${out}" PARENT_SCOPE)
endfunction()

# check_page(NAME TASK EXPECT_EXIT VERT FRAG WIDTH HEIGHT [regex the DOM must match]...)
function(check_page name task expect_exit vert frag width height)
  set(dir "${WORK}/${name}")
  file(REMOVE_RECURSE "${dir}")
  execute_process(COMMAND "${GLINT}" check --task ${task} "${vert}" "${frag}" --root "${SOURCE}" ${mesh_args}
                          --report "${dir}" --timeout 120
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL expect_exit)
    message(FATAL_ERROR "${name}: glint check exited ${rc}, expected ${expect_exit}\n${out}${err}")
  endif()
  if(NOT EXISTS "${dir}/index.html")
    message(FATAL_ERROR "${name}: no index.html in ${dir}")
  endif()
  file(GLOB_RECURSE pngs "${dir}/*.png")
  list(LENGTH pngs png_count)

  file(READ "${dir}/index.html" html)
  file(SIZE "${dir}/index.html" page_bytes)
  message("${name}: index.html is ${page_bytes} bytes with ${png_count} images")
  string(FIND "${html}" "script-src 'none'" csp)
  if(csp EQUAL -1)
    message(FATAL_ERROR "${name}: index.html has no script-src 'none' in its Content-Security-Policy")
  endif()
  string(REPLACE "script-src 'none'" "script-src 'unsafe-inline'" probe "${html}")
  set(script [=[<script>
window.addEventListener('load', function () {
  var all = Array.prototype.slice.call(document.images);
  var bad = all.filter(function (i) { return !(i.complete && i.naturalWidth > 0); });
  document.body.setAttribute('data-probe', 'images=' + all.length + ' decoded=' + (all.length - bad.length) +
    ' broken=[' + bad.map(function (i) { return i.getAttribute('src'); }).join(' ') + ']' +
    ' sections=' + document.querySelectorAll('section').length +
    ' injected=' + (document.getElementById('injected') !== null));
});
</script></body>]=])
  string(REPLACE "</body>" "${script}" probe "${probe}")
  set(alone "${WORK}/${name}-alone")
  file(REMOVE_RECURSE "${alone}")
  file(MAKE_DIRECTORY "${alone}")
  file(WRITE "${alone}/probe.html" "${probe}")
  file(COPY_FILE "${dir}/index.html" "${alone}/index.html")
  string(REPLACE " " "%20" url "file://${alone}")

  run_chromium(dom --virtual-time-budget=10000 --dump-dom "${url}/probe.html")
  file(WRITE "${WORK}/${name}.dom.html" "${dom}")
  string(REGEX MATCH "data-probe=\"[^\"]*\"" probe_result "${dom}")
  message("${name}: ${png_count} PNGs in the report, Chromium: ${probe_result}")
  if(NOT probe_result MATCHES "images=${png_count} decoded=${png_count} broken=\\[\\] sections=[0-9]+ injected=false")
    message(FATAL_ERROR "${name}: expected all ${png_count} images decoded, got '${probe_result}' (DOM in ${WORK}/${name}.dom.html)")
  endif()
  foreach(regex IN LISTS ARGN)
    if(NOT dom MATCHES "${regex}")
      message(FATAL_ERROR "${name}: the page does not show ${regex} (DOM in ${WORK}/${name}.dom.html)")
    endif()
  endforeach()
  file(REMOVE "${alone}/probe.html")

  file(REMOVE "${WORK}/${name}.png")
  run_chromium(ignored "--window-size=${width},${height}" "--screenshot=${WORK}/${name}.png" "${url}/index.html")
  if(NOT EXISTS "${WORK}/${name}.png")
    message(FATAL_ERROR "${name}: Chromium wrote no screenshot")
  endif()
  file(READ "${WORK}/${name}.png" signature LIMIT 8 HEX)
  if(NOT signature STREQUAL "89504e470d0a1a0a")
    message(FATAL_ERROR "${name}: ${WORK}/${name}.png is not a PNG")
  endif()
  message("${name}: screenshot ${WORK}/${name}.png")
endfunction()

set(corpus "${SOURCE}/tests/corpus")
# A failing check: the diagnosis line at the top (whatever it concludes), images for every case that rendered.
check_page(phong-light-reversed phong 1 "${corpus}/phong/buggy/light-reversed/shader.vert"
           "${corpus}/phong/buggy/light-reversed/shader.frag" 1280 4400
           "id=\"verdict\">FAIL<" "id=\"diagnosis\">(diagnosis: |no single diagnosis|no known mistake)"
           "class=\"box failing\"")
# A passing check.
check_page(lambert-reference lambert 0 "${SOURCE}/shaders/lambert.vert" "${SOURCE}/shaders/lambert.frag" 1280 1200
           "id=\"verdict\">PASS<")
# A rejected shader whose message is markup: it must stay text (no <b>, no <img> in the DOM).
set(hostile "${WORK}/hostile-shader")
file(MAKE_DIRECTORY "${hostile}")
file(READ "${SOURCE}/shaders/lambert.frag" frag)
string(REPLACE "void main()" "#error <b id=\"injected\">bold</b><img src=x onerror=alert(1)> & \"q\"\nvoid main()" frag "${frag}")
file(WRITE "${hostile}/shader.frag" "${frag}")
check_page(rejected-markup lambert 2 "${SOURCE}/shaders/lambert.vert" "${hostile}/shader.frag" 1280 700
           "id=\"verdict\">SHADER REJECTED<" "shader.frag:[0-9]+: " "&lt;b id=\"injected\"&gt;" "class=\"src\"")
