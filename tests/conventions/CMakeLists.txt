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
  set(detail)
  if(DEFINED t_MATCH)
    set(match_args "-DMATCH=${t_MATCH}")
    # The regexes read per-case lines and the closing verdict line: the verbose text's (issue 19).
    set(detail --verbose)
  endif()
  add_test(NAME "conventions/${name}"
           COMMAND ${CMAKE_COMMAND} -DEXPECT=${code} ${match_args} -P "${expect_exit_script}" --
                   $<TARGET_FILE:glint> check ${t_UNPARSED_ARGUMENTS} ${detail} ${glint_root_args} ${glint_mesh_args})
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

set(corpus "${PROJECT_SOURCE_DIR}/tests/corpus")

# Precision as browsers run it (issue 9): mediump runs at highp by default, the
# 16-bit run is a note beside the verdict, --precision as-written runs it as written.
set(prec "${conv}/precision")
glint_convention_test(precision/mediump-passes-with-16-bit-note 0
  MATCH "at 16 bits \\(mediump as phones run it\\): [0-9]+ of [0-9]+ cases would fail, worst [0-9]+ LSB in phong/.*verdict: PASS"
  --task phong "${ref}/phong.vert" "${prec}/phong-mediump.frag")
glint_convention_test(precision/as-written-fails-at-16-bits 1 MATCH "verdict: FAIL" --task phong
  "${ref}/phong.vert" "${prec}/phong-mediump.frag" --precision as-written)
glint_convention_test(precision/errors-on-the-students-line 2
  MATCH "mediump-syntax-error.frag:13: error: syntax error.*\\(glslang\\).*mediump-syntax-error.frag:13: error: syntax error.*\\(driver\\)"
  --task lambert "${ref}/lambert.vert" "${prec}/mediump-syntax-error.frag")
glint_convention_test(precision/unknown-mode 3 MATCH "--precision fp16: not one of browser, as-written"
  --task phong "${ref}/phong.vert" "${ref}/phong.frag" --precision fp16)

# --bind expressions: a bad one is an input error that shows where parsing stopped.
file(STRINGS "${corpus}/phong/valid/derived-bindings/args.txt" derived_binds_bad_ambient)
list(TRANSFORM derived_binds_bad_ambient REPLACE "^ambientColor=.*" "ambientColor=Ambient*Objekt Color")
glint_convention_test(bind/expression-unknown-semantic 3
  MATCH "--bind ambientColor=Ambient\\*Objekt Color: \"Objekt Color\" is not a uniform semantic \\(at column 9\\)"
  --task phong "${corpus}/phong/valid/derived-bindings/shader.vert" "${corpus}/phong/valid/derived-bindings/shader.frag"
  ${derived_binds_bad_ambient})
glint_convention_test(bind/expression-bad-component 3 MATCH "\"Light Position\" \\(vec3\\) has no component w"
  --task lambert "${ref}/lambert.vert" "${ref}/lambert.frag" --bind "lightPosition=Light Position.w")
glint_convention_test(bind/expression-dangling-operator 3 MATCH "expected a semantic or a number after this"
  --task lambert "${ref}/lambert.vert" "${ref}/lambert.frag" --bind "objectColor=Object Color*")
glint_convention_test(bind/expression-wrong-size 3 MATCH "uniform objectColor is vec3, but the expression gives a float"
  --task lambert "${ref}/lambert.vert" "${ref}/lambert.frag" --bind "objectColor=Light Position.x*2")

# A headlight: --param light.position=camera moves each case's light to its
# camera for both paths, so the same shader fails without it.
set(headlight "${corpus}/phong/valid/headlight-camera")
glint_convention_test(headlight/camera-light-without-param-fails 1 --task phong
  "${headlight}/shader.vert" "${headlight}/shader.frag")
glint_convention_test(headlight/light-position-camera-and-direction 3 MATCH "give one of them" --task phong
  "${headlight}/shader.vert" "${headlight}/shader.frag" --param light.position=camera --param light.direction=0,0,1)

# Textures: a sampler takes a 1x1 constant colour; nothing bound is "cannot check" (exit 5).
set(textured "${corpus}/phong/valid/texture-white")
glint_convention_test(texture/colour-out-of-range 3 MATCH "a sampler takes the colour of a 1x1 texture" --task phong
  "${textured}/shader.vert" "${textured}/shader.frag" --bind diffuseMap=2,0,0)
glint_convention_test(texture/unbound-is-cannot-check 5
  MATCH "cannot check: the shader samples texture diffuseMap.*--bind diffuseMap=1,1,1.*verdict: CANNOT CHECK"
  --task phong "${textured}/shader.vert" "${textured}/shader.frag" --no-isolation)

# three.js ShaderMaterial: messages name the student's own lines, not the prelude's.
glint_convention_test(threejs/material-error-on-students-line 2 MATCH "material-syntax-error/shader.frag:8: error: vNormall"
  --task phong "${conv}/threejs/material-syntax-error/shader.vert" "${conv}/threejs/material-syntax-error/shader.frag"
  --convention three)
glint_convention_test(threejs/unknown-convention 3 MATCH "--convention babylon: not one of shaderlab, three, three-raw"
  --task phong "${ref}/phong.vert" "${ref}/phong.frag" --convention babylon)
# The Raw shaders of threejs/ checked again with the convention's default names instead of --bind.
glint_convention_test(threejs/raw-default-names 0 --task phong --convention three-raw
  "${conv}/threejs/phong/shader.vert" "${conv}/threejs/phong/shader.frag"
  --bind "pointLightPosition=Light Position" --bind "pointLightColor=Light Color" --bind "diffuse=Object Color"
  --bind ambientStrength=Ambient --bind diffuseStrength=Diffuse --bind specularStrength=Specular)

# A uniform the task does not define (a Phong shader handed in for Lambert) is
# 0 with a warning, judged like any shader, not an input error — but Lambert's
# model has k_d = 1 and no light colour, so kd and lightColor are 1 and white,
# and a Phong shader with no ambient or specular is Lambert's model: it passes.
glint_convention_test(contract/undefined-by-task-is-zero 0
  MATCH "task lambert does not define ka \\(Ambient\\), ks \\(Specular\\), shininess \\(Shininess\\): left at 0"
  --task lambert "${ref}/phong.vert" "${ref}/phong.frag")
