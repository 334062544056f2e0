# cmake -DGLINT=<glint> -DSOURCE=<glint root> -DWORK=<dir> -P browser_timeout.cmake
# Issue 22, finding 14: a shader that llvmpipe caps but SwiftShader runs forever
# (shaders/browser-endless.frag) holds the cross-check for the browser's launch
# plus one --timeout: the page's load (SwiftShader compiles the pair there) or
# the first case's draw gets no answer within --timeout, the browser is killed
# there (it waited out a fixed 60 s launch allowance plus
# --timeout per case before, 70 s here), and the check's own verdict (a pass:
# llvmpipe's image is right) stands.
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
if(NOT out MATCHES "cross-check browser: not run: Chromium did not (draw [^ ]+|load the page \\(compile the shaders, upload the meshes\\)) within --timeout 5 s: a shader")
  message(FATAL_ERROR "the browser run must be cut at the first case's --timeout (5 s) and say why")
endif()
# The check itself (its cases capped by --timeout on llvmpipe), the browser's
# launch beside it, then 5 s: far below the 70 s the old limit waited.
if(wall GREATER 50)
  message(FATAL_ERROR "the check took ${wall} s: the browser's limit did not hold")
endif()
