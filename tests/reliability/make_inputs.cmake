# Writes the hostile inputs too large or too odd to keep in the repository:
# a project with a 50 KB unterminated string, a number past double, JSON nested
# 100,000 deep, a zip of 15 files without state.json, a case whose mesh path is
# 300 characters, and a valid shader with a 100,000-character identifier.
#   cmake -DSRC=<tests/reliability> -DOUT=<dir> -P make_inputs.cmake
get_filename_component(OUT "${OUT}" ABSOLUTE)
get_filename_component(SRC "${SRC}" ABSOLUTE)
file(REMOVE_RECURSE "${OUT}")
file(MAKE_DIRECTORY "${OUT}/zip-content")
string(REPEAT "a" 50000 long)
file(WRITE "${OUT}/unterminated.json" "{\"camera\": {\"projection\": \"${long}")
file(WRITE "${OUT}/number-overflow.json" "{\n  \"camera\": {\"nearClipping\": 1e400},\n  \"passes\": {}\n}\n")
string(REPEAT "[" 100000 deep)
file(WRITE "${OUT}/deep.json" "${deep}")
foreach(i RANGE 1 15)
  file(WRITE "${OUT}/zip-content/notes-${i}.txt" "not a project\n")
endforeach()
file(GLOB entries RELATIVE "${OUT}/zip-content" "${OUT}/zip-content/*.txt")
execute_process(COMMAND ${CMAKE_COMMAND} -E tar cf "${OUT}/no-state.zip" --format=zip ${entries}
                WORKING_DIRECTORY "${OUT}/zip-content" RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "cannot write no-state.zip")
endif()
string(REPEAT "m" 300 name)
file(READ "${SRC}/data/missing-mesh.toml" toml)
string(REPLACE "./meshes/missing.obj" "./${name}.obj" toml "${toml}")
file(WRITE "${OUT}/long-mesh-path.toml" "${toml}")
string(REPEAT "x" 100000 id)
file(READ "${SRC}/../../shaders/lambert.frag" frag)
string(REPLACE "float I_d" "float ${id} = 1.0;\n    float I_d" frag "${frag}")
string(REPLACE "1.0);\n}" "1.0) * ${id};\n}" frag "${frag}")
file(WRITE "${OUT}/long-identifier.frag" "${frag}")
# A project whose shader has a uniform nothing binds (tests/data/tinted.*).
function(json_string text out)
  string(REPLACE "\\" "\\\\" s "${text}")
  string(REPLACE "\"" "\\\"" s "${s}")
  string(REPLACE "\n" "\\n" s "${s}")
  set(${out} "\"${s}\"" PARENT_SCOPE)
endfunction()
file(READ "${SRC}/../data/tinted.vert" vert)
file(READ "${SRC}/../data/tinted.frag" frag)
json_string("${vert}" vert)
json_string("${frag}" frag)
file(WRITE "${OUT}/unbound-uniform.json"
     "{\"passes\": {\"Model\": {\"base\": {\"shaders\": {\"vertex\": ${vert}, \"fragment\": ${frag}}}}}, \"model\": {\"mesh\": \"cube\"}}\n")

# Issue 22 (hostile submissions, round 3): shaders that the token rewriter
# (harness/shader/glsl_tokens.hpp) must read as the driver does.
set(corpus "${SRC}/../corpus")
file(READ "${corpus}/phong/valid/three-material/shader.frag" three_frag)
file(READ "${corpus}/phong/valid/three-material/shader.vert" three_vert)
# 3: a #version line of 30,000 characters (std::regex recursed per character).
string(REPEAT " " 30000 blanks)
file(WRITE "${OUT}/three-long-version.frag" "#version 300 es${blanks}// long\n${three_frag}")
# 5: CR-only line ends, with and without the three.js convention.
file(READ "${corpus}/phong/valid/mediump-es300/shader.frag" mediump_frag)
file(READ "${corpus}/phong/valid/mediump-es300/shader.vert" mediump_vert)
string(REPLACE "precision mediump float;" "// CR-only line ends\nprecision mediump float;" cr_frag "${mediump_frag}")
string(REPLACE "\n" "\r" cr_frag "${cr_frag}")
string(REPLACE "\n" "\r" cr_vert "${mediump_vert}")
file(WRITE "${OUT}/cr-only-mediump.frag" "${cr_frag}")
file(WRITE "${OUT}/cr-only-mediump.vert" "${cr_vert}")
string(REPLACE "\n" "\r" cr_three "#version 300 es\n${three_frag}")
file(WRITE "${OUT}/cr-only-three.frag" "${cr_three}")
# 7: continuations hide mediump from a scanner, not from the driver.
string(REPLACE "precision mediump float;" "precision medi\\\nump float;" split_frag "${mediump_frag}")
file(WRITE "${OUT}/continued-mediump.frag" "${split_frag}")
string(REPLACE "precision mediump float;" "// a comment \\\n/* continued, so this opens no comment\nprecision mediump float; // */"
       comment_frag "${mediump_frag}")
file(WRITE "${OUT}/continued-comment.frag" "${comment_frag}")
# 8: three.js: a comment naming gl_FragColor; #line 1; a #version after the first line.
string(REPLACE "gl_FragColor = vec4(color, 1.0);" "fragColor = vec4(color, 1.0);  // not gl_FragColor" own_frag "${three_frag}")
file(WRITE "${OUT}/three-own-output.frag" "#version 300 es\nout highp vec4 fragColor;\n${own_frag}")
file(READ "${SRC}/../conventions/threejs/material-syntax-error/shader.frag" syntax_frag)
file(WRITE "${OUT}/three-line-directive.frag" "#line 1\n${syntax_frag}")
file(WRITE "${OUT}/three-late-version.frag" "${three_frag}#version 300 es\n")
