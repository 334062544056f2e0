# cmake -DGLINT=<glint> -DSOURCE=<glint root> -DWORK=<dir> -P browser_timeout.cmake
# Issue 22, finding 14: a shader that llvmpipe caps but SwiftShader runs forever
# (shaders/browser-endless.frag) holds the cross-check for the launch allowance
# (60 s) plus --timeout per case, not 120 + 20 x cases seconds. Two cases and
# --timeout 5: the browser run is cut at 70 s (it was 160 s) and the check's
# own verdict (a pass: llvmpipe's image is right) stands.
include("${CMAKE_CURRENT_LIST_DIR}/require_chromium.cmake")
if(chromium_missing)
  return()
endif()
include("${CMAKE_CURRENT_LIST_DIR}/two_case_root.cmake")
string(TIMESTAMP t0 "%s")
execute_process(COMMAND "${GLINT}" check --task lambert "${root}/shaders/lambert.vert"
                        "${SOURCE}/tests/crosscheck/shaders/browser-endless.frag" --root "${root}" --timeout 5
                        --cross-check browser
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
string(TIMESTAMP t1 "%s")
math(EXPR wall "${t1} - ${t0}")
message("exit ${rc} after ${wall} s\n${out}${err}")
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "the shader is right on llvmpipe: the check must pass (exit ${rc})")
endif()
if(NOT out MATCHES "cross-check browser: not run: Chromium did not finish within 70 s \\(the launch allowance, 60 s, plus --timeout 5 s for each of its 2 cases\\)")
  message(FATAL_ERROR "the browser run must be cut at 60 + 5 x 2 = 70 s and say why")
endif()
if(wall GREATER 130)
  message(FATAL_ERROR "the check took ${wall} s: the browser's limit did not hold")
endif()
