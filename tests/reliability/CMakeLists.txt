# Reliability under hostile input and faults (issue 11): every input here has
# its expected exit code and message. Unit-level checks are in the gtest
# programs (labels unit;reliability); the CLI's in the reliability/ tests.
add_executable(glint_reliability_tests input_reliability_test.cpp fault_reliability_test.cpp hostile_round3_test.cpp
               info_log_scale_test.cpp limits_round3_test.cpp)
target_link_libraries(glint_reliability_tests PRIVATE glint_core GTest::gtest_main PkgConfig::LIBZIP)
gtest_discover_tests(glint_reliability_tests
  TEST_PREFIX "reliability/"
  TEST_FILTER "-InfoLogScale.*"
  PROPERTIES LABELS "unit;reliability"
  DISCOVERY_TIMEOUT 30
)
# Linear or it times out: quadratic quoting took minutes here (issue 22, finding 2).
add_test(NAME reliability/InfoLogScale.FourMiBShaderWithAWarningOnEveryLine
         COMMAND glint_reliability_tests --gtest_filter=InfoLogScale.FourMiBShaderWithAWarningOnEveryLine)
set_tests_properties(reliability/InfoLogScale.FourMiBShaderWithAWarningOnEveryLine
                     PROPERTIES TIMEOUT 60 LABELS "unit;reliability")

set(data "${CMAKE_CURRENT_SOURCE_DIR}/data")
set(shaders "${PROJECT_SOURCE_DIR}/shaders")
set(made "${CMAKE_CURRENT_BINARY_DIR}/inputs")
set(out "${CMAKE_CURRENT_BINARY_DIR}/out")
add_test(NAME reliability/make-inputs
         COMMAND ${CMAKE_COMMAND} "-DSRC=${CMAKE_CURRENT_SOURCE_DIR}" "-DOUT=${made}"
                 -P "${CMAKE_CURRENT_SOURCE_DIR}/make_inputs.cmake")
set_tests_properties(reliability/make-inputs PROPERTIES FIXTURES_SETUP glint_hostile_inputs LABELS reliability)

# glint_hostile(NAME CODE MATCH ARGS...): glint ARGS exits CODE with output matching MATCH.
function(glint_hostile name code match)
  add_test(NAME "reliability/${name}"
           COMMAND ${CMAKE_COMMAND} -DEXPECT=${code} "-DMATCH=${match}"
                   -P "${PROJECT_SOURCE_DIR}/tests/expect_exit.cmake" -- $<TARGET_FILE:glint> ${ARGN})
  set_tests_properties("reliability/${name}" PROPERTIES FIXTURES_REQUIRED glint_hostile_inputs LABELS reliability)
endfunction()
set(lambert_pair "${shaders}/lambert.vert" "${shaders}/lambert.frag")

# 1. OBJ meshes and case files.
glint_hostile(obj-index-past-the-end 3 "oob.obj:5: face vertex index 4 is out of range: the file has 3 vertices in all"
              run "${data}/oob-mesh.toml" ${glint_root_args})
glint_hostile(bundled-mesh-missing 3 "missing-mesh.toml:6: mesh.file: .*missing.obj: bundled OBJ mesh not found"
              run "${data}/missing-mesh.toml" ${glint_root_args})
glint_hostile(mesh-path-too-long 3 "long-mesh-path.toml:6: mesh.file: .*cannot look for the OBJ mesh: File name too long"
              run "${made}/long-mesh-path.toml" ${glint_root_args})
glint_hostile(case-shows-nothing 3 "looking-away.toml: the object covers no pixel on screen: not a valid case"
              run "${data}/looking-away.toml" ${glint_root_args})

# 2. Projects: no regex over a parser's message, numbers past double, nesting, zips.
glint_hostile(project-unterminated-string 3 "unterminated.json:1:[0-9]+: malformed JSON: syntax error"
              check --task lambert --project "${made}/unterminated.json" ${glint_root_args})
glint_hostile(project-number-overflow 3 "number-overflow.json:2:30: number overflow parsing '1e400'"
              check --task lambert --project "${made}/number-overflow.json" ${glint_root_args})
glint_hostile(project-deep-nesting 3 "deep.json:1:65: JSON nested more than 64 levels deep"
              check --task lambert --project "${made}/deep.json" ${glint_root_args})
glint_hostile(project-zip-without-state 3 "no state.json in the archive \\(it holds: notes-1.txt, .* and 5 more\\)"
              check --task lambert --project "${made}/no-state.zip" ${glint_root_args})
glint_hostile(project-binding-error-names-project 3 "unbound-uniform.json: cannot bind the shader's inputs:.*tint has no binding"
              check --task lambert --project "${made}/unbound-uniform.json" ${glint_root_args})

# 3. Shaders: verdicts and rejections, never CRASH.
glint_hostile(version-number-huge 2 "version-huge.vert:1: error"
              check --task lambert "${data}/shaders/version-huge.vert" "${data}/shaders/version-huge.frag" ${glint_root_args})
glint_hostile(nul-byte 3 "nul-byte.frag:21: not a text file \\(a NUL byte\\)"
              check --task lambert "${shaders}/lambert.vert" "${data}/shaders/nul-byte.frag" ${glint_root_args})
glint_hostile(identifier-100k-characters 2 "long-identifier.frag:[0-9]+: error: .*too long"
              check --task lambert "${shaders}/lambert.vert" "${made}/long-identifier.frag" ${glint_root_args})
glint_hostile(discard-everything 1 "FAIL +lambert/stiff/light-exactly-behind +the object is not drawn at [0-9]+ px"
              check --task lambert "${shaders}/lambert.vert" "${data}/shaders/discard.frag" ${glint_root_args})
glint_hostile(w-zero 1 "the object is not drawn at [0-9]+ px"
              check --task lambert "${data}/shaders/w-zero.vert" "${shaders}/lambert.frag" ${glint_root_args})

# 4. Outputs: checked before anything renders; a failed write is exit 3, never a verdict.
file(MAKE_DIRECTORY "${out}")
file(WRITE "${out}/a-file" "a file, not a directory\n")
glint_hostile(json-location-unwritable 3 "output error: --json: .*a-file/sub: cannot create the directory"
              check --task lambert ${lambert_pair} --json "${out}/a-file/sub/report.json" ${glint_root_args})
glint_hostile(report-dir-is-a-file 3 "output error: --report .*a-file: exists and is not a directory"
              check --task lambert ${lambert_pair} --report "${out}/a-file" ${glint_root_args})
glint_hostile(gradescope-location-unwritable 3 "output error: --gradescope"
              check --task lambert ${lambert_pair} --gradescope "${out}/a-file/results.json" ${glint_root_args})
# A full disk: RLIMIT_FSIZE (ulimit -f, in KiB) fails every write past 2 KiB with EFBIG.
# (No ";" in the script: expect_exit.cmake passes the command on as a CMake list.)
add_test(NAME reliability/json-on-full-disk
         COMMAND ${CMAKE_COMMAND} -DEXPECT=3 "-DMATCH=output error: .*full-disk.json: cannot write \\(write: File too large\\)"
                 -P "${PROJECT_SOURCE_DIR}/tests/expect_exit.cmake" --
                 sh -c "trap '' XFSZ && ulimit -f 2 && exec \"$0\" \"$@\"" $<TARGET_FILE:glint>
                 check --task lambert ${lambert_pair} --json "${out}/full-disk.json" ${glint_root_args})
add_test(NAME reliability/report-on-full-disk
         COMMAND ${CMAKE_COMMAND} -DEXPECT=3 "-DMATCH=output error: .*\\.png: cannot write"
                 -P "${PROJECT_SOURCE_DIR}/tests/expect_exit.cmake" --
                 sh -c "trap '' XFSZ && ulimit -f 2 && exec \"$0\" \"$@\"" $<TARGET_FILE:glint>
                 check --task lambert ${lambert_pair} --report "${out}/full-disk-report" ${glint_root_args})
set_tests_properties(reliability/json-on-full-disk reliability/report-on-full-disk PROPERTIES LABELS reliability)
# A whole report leaves no INCOMPLETE marker and no *.tmp files; a killed run leaves the marker.
add_test(NAME reliability/report-dir-whole-or-marked
         COMMAND ${CMAKE_COMMAND} -DGLINT=$<TARGET_FILE:glint> "-DOUT=${out}/marked" "-DROOT=${PROJECT_SOURCE_DIR}"
                 -P "${CMAKE_CURRENT_SOURCE_DIR}/report_marker.cmake")
set_tests_properties(reliability/report-dir-whole-or-marked PROPERTIES LABELS reliability)

# 5. Hostile submissions, round 3 (issue 22) and nested submissions (issue 21, item 4).
add_test(NAME reliability/grade-links-and-names
         COMMAND ${CMAKE_COMMAND} -DGLINT=$<TARGET_FILE:glint> "-DSOURCE=${PROJECT_SOURCE_DIR}"
                 "-DWORK=${CMAKE_CURRENT_BINARY_DIR}/grade-links" -P "${CMAKE_CURRENT_SOURCE_DIR}/grade_links.cmake")
add_test(NAME reliability/batch-hostile-lists
         COMMAND ${CMAKE_COMMAND} -DGLINT=$<TARGET_FILE:glint> "-DSOURCE=${PROJECT_SOURCE_DIR}"
                 "-DWORK=${CMAKE_CURRENT_BINARY_DIR}/batch-lists" -P "${CMAKE_CURRENT_SOURCE_DIR}/batch_lists.cmake")
set_tests_properties(reliability/grade-links-and-names reliability/batch-hostile-lists PROPERTIES LABELS reliability
                     TIMEOUT 300)
set(phong_pair "${shaders}/phong.vert" "${shaders}/phong.frag")
glint_hostile(bind-nan 3 "--bind ka=nan: uniform ka is float, and nan is not a finite number\n    nan\n    \\^"
              check --task phong ${phong_pair} --bind ka=nan ${glint_root_args})
glint_hostile(bind-inf-vector 3 "inf is not a finite number\n    1,inf,1\n      \\^"
              check --task phong ${phong_pair} --bind "objectColor=1,inf,1" ${glint_root_args})
glint_hostile(bind-overflowing-product 3 "1e\\+308 is beyond a 32-bit float.*\n    1e308\\*1e308\n    \\^"
              check --task phong ${phong_pair} "--bind" "ka=1e308*1e308" ${glint_root_args})
glint_hostile(param-beyond-float 3 "object_color takes finite numbers within a 32-bit float's range.*\n +\\^"
              check --task phong ${phong_pair} --param object_color=1e308,1,1 ${glint_root_args})
string(ASCII 27 esc_byte)
file(WRITE "${out}/control-bytes.frag" "void main() {}\n// ${esc_byte}[2J\n")
glint_hostile(shader-with-control-bytes 3 "control-bytes.frag:2: not a text file \\(byte 0x1b\\)"
              check --task lambert "${shaders}/lambert.vert" "${out}/control-bytes.frag" ${glint_root_args})
# 6. Issue 22: the source rewriter reads a shader as the driver's preprocessor does.
set(three_material "${PROJECT_SOURCE_DIR}/tests/corpus/phong/valid/three-material")
file(STRINGS "${three_material}/args.txt" three_args)
set(mediump_vert "${PROJECT_SOURCE_DIR}/tests/corpus/phong/valid/mediump-es300/shader.vert")
glint_hostile(three-version-line-30000-characters 0 "verdict: PASS"
              check --task phong "${three_material}/shader.vert" "${made}/three-long-version.frag" ${three_args} ${glint_root_args})
# A // comment ends at a lone CR: the mediump after it runs at highp, as LF's does (not FAIL 0/17 at 16 bits).
glint_hostile(cr-only-line-ends-promoted 0 "verdict: PASS.*at 16 bits \\(mediump as phones run it\\)"
              check --task phong "${made}/cr-only-mediump.vert" "${made}/cr-only-mediump.frag" ${glint_root_args})
glint_hostile(cr-only-three-keeps-the-shader 0 "verdict: PASS"
              check --task phong "${three_material}/shader.vert" "${made}/cr-only-three.frag" ${three_args} ${glint_root_args})
glint_hostile(continued-mediump-promoted 0 "verdict: PASS.*at 16 bits \\(mediump as phones run it\\)"
              check --task phong "${mediump_vert}" "${made}/continued-mediump.frag" ${glint_root_args})
glint_hostile(continued-comment-opens-no-block-comment 0 "verdict: PASS.*at 16 bits \\(mediump as phones run it\\)"
              check --task phong "${mediump_vert}" "${made}/continued-comment.frag" ${glint_root_args})
glint_hostile(three-comment-naming-gl-fragcolor 0 "verdict: PASS"
              check --task phong "${three_material}/shader.vert" "${made}/three-own-output.frag" ${three_args} ${glint_root_args})
glint_hostile(three-line-directive-blames-the-student 2 "three-line-directive.frag:8: error: vNormall"
              check --task phong "${PROJECT_SOURCE_DIR}/tests/conventions/threejs/material-syntax-error/shader.vert"
              "${made}/three-line-directive.frag" --convention three ${glint_root_args})
glint_hostile(three-late-version-rejected 2 "three-late-version.frag:28: error: #version: must occur first in shader"
              check --task phong "${three_material}/shader.vert" "${made}/three-late-version.frag" ${three_args} ${glint_root_args})
# The piglit export: no shader line opens a shader_runner section; only the driver's attributes are columns.
foreach(pair IN ITEMS piglit-inject piglit-unused-attribute)
  add_test(NAME reliability/export-${pair}
           COMMAND ${CMAKE_COMMAND} -DGLINT=$<TARGET_FILE:glint> "-DOUT=${out}/export-${pair}"
                   "-DSHADERS=${data}/${pair}" "-DROOT=${PROJECT_SOURCE_DIR}"
                   -P "${CMAKE_CURRENT_SOURCE_DIR}/piglit_export_sections.cmake")
  set_tests_properties(reliability/export-${pair} PROPERTIES LABELS reliability)
endforeach()

# Issue 22, round 3: glslang under the check's limits in export --piglit (finding 2), and
# timeouts that neither load nor how far a shader got decide (finding 15).
glint_hostile(export-macro-bomb 2 "glint: glslang (did not finish within --timeout|ran out of memory).*nothing to export"
              export --piglit --task lambert "${shaders}/lambert.vert" "${data}/shaders/macro-bomb.frag"
              --out "${out}/macro-bomb" --timeout 5 --memory-limit 2048 ${glint_root_args})
set_tests_properties(reliability/export-macro-bomb PROPERTIES TIMEOUT 60)
# glslang's stack overflows: SIGSEGV, or SIGABRT where AddressSanitizer catches it (the sanitize preset).
glint_hostile(export-deep-expression 2 "glint: glslang crashed \\(signal (11, SIGSEGV|6, SIGABRT)\\).*nothing to export"
              export --piglit --task lambert "${shaders}/lambert.vert" "${data}/shaders/macro-deep-expression.frag"
              --out "${out}/deep-expression" ${glint_root_args})
glint_hostile(check-macro-bomb 1 "TIMEOUT|CRASH"
              check --task lambert "${shaders}/lambert.vert" "${data}/shaders/macro-bomb.frag"
              --timeout 5 --memory-limit 2048 ${glint_root_args})
set_tests_properties(reliability/check-macro-bomb PROPERTIES TIMEOUT 60)
add_test(NAME reliability/timeout-deterministic-under-load
         COMMAND ${CMAKE_COMMAND} -DGLINT=$<TARGET_FILE:glint> -DSOURCE=${PROJECT_SOURCE_DIR}
                 -DWORK=${CMAKE_CURRENT_BINARY_DIR}/timeout-determinism
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/timeout_determinism.cmake)
set_tests_properties(reliability/timeout-deterministic-under-load PROPERTIES
  TIMEOUT 300 RUN_SERIAL TRUE LABELS reliability)
