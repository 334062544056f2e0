# cmake -DGLINT=<glint> -DSOURCE=<glint root> -DWORK=<dir> -P browser_cross_check.cmake
# Per task, a data root holding a sample of its cases (procedural meshes) and
# the bundled shaders; glint check --cross-check browser on the task's
# reference solution must PASS with every case cross-checked and none flagged.
# Then the Lambert cases with tests/crosscheck/shaders/uninitialised.frag: every
# case must be flagged "implementation-dependent", with the same exit code as
# without the cross-check (a warning never changes the verdict), and the HTML
# report must show the browser's image beside glint's.
include("${CMAKE_CURRENT_LIST_DIR}/require_chromium.cmake")
if(chromium_missing)
  return()
endif()
file(REMOVE_RECURSE "${WORK}")

set(sample_lambert sphere-point cube-offaxis-close torus-directional sphere-rotated-scaled)
set(sample_other sphere-coarse cube-offaxis-close torus-directional ellipsoid-transformed)

function(make_root task)
  set(root "${WORK}/root-${task}")
  file(COPY "${SOURCE}/shaders" DESTINATION "${root}")
  if(task STREQUAL "lambert")
    set(sample ${sample_lambert})
  else()
    set(sample ${sample_other})
  endif()
  foreach(c IN LISTS sample)
    file(COPY "${SOURCE}/cases/${task}/${c}.toml" DESTINATION "${root}/cases/${task}")
  endforeach()
  list(LENGTH sample n)
  set(root "${root}" PARENT_SCOPE)
  set(sample_count ${n} PARENT_SCOPE)
endfunction()

# check(NAME TASK VERT FRAG [ARGS...]): runs the cross-checked check, sets rc, out, json.
function(check name task vert frag)
  execute_process(COMMAND "${GLINT}" check --task ${task} "${vert}" "${frag}" --root "${root}" --timeout 120 ${ARGN}
                          --cross-check browser --json "${WORK}/${name}.json" --report "${WORK}/${name}"
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  file(WRITE "${WORK}/${name}.txt" "${out}${err}")
  message("${name}: exit ${rc}\n${out}${err}")
  if(NOT out MATCHES "cross-check against Chromium's WebGL 2 \\([^\n]*SwiftShader")
    message(FATAL_ERROR "${name}: the cross-check did not run on SwiftShader:\n${out}${err}")
  endif()
  file(READ "${WORK}/${name}.json" json)
  foreach(v rc out json)
    set(${v} "${${v}}" PARENT_SCOPE)
  endforeach()
endfunction()

foreach(task lambert gouraud phong blinn-phong flat)
  make_root(${task})
  check(${task} ${task} "${root}/shaders/${task}.vert" "${root}/shaders/${task}.frag")
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${task}: the reference solution did not pass (exit ${rc})")
  endif()
  string(JSON ncases LENGTH "${json}" cases)
  if(NOT ncases EQUAL sample_count)
    message(FATAL_ERROR "${task}: expected ${sample_count} cases, the report has ${ncases}")
  endif()
  math(EXPR last "${ncases} - 1")
  foreach(i RANGE ${last})
    string(JSON name GET "${json}" cases ${i} name)
    string(JSON flagged ERROR_VARIABLE missing GET "${json}" cases ${i} cross_check implementation_dependent)
    if(missing)
      message(FATAL_ERROR "${task}: ${name} was not cross-checked: ${missing}")
    endif()
    string(JSON full GET "${json}" cases ${i} cross_check full_pixels)
    string(JSON max GET "${json}" cases ${i} cross_check max_full_lsb)
    if(flagged OR full LESS 100)
      message(FATAL_ERROR "${task}: ${name}: the reference solution is flagged implementation-dependent "
                          "(max ${max} LSB on ${full} fully covered pixels)")
    endif()
  endforeach()
endforeach()

# Issue 24 item 3: a vertex colour bound to "Object Color" is a generic
# attribute value; the page must set it as glint does (gl.vertexAttrib4f), or
# Chromium draws another colour and every case is flagged.
make_root(lambert)
set(corpus_pair "${SOURCE}/tests/corpus/lambert/valid/vertex-colour-attribute-object-color")
check(vertex-colour lambert "${corpus_pair}/shader.vert" "${corpus_pair}/shader.frag" --bind "aColor=Object Color")
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "vertex-colour: the correct shader did not pass (exit ${rc})")
endif()
string(JSON ncases LENGTH "${json}" cases)
math(EXPR last "${ncases} - 1")
foreach(i RANGE ${last})
  string(JSON name GET "${json}" cases ${i} name)
  string(JSON flagged ERROR_VARIABLE missing GET "${json}" cases ${i} cross_check implementation_dependent)
  if(missing OR flagged)
    message(FATAL_ERROR "vertex-colour: ${name} was not cross-checked or Chromium disagrees: ${missing}")
  endif()
endforeach()

# The uninitialised variable, run as written (by default glint zero-initialises
# it as WebGL does, and then agrees with Chromium: docs/conventions.md):
# flagged on every case, verdict unchanged.
make_root(lambert)
set(frag "${CMAKE_CURRENT_LIST_DIR}/shaders/uninitialised.frag")
execute_process(COMMAND "${GLINT}" check --task lambert "${root}/shaders/lambert.vert" "${frag}" --root "${root}"
                        --timeout 120 --zero-init as-written
                RESULT_VARIABLE plain_rc OUTPUT_QUIET ERROR_QUIET)
check(uninitialised lambert "${root}/shaders/lambert.vert" "${frag}" --zero-init as-written)
if(NOT rc EQUAL plain_rc)
  message(FATAL_ERROR "uninitialised: the cross-check changed the exit code from ${plain_rc} to ${rc}")
endif()
string(JSON ncases LENGTH "${json}" cases)
math(EXPR last "${ncases} - 1")
foreach(i RANGE ${last})
  string(JSON name GET "${json}" cases ${i} name)
  string(JSON flagged GET "${json}" cases ${i} cross_check implementation_dependent)
  string(JSON warnings GET "${json}" cases ${i} warnings)
  if(NOT flagged OR NOT warnings MATCHES "implementation-dependent: Chromium")
    message(FATAL_ERROR "uninitialised: ${name} is not flagged implementation-dependent: ${warnings}")
  endif()
  if(NOT EXISTS "${WORK}/uninitialised/${name}/browser.png" OR NOT EXISTS "${WORK}/uninitialised/${name}/browser-diff.png")
    message(FATAL_ERROR "uninitialised: no side-by-side images for ${name}")
  endif()
endforeach()
file(READ "${WORK}/uninitialised/index.html" html)
# The images are embedded (data: URIs), so the page names no browser.png: the
# side-by-side shows as the embedded figure with its caption.
if(NOT html MATCHES "<img src=\"data:image/png;base64,[A-Za-z0-9+/=]+\" alt=\"[^\"]*: same shader, Chromium WebGL 2\""
   OR NOT html MATCHES "implementation-dependent")
  message(FATAL_ERROR "uninitialised: the HTML report shows no side-by-side or warning")
endif()
if(NOT EXISTS "${WORK}/uninitialised/cross-check.html")
  message(FATAL_ERROR "uninitialised: the page Chromium rendered is not kept beside the report")
endif()
