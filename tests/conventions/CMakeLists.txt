# Third-party shader conventions: shaders written the way LearnOpenGL and
# three.js (RawShaderMaterial) write them, checked with nothing but --bind and
# --param. Each has a correct version (exit 0) and one with a typical mistake
# (exit 1); glint-binding/ covers struct members, array elements and constants.

if(NOT DEFINED glint_root_args)
  set(glint_root_args --root "${PROJECT_SOURCE_DIR}")
endif()
set(conv "${CMAKE_CURRENT_SOURCE_DIR}")
set(expect_exit_script "${PROJECT_SOURCE_DIR}/tests/expect_exit.cmake")

# glint_convention_test(NAME CODE [MATCH regex] ARGS...): glint check ARGS, expecting exit CODE.
function(glint_convention_test name code)
  cmake_parse_arguments(PARSE_ARGV 2 t "" "MATCH" "")
  set(match_args)
  if(DEFINED t_MATCH)
    set(match_args "-DMATCH=${t_MATCH}")
  endif()
  add_test(NAME "conventions/${name}"
           COMMAND ${CMAKE_COMMAND} -DEXPECT=${code} ${match_args} -P "${expect_exit_script}" --
                   $<TARGET_FILE:glint> check ${t_UNPARSED_ARGUMENTS} ${glint_root_args} ${glint_mesh_args})
  set_tests_properties("conventions/${name}" PROPERTIES LABELS conventions)
endfunction()

# LearnOpenGL: #version 330 core, aPos/aNormal, model/view/projection, lightPos/viewPos.
set(learnopengl_binds
  --bind "aPos=Vertex Position" --bind "aNormal=Vertex Normal"
  --bind "model=Model Matrix" --bind "view=View Matrix" --bind "projection=Projection Matrix"
  --bind "viewPos=Camera Position")
# "Basic Lighting": ambient 0.1, diffuse 1, specular 0.5, exponent 32 baked in; colours are uniforms.
set(phong_params --param ka=0.1 --param kd=1 --param ks=0.5 --param shininess=32)
foreach(variant IN ITEMS phong:0 phong-object-space-normal:1)
  string(REPLACE ":" ";" v "${variant}")
  list(GET v 0 dir)
  list(GET v 1 code)
  glint_convention_test(learnopengl/${dir} ${code} --task phong
    "${conv}/learnopengl/${dir}/shader.vert" "${conv}/learnopengl/${dir}/shader.frag"
    ${learnopengl_binds} --bind "lightPos=Light Position" ${phong_params})
endforeach()
# "Advanced Lighting": colours and coefficients hard-coded, shininess a uniform.
set(blinn_params --param ka=0.05 --param kd=0.8 --param ks=0.3 --param light.color=1,1,1
                 --param object_color=1,0.5,0.31)
foreach(variant IN ITEMS blinn-phong:0 blinn-phong-view-reversed:1)
  string(REPLACE ":" ";" v "${variant}")
  list(GET v 0 dir)
  list(GET v 1 code)
  glint_convention_test(learnopengl/${dir} ${code} --task blinn-phong
    "${conv}/learnopengl/${dir}/shader.vert" "${conv}/learnopengl/${dir}/shader.frag"
    ${learnopengl_binds} --bind "lightPos=Light Position" ${blinn_params})
endforeach()
# Everything baked in, the light too: --param light.direction turns every case's
# light into that directional light, point-light cases included.
glint_convention_test(learnopengl/blinn-phong-directional 0 MATCH "pass +blinn-phong/sphere-fine " --task blinn-phong
  "${conv}/learnopengl/blinn-phong-directional/shader.vert" "${conv}/learnopengl/blinn-phong-directional/shader.frag"
  ${learnopengl_binds} --param ka=0.1 --param kd=0.9 --param ks=0.5 --param shininess=16
  --param light.color=1,1,1 --param object_color=0.7,0.7,0.7 --param light.direction=-1,1,1)
# The same light on a shader that takes only a point light leaves nothing to check.
glint_convention_test(learnopengl/light-direction-on-point-shader 3 MATCH "nothing was checked" --task phong
  "${conv}/learnopengl/phong/shader.vert" "${conv}/learnopengl/phong/shader.frag"
  ${learnopengl_binds} --bind "lightPos=Light Position" ${phong_params} --param light.direction=0,0,1)

# three.js RawShaderMaterial: #version 300 es, position/normal, modelMatrix,
# modelViewMatrix, projectionMatrix, viewMatrix, normalMatrix (three.js's is the
# VIEW normal matrix) and cameraPosition (a contract name already).
set(threejs_binds
  --bind "position=Vertex Position" --bind "normal=Vertex Normal"
  --bind "modelViewMatrix=Model View Matrix" --bind "projectionMatrix=Projection Matrix"
  --bind "normalMatrix=View Normal Matrix" --bind "viewMatrix=View Matrix")
foreach(variant IN ITEMS phong:0 phong-light-not-in-view-space:1)
  string(REPLACE ":" ";" v "${variant}")
  list(GET v 0 dir)
  list(GET v 1 code)
  glint_convention_test(threejs/${dir} ${code} --task phong
    "${conv}/threejs/${dir}/shader.vert" "${conv}/threejs/${dir}/shader.frag" ${threejs_binds}
    --bind "pointLightPosition=Light Position" --bind "pointLightColor=Light Color" --bind "diffuse=Object Color"
    --bind ambientStrength=Ambient --bind diffuseStrength=Diffuse --bind specularStrength=Specular)
endforeach()
foreach(variant IN ITEMS blinn-phong:0 blinn-phong-view-normal-as-world:1)
  string(REPLACE ":" ";" v "${variant}")
  list(GET v 0 dir)
  list(GET v 1 code)
  glint_convention_test(threejs/${dir} ${code} --task blinn-phong
    "${conv}/threejs/${dir}/shader.vert" "${conv}/threejs/${dir}/shader.frag" ${threejs_binds}
    --bind "modelMatrix=Model Matrix" --bind "uDirectional=Directional Light?"
    --bind "uLightPosition=Light Position" --bind "uLightDirection=Light Direction"
    --bind "uLightColor=Light Color" --bind "uColor=Object Color"
    --bind uKa=Ambient --bind uKd=Diffuse --bind uKs=Specular --bind uShininess=Shininess)
endforeach()

# Struct members, array elements and constants bind by their GLSL names.
set(common_vert "${conv}/glint-binding/common.vert")
set(struct_binds --bind "light.position=Light Position" --bind "light.color=Light Color"
                 --bind "material.color=Object Color" --bind material.ka=Ambient --bind material.ks=Specular
                 --bind material.shininess=Shininess)
glint_convention_test(binding/struct-members 0 --task phong "${common_vert}"
  "${conv}/glint-binding/struct-light/shader.frag" ${struct_binds} --bind material.kd=Diffuse)
glint_convention_test(binding/struct-member-misbound 1 --task phong "${common_vert}"
  "${conv}/glint-binding/struct-light/shader.frag" ${struct_binds} --bind material.kd=Specular)
glint_convention_test(binding/struct-member-unbound 3 MATCH "active uniform float material.kd has no binding; use --bind material.kd="
  --task phong "${common_vert}" "${conv}/glint-binding/struct-light/shader.frag" ${struct_binds})
set(array_colours --bind "colors[0]=Object Color" --bind "colors[1]=Light Color")
glint_convention_test(binding/array-elements 0 --task blinn-phong "${common_vert}"
  "${conv}/glint-binding/array-coefficients/shader.frag"
  --bind k[0]=Ambient --bind k[1]=Diffuse --bind k[2]=Specular --bind k[3]=Shininess ${array_colours})
glint_convention_test(binding/array-whole-constant 1 --task blinn-phong "${common_vert}"
  "${conv}/glint-binding/array-coefficients/shader.frag" --bind k=0.5 ${array_colours})
glint_convention_test(binding/array-unbound 3 MATCH "active uniform float k\\[4\\] has no binding; use --bind k=SEMANTIC"
  --task blinn-phong "${common_vert}" "${conv}/glint-binding/array-coefficients/shader.frag" ${array_colours})
glint_convention_test(binding/constants-blinn 0 --task blinn-phong "${common_vert}"
  "${conv}/glint-binding/constants/shader.frag" --bind blinn=true --bind tint=1,0.5,0 --param object_color=1,0.5,0)
glint_convention_test(binding/constants-phong 0 --task phong "${common_vert}"
  "${conv}/glint-binding/constants/shader.frag" --bind blinn=false --bind tint=1,0.5,0 --param object_color=1,0.5,0)
glint_convention_test(binding/constants-wrong-model 1 --task phong "${common_vert}"
  "${conv}/glint-binding/constants/shader.frag" --bind blinn=true --bind tint=1,0.5,0 --param object_color=1,0.5,0)
glint_convention_test(binding/constants-wrong-colour 1 --task phong "${common_vert}"
  "${conv}/glint-binding/constants/shader.frag" --bind blinn=false --bind tint=1,0.5,0)

# --param's contract: unknown keys, wrong arities, parameters the task does not use.
set(ref "${PROJECT_SOURCE_DIR}/shaders")
glint_convention_test(param/unknown-key 3 MATCH "--param shine=3: unknown key shine" --task phong
  "${ref}/phong.vert" "${ref}/phong.frag" --param shine=3)
glint_convention_test(param/wrong-arity 3 MATCH "light.position takes three finite numbers" --task phong
  "${ref}/phong.vert" "${ref}/phong.frag" --param light.position=1,2)
glint_convention_test(param/scalar-arity 3 MATCH "material.ka takes one finite number" --task phong
  "${ref}/phong.vert" "${ref}/phong.frag" --param material.ka=0.1,0.2)
glint_convention_test(param/unused-by-task 3 MATCH "task lambert does not use material.ks" --task lambert
  "${ref}/lambert.vert" "${ref}/lambert.frag" --param ks=0.5)
glint_convention_test(param/two-lights 3 MATCH "give one of them" --task phong
  "${ref}/phong.vert" "${ref}/phong.frag" --param light.position=1,2,3 --param light.direction=0,0,1)
# A parameter set the same in every case still checks the reference shader's maths.
glint_convention_test(param/reference-with-params 0 --task phong "${ref}/phong.vert" "${ref}/phong.frag"
  --param ka=0.2 --param shininess=8 --param light.color=1,0.9,0.8 --param object_color=0.2,0.6,1)
glint_convention_test(param/reference-light-direction 0 MATCH "pass +phong/sphere-fine " --task phong
  "${ref}/phong.vert" "${ref}/phong.frag" --param light.direction=-1,1,1)
