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
