# glint grade: submission discovery, verdicts and the CSV (unit tests); twenty
# generated submissions graded end to end; the verb's usage errors.
if(NOT GLINT_DATA_TESTS_ONLY)
  add_executable(glint_grade_tests grade_test.cpp course_test.cpp)
  # course_test reads the reporters' hand-made RunReports.
  target_include_directories(glint_grade_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/report)
  target_link_libraries(glint_grade_tests PRIVATE glint_core GTest::gtest_main)
  gtest_discover_tests(glint_grade_tests
    WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}
    PROPERTIES LABELS "unit;grade"
    DISCOVERY_TIMEOUT 30
  )
endif()

# --timeout limits each submission's whole check (every case of the task), so
# the test runs alone: beside other tests on a small machine a correct
# submission could run out of time.
set(GLINT_GRADE_TEST_TIMEOUT 5 CACHE STRING "glint grade --timeout in tests/grade (seconds per submission)")
add_test(NAME grade/twenty-submissions
         COMMAND ${CMAKE_COMMAND} -DGLINT=$<TARGET_FILE:glint> -DSOURCE=${PROJECT_SOURCE_DIR}
                 -DWORK=${CMAKE_CURRENT_BINARY_DIR}/twenty -DMESHES=${GLINT_TEST_MESHES}
                 -DTIMEOUT=${GLINT_GRADE_TEST_TIMEOUT}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/grade_twenty.cmake)
set_tests_properties(grade/twenty-submissions PROPERTIES TIMEOUT 600 RUN_SERIAL TRUE LABELS grade)
# The same twenty, one `glint check` process each (the old way) and every
# case's images: the same verdicts as the shared workers give. Each process
# also pays its own start-up inside the time limit, hence the longer one.
add_test(NAME grade/twenty-submissions-per-process
         COMMAND ${CMAKE_COMMAND} -DGLINT=$<TARGET_FILE:glint> -DSOURCE=${PROJECT_SOURCE_DIR}
                 -DWORK=${CMAKE_CURRENT_BINARY_DIR}/twenty-per-process -DMESHES=${GLINT_TEST_MESHES}
                 -DTIMEOUT=10 -DIMAGES=all -DEXTRA=--per-process
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/grade_twenty.cmake)
set_tests_properties(grade/twenty-submissions-per-process PROPERTIES TIMEOUT 600 RUN_SERIAL TRUE LABELS grade)

function(glint_grade_usage_test name code match)
  add_test(NAME "grade/${name}"
           COMMAND ${CMAKE_COMMAND} -DEXPECT=${code} "-DMATCH=${match}"
                   -P "${PROJECT_SOURCE_DIR}/tests/expect_exit.cmake" -- $<TARGET_FILE:glint> grade ${ARGN})
  set_tests_properties("grade/${name}" PROPERTIES LABELS grade)
endfunction()
set(corpus "${PROJECT_SOURCE_DIR}/tests/corpus/lambert")
glint_grade_usage_test(help 0 "--jobs.*--out.*--timeout" --help)
glint_grade_usage_test(missing-dir 3 "not a directory of submissions" /nonexistent --task lambert)
glint_grade_usage_test(unknown-task 3 "not one of" "${corpus}" --task toon)
glint_grade_usage_test(no-task 3 "--task is required" "${corpus}")
glint_grade_usage_test(bad-jobs 3 "--jobs" "${corpus}" --task lambert --jobs 0)
glint_grade_usage_test(out-inside-dir 3 "must not lie inside" "${corpus}" --task lambert --out "${corpus}/graded"
                       --root "${PROJECT_SOURCE_DIR}")
glint_grade_usage_test(out-inside-dir-trailing-slash 3 "must not lie inside" "${corpus}/" --task lambert
                       --out "${corpus}//graded/" --root "${PROJECT_SOURCE_DIR}")

# Two shards merged equal one run (issue 21, item 5); the class overview's
# escaping (item 6); the merge's and --shard's refusals; a course file's points (item 3).
add_test(NAME grade/shards-merge-as-one-run
         COMMAND ${CMAKE_COMMAND} -DGLINT=$<TARGET_FILE:glint> -DSOURCE=${PROJECT_SOURCE_DIR}
                 -DWORK=${CMAKE_CURRENT_BINARY_DIR}/shards
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/shard_merge.cmake)
set_tests_properties(grade/shards-merge-as-one-run PROPERTIES TIMEOUT 900 RUN_SERIAL TRUE LABELS grade)
glint_grade_usage_test(bad-config 3 "bad_course.toml:2: unknown key" "${corpus}" --task lambert
                       --config "${CMAKE_CURRENT_SOURCE_DIR}/bad_course.toml" --root "${PROJECT_SOURCE_DIR}")
glint_grade_usage_test(bad-shard 3 "counted from 1" "${corpus}" --task lambert --shard 0/2)
glint_grade_usage_test(merge-missing 3 "grade.json: no such file" --merge /nonexistent/shard --out /tmp/glint-merge-never)
