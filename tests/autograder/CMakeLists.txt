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
glint_autograder_usage_test(missing-deb 3 "no such file" --task phong --out "${out}" --deb /nonexistent/glint.deb)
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
