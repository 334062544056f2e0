# glint autograder: the generated run_autograder run against a simulated
# /autograder layout (AUTOGRADER_ROOT) for a passing, a failing, a broken and
# an empty submission, and each results.json checked.
add_test(NAME autograder/simulated-gradescope
         COMMAND ${CMAKE_COMMAND} -DGLINT=$<TARGET_FILE:glint> -DSOURCE=${PROJECT_SOURCE_DIR}
                 -DWORK=${CMAKE_CURRENT_BINARY_DIR}/simulated
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/simulated_gradescope.cmake)
set_tests_properties(autograder/simulated-gradescope PROPERTIES TIMEOUT 600 LABELS autograder)

function(glint_autograder_usage_test name code match)
  add_test(NAME "autograder/${name}"
           COMMAND ${CMAKE_COMMAND} -DEXPECT=${code} "-DMATCH=${match}"
                   -P "${PROJECT_SOURCE_DIR}/tests/expect_exit.cmake" -- $<TARGET_FILE:glint> autograder ${ARGN})
  set_tests_properties("autograder/${name}" PROPERTIES LABELS autograder)
endfunction()
set(out "${CMAKE_CURRENT_BINARY_DIR}/usage-out")
glint_autograder_usage_test(unknown-task 3 "not one of" --task toon --out "${out}")
glint_autograder_usage_test(no-out 3 "--out is required" --task phong)
glint_autograder_usage_test(bad-bind 3 "--bind" --task phong --out "${out}" --bind nonsense)
glint_autograder_usage_test(bad-param 3 "--param" --task lambert --out "${out}" --param shininess=8)
glint_autograder_usage_test(missing-meshes 3 "not a directory" --task phong --out "${out}" --meshes /nonexistent/meshes)
glint_autograder_usage_test(missing-root 3 "no cases/" --task phong --out "${out}" --root /nonexistent/root)
glint_autograder_usage_test(bad-config 3 "bad_course.toml:2: unknown key bonus" --task phong --out "${out}"
                           --config "${PROJECT_SOURCE_DIR}/tests/grade/bad_course.toml")
glint_autograder_usage_test(config-without-task-points 3 "no points for task phong" --task phong --out "${out}"
                           --config "${CMAKE_CURRENT_SOURCE_DIR}/lambert_only_course.toml")

# Links out of the submission refused without their contents; a nested pair graded (issue 22; issue 21, item 4).
add_test(NAME autograder/hostile-submission
         COMMAND ${CMAKE_COMMAND} -DGLINT=$<TARGET_FILE:glint> -DSOURCE=${PROJECT_SOURCE_DIR}
                 -DWORK=${CMAKE_CURRENT_BINARY_DIR}/hostile
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/hostile_submission.cmake)
set_tests_properties(autograder/hostile-submission PROPERTIES TIMEOUT 600 LABELS autograder)

# The zip on a machine with nothing but the C library (Gradescope's image
# brings glibc; everything else must be in the zip): an isolated root holding
# glibc, a static bash and busybox and /autograder/source with the unpacked
# zip, under chroot in its own mount namespace; setup.sh, then run_autograder
# for a passing, a failing, a broken and an empty submission, each
# results.json checked, and the loader trace showing nothing from outside the
# bundle but the C library. Skipped (77) where chroot or namespaces are denied.
add_test(NAME autograder/isolated-root
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/isolated_root.sh $<TARGET_FILE:glint> ${PROJECT_SOURCE_DIR}
                 ${CMAKE_CURRENT_BINARY_DIR}/isolated "${GLINT_TEST_MESHES}")
# COST: its last idle time (a fresh tree's ctest starts the long tests first).
set_tests_properties(autograder/isolated-root PROPERTIES TIMEOUT 900 LABELS autograder SKIP_RETURN_CODE 77 COST 80)
