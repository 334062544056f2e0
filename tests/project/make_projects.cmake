# Writes ShaderLabWeb project exports for the project tests, as a student's
# "Download .json" / "Download .zip" would produce them, from the reference
# solutions in shaders/ (so they never drift from them):
#   <task>.json, <task>.zip              the current format {camera, model, passes, output}
#   <task>-legacy.json, <task>-legacy.zip the legacy format {editor, uniforms, camera, model}
# and a few others (an uploaded mesh, struct uniforms, LearnOpenGL-style names).
# Every uniform ShaderLabWeb's parser lists gets an entry, as on export: the
# matrices and the camera position attached, the light and material as plain
# values (arrays, as ShaderLabWeb stores them).
#   cmake -DROOT=<glint source tree> -DOUT=<directory> -P make_projects.cmake
cmake_minimum_required(VERSION 3.25)
if(NOT DEFINED ROOT OR NOT DEFINED OUT)
  message(FATAL_ERROR "usage: cmake -DROOT=<glint source> -DOUT=<dir> -P make_projects.cmake")
endif()
file(REMOVE_RECURSE "${OUT}")
file(MAKE_DIRECTORY "${OUT}")

# A JSON string literal of any text (GLSL sources are full of ';', so every
# use stays quoted).
function(json_string text out)
  string(REPLACE "\\" "\\\\" s "${text}")
  string(REPLACE "\"" "\\\"" s "${s}")
  string(REPLACE "\r" "" s "${s}")
  string(REPLACE "\n" "\\n" s "${s}")
  string(REPLACE "\t" "\\t" s "${s}")
  set(${out} "\"${s}\"" PARENT_SCOPE)
endfunction()

# The default project's R2T pass: a plain copy of Model/base's colour.
set(r2t_vert "#version 300 es\n\nin vec3 vertexPosition;\nin vec2 vertexTextureCoordinates;\nout vec2 fragmentTextureCoordinates;\n\nvoid main() {\n  gl_Position = vec4(vertexPosition, 1.0);\n  fragmentTextureCoordinates = vertexTextureCoordinates;\n}")
set(r2t_frag "#version 300 es\n\nprecision highp float;\nuniform sampler2D textureRendered;\nin vec2 fragmentTextureCoordinates;\nout vec4 fragColor;\n\nvoid main() {\n  fragColor = texture(textureRendered, fragmentTextureCoordinates.st);\n}")
json_string("${r2t_vert}" r2t_vert_json)
json_string("${r2t_frag}" r2t_frag_json)
set(r2t_shaders "{\"vertex\":{\"source\":${r2t_vert_json},\"isLinked\":true},\"fragment\":{\"source\":${r2t_frag_json},\"isLinked\":true}}")

# write_project(NAME VERT_FILE FRAG_FILE CAMERA MODEL UNIFORMS): four exports of one project.
function(write_project name vert_file frag_file camera model uniforms)
  file(READ "${vert_file}" vert)
  file(READ "${frag_file}" frag)
  json_string("${vert}" vert_json)
  json_string("${frag}" frag_json)
  set(shaders "{\"vertex\":{\"source\":${vert_json},\"isLinked\":true},\"fragment\":{\"source\":${frag_json},\"isLinked\":true}}")
  set(current "{\"camera\":${camera},\"model\":${model},\"passes\":{\"Model\":{\"base\":{\"shaders\":${shaders},\"uniforms\":{\"value\":${uniforms}}}},\"Quad\":{\"R2T\":{\"shaders\":${r2t_shaders},\"uniforms\":{\"value\":{\"textureRendered\":{\"attachment\":\"Model/base Pass color\"}}}}}},\"output\":{\"image\":\"Quad/R2T Pass color\"}}")
  set(legacy "{\"editor\":{\"base\":${shaders},\"R2T\":${r2t_shaders}},\"camera\":${camera},\"model\":${model},\"uniforms\":{\"base\":{\"value\":${uniforms}},\"R2T\":{\"value\":{\"textureRendered\":{\"attachment\":\"Base Pass color\"}}}}}")
  foreach(variant IN ITEMS current legacy)
    set(stem "${name}")
    if(variant STREQUAL "legacy")
      set(stem "${name}-legacy")
    endif()
    string(JSON ignored ERROR_VARIABLE json_error TYPE "${${variant}}")
    if(json_error)
      message(FATAL_ERROR "make_projects: ${stem}: invalid JSON: ${json_error}")
    endif()
    file(WRITE "${OUT}/${stem}.json" "${${variant}}")
    # ShaderLabWeb's .zip holds a single state.json.
    file(MAKE_DIRECTORY "${OUT}/zip/${stem}")
    file(WRITE "${OUT}/zip/${stem}/state.json" "${${variant}}")
    execute_process(COMMAND "${CMAKE_COMMAND}" -E tar cf "${OUT}/${stem}.zip" --format=zip state.json
                    WORKING_DIRECTORY "${OUT}/zip/${stem}" RESULT_VARIABLE rc)
    if(NOT rc EQUAL 0)
      message(FATAL_ERROR "make_projects: cannot write ${OUT}/${stem}.zip")
    endif()
  endforeach()
endfunction()

# The uniforms a student attaches or types in for the reference contract,
# limited to those the pair declares (ShaderLabWeb lists only those).
function(contract_uniforms vert_file frag_file values out)
  file(READ "${vert_file}" vert)
  file(READ "${frag_file}" frag)
  set(src "${vert}${frag}")
  set(entries "")
  foreach(pair IN ITEMS "mMatrix=Model Matrix" "vMatrix=View Matrix" "pMatrix=Projection Matrix" "cameraPosition=Camera Position")
    string(REPLACE "=" ";" kv "${pair}")
    list(GET kv 0 uname)
    list(GET kv 1 attachment)
    string(REGEX MATCH "uniform [a-z0-9]+ ${uname};" found "${src}")
    if(found)
      string(APPEND entries ",\"${uname}\":{\"attachment\":\"${attachment}\"}")
    endif()
  endforeach()
  foreach(pair IN LISTS values)
    string(REPLACE "=" ";" kv "${pair}")
    list(GET kv 0 uname)
    list(GET kv 1 value)
    string(REGEX MATCH "uniform [a-z0-9]+ ${uname};" found "${src}")
    if(found)
      string(APPEND entries ",\"${uname}\":{\"value\":${value}}")
    endif()
  endforeach()
  string(SUBSTRING "${entries}" 1 -1 entries)
  set(${out} "{${entries}}" PARENT_SCOPE)
endfunction()

set(shaders "${ROOT}/shaders")
set(material "ka=[0.1]" "kd=[0.8]" "ks=[0.6]" "shininess=[24]" "lightColor=[1,0.95,0.9]")
set(point_light "directionalLight=[false]" "lightDirection=[0,0,0]")

# Lambert: ShaderLabWeb's default scene, the teapot; a point light.
set(values ${point_light} "lightPosition=[20,30,40]" "objectColor=[0.9,0.6,0.3]")
contract_uniforms("${shaders}/lambert.vert" "${shaders}/lambert.frag" "${values}" uniforms)
set(default_camera "{\"position\":[-1.7528610178874007,3.2636244627262987,39.8280834791012],\"target\":[0,0,0],\"nearClipping\":0.1,\"farClipping\":1000,\"projection\":\"Perspective\",\"perspectiveFov\":45,\"orthographicFov\":30}")
set(render_state "\"depthTest\":\"LESS\",\"faceCulling\":\"\",\"frontFace\":\"CCW\",\"blendEnable\":true,\"blendOperation\":\"FUNC_ADD\",\"srcColorBlendFactor\":\"SRC_ALPHA\",\"dstColorBlendFactor\":\"ONE_MINUS_SRC_ALPHA\",\"srcAlphaBlendFactor\":\"SRC_ALPHA\",\"dstAlphaBlendFactor\":\"ONE_MINUS_SRC_ALPHA\",\"textureFiltering\":\"LINEAR_MIPMAP_LINEAR\",\"maxAnisotropy\":\"1\"")
write_project(lambert "${shaders}/lambert.vert" "${shaders}/lambert.frag" "${default_camera}"
  "{\"mesh\":\"teapot\",\"position\":[0,-8,0],\"rotationAxis\":[1,0,0],\"rotationAngle\":-90,\"scale\":[1,1,1],${render_state}}"
  "${uniforms}")

# Gouraud: ShaderLabWeb's sphere, closer.
set(values ${point_light} ${material} "lightPosition=[3,4,5]" "objectColor=[0.2,0.5,0.9]")
contract_uniforms("${shaders}/gouraud.vert" "${shaders}/gouraud.frag" "${values}" uniforms)
write_project(gouraud "${shaders}/gouraud.vert" "${shaders}/gouraud.frag"
  "{\"position\":[0,1.5,4],\"target\":[0,0,0],\"nearClipping\":0.1,\"farClipping\":100,\"projection\":\"Perspective\",\"perspectiveFov\":45,\"orthographicFov\":30}"
  "{\"mesh\":\"sphere\",\"position\":[0,0,0],\"rotationAxis\":[0,1,0],\"rotationAngle\":20,\"scale\":[1,1,1],${render_state}}"
  "${uniforms}")

# Phong: the cube, rotated and scaled; a directional light.
set(values "directionalLight=[true]" "lightDirection=[-1,2,3]" "lightPosition=[0,0,0]" ${material}
           "objectColor=[0.8,0.3,0.3]")
contract_uniforms("${shaders}/phong.vert" "${shaders}/phong.frag" "${values}" uniforms)
write_project(phong "${shaders}/phong.vert" "${shaders}/phong.frag"
  "{\"position\":[3,2,5],\"target\":[0,0,0],\"nearClipping\":0.1,\"farClipping\":100,\"projection\":\"Perspective\",\"perspectiveFov\":45,\"orthographicFov\":30}"
  "{\"mesh\":\"cube\",\"position\":[0,0.2,0],\"rotationAxis\":[1,1,0],\"rotationAngle\":35,\"scale\":[1,0.7,1.2],${render_state}}"
  "${uniforms}")

# Blinn-Phong: the plane (ShaderLabWeb's quad), orthographic.
set(values ${point_light} ${material} "lightPosition=[0.5,0.5,1.5]" "objectColor=[0.3,0.8,0.4]")
contract_uniforms("${shaders}/blinn-phong.vert" "${shaders}/blinn-phong.frag" "${values}" uniforms)
write_project(blinn-phong "${shaders}/blinn-phong.vert" "${shaders}/blinn-phong.frag"
  "{\"position\":[0.3,0.4,3],\"target\":[0,0,0],\"nearClipping\":0.1,\"farClipping\":100,\"projection\":\"Orthographic\",\"perspectiveFov\":45,\"orthographicFov\":3}"
  "{\"mesh\":\"quad\",\"position\":[0,0,0],\"rotationAxis\":[0,0,1],\"rotationAngle\":0,\"scale\":[1,1,1],${render_state}}"
  "${uniforms}")

# Flat: the teapot from above and aside.
set(values ${point_light} ${material} "lightPosition=[30,30,30]" "objectColor=[0.7,0.7,0.2]")
contract_uniforms("${shaders}/flat.vert" "${shaders}/flat.frag" "${values}" uniforms)
write_project(flat "${shaders}/flat.vert" "${shaders}/flat.frag"
  "{\"position\":[15,20,35],\"target\":[0,0,0],\"nearClipping\":0.1,\"farClipping\":1000,\"projection\":\"Perspective\",\"perspectiveFov\":45,\"orthographicFov\":30}"
  "{\"mesh\":\"teapot\",\"position\":[0,-8,0],\"rotationAxis\":[1,0,0],\"rotationAngle\":-90,\"scale\":[1,1,1],${render_state}}"
  "${uniforms}")

# Lambert on an uploaded mesh: an octahedron with one normal per face.
set(octahedron "# octahedron\nv 1 0 0\nv -1 0 0\nv 0 1 0\nv 0 -1 0\nv 0 0 1\nv 0 0 -1\nvt 0 0\nvn 0.57735 0.57735 0.57735\nvn -0.57735 0.57735 0.57735\nvn -0.57735 -0.57735 0.57735\nvn 0.57735 -0.57735 0.57735\nvn 0.57735 0.57735 -0.57735\nvn -0.57735 0.57735 -0.57735\nvn -0.57735 -0.57735 -0.57735\nvn 0.57735 -0.57735 -0.57735\nf 1/1/1 3/1/1 5/1/1\nf 3/1/2 2/1/2 5/1/2\nf 2/1/3 4/1/3 5/1/3\nf 4/1/4 1/1/4 5/1/4\nf 3/1/5 1/1/5 6/1/5\nf 2/1/6 3/1/6 6/1/6\nf 4/1/7 2/1/7 6/1/7\nf 1/1/8 4/1/8 6/1/8\n")
json_string("${octahedron}" octahedron_json)
set(values ${point_light} "lightPosition=[2,3,4]" "objectColor=[0.9,0.9,0.9]")
contract_uniforms("${shaders}/lambert.vert" "${shaders}/lambert.frag" "${values}" uniforms)
write_project(lambert-uploaded-mesh "${shaders}/lambert.vert" "${shaders}/lambert.frag"
  "{\"position\":[1.5,2,3],\"target\":[0,0,0],\"nearClipping\":0.1,\"farClipping\":100,\"projection\":\"Perspective\",\"perspectiveFov\":45,\"orthographicFov\":30}"
  "{\"mesh\":{\"name\":\"octahedron.obj\",\"content\":${octahedron_json}},\"position\":[0,0,0],\"rotationAxis\":[0,0,1],\"rotationAngle\":0,\"scale\":[1,1,1],${render_state}}"
  "${uniforms}")

# Phong with the light and material in structs: ShaderLabWeb nests one state per field.
set(binding "${ROOT}/tests/conventions/glint-binding")
write_project(struct-light "${binding}/common.vert" "${binding}/struct-light/shader.frag"
  "{\"position\":[2,1,4],\"target\":[0,0,0],\"nearClipping\":0.1,\"farClipping\":100,\"projection\":\"Perspective\",\"perspectiveFov\":45,\"orthographicFov\":30}"
  "{\"mesh\":\"cube\",\"position\":[0,0,0],\"rotationAxis\":[0,1,0],\"rotationAngle\":30,\"scale\":[1,1,1],${render_state}}"
  "{\"mMatrix\":{\"attachment\":\"Model Matrix\"},\"vMatrix\":{\"attachment\":\"View Matrix\"},\"pMatrix\":{\"attachment\":\"Projection Matrix\"},\"cameraPosition\":{\"attachment\":\"Camera Position\"},\"light\":{\"value\":{\"position\":{\"value\":[3,4,5]},\"color\":{\"value\":[1,1,1]}}},\"material\":{\"value\":{\"color\":{\"value\":[0.6,0.4,0.9]},\"ka\":{\"value\":[0.1]},\"kd\":{\"value\":[0.8]},\"ks\":{\"value\":[0.5]},\"shininess\":{\"value\":[20]}}}}")

# LearnOpenGL's names in ShaderLabWeb: matrices attached under their own names,
# lightPos typed in, the coefficients baked into the shader, a sampler attached
# to a pass glint does not render.
write_project(hardcoded-phong "${ROOT}/tests/project/shaders/hardcoded-phong.vert" "${ROOT}/tests/project/shaders/hardcoded-phong.frag"
  "{\"position\":[0,2,5],\"target\":[0,0,0],\"nearClipping\":0.1,\"farClipping\":100,\"projection\":\"Perspective\",\"perspectiveFov\":45,\"orthographicFov\":30}"
  "{\"mesh\":\"cube\",\"position\":[0,0,0],\"rotationAxis\":[1,0,0],\"rotationAngle\":20,\"scale\":[1,1,1],${render_state}}"
  "{\"model\":{\"attachment\":\"Model Matrix\"},\"view\":{\"attachment\":\"View Matrix\"},\"projection\":{\"attachment\":\"Projection Matrix\"},\"viewPos\":{\"attachment\":\"Camera Position\"},\"lightPos\":{\"value\":[2,3,4]},\"lightColor\":{\"value\":[1,1,1]},\"objectColor\":{\"value\":[1,0.5,0.31]},\"previousFrame\":{\"attachment\":\"Model/base Pass color\"}}")

file(REMOVE_RECURSE "${OUT}/zip")
