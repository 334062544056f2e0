# --cross-check browser: the page, the base64 readback and the agreement
# measure (unit tests); the five reference solutions on a sample of cases in
# headless Chromium, which must agree with llvmpipe away from edges; a shader
# with an uninitialised variable, which must be flagged; a missing Chromium,
# which must be a message and not a failure.
if(NOT GLINT_DATA_TESTS_ONLY)
  add_executable(glint_crosscheck_tests crosscheck_test.cpp)
  target_link_libraries(glint_crosscheck_tests PRIVATE glint_core GTest::gtest_main)
  gtest_discover_tests(glint_crosscheck_tests
    WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}
    PROPERTIES LABELS "unit;crosscheck"
    DISCOVERY_TIMEOUT 30
  )
endif()

# One Chromium per glint process (a check, a grade worker); the checks run one
# after another. The browser tests hold the `chromium` lock (one Chromium at a
# time), not the whole suite: glint bounds the browser's run itself (60 s for
# its launch, --timeout for the page's load and for each case, wall clock),
# and a check's verdict is llvmpipe's, so a busy neighbour costs them time,
# not a result. RUN_SERIAL left the second core idle for their minute and a
# half.
add_test(NAME crosscheck/browser
         COMMAND ${CMAKE_COMMAND} -DGLINT=$<TARGET_FILE:glint> -DSOURCE=${PROJECT_SOURCE_DIR}
                 -DWORK=${CMAKE_CURRENT_BINARY_DIR}/browser
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/browser_cross_check.cmake)
# COST (here and on the other long tests): seconds of the last idle run, so that
# ctest without cost data of its own (a fresh clone, CI) starts the long tests,
# and the chromium lock's chain of ~3 minutes, first instead of last.
set_tests_properties(crosscheck/browser PROPERTIES
  SKIP_REGULAR_EXPRESSION "GLINT_SKIP:" TIMEOUT 1200 RESOURCE_LOCK chromium LABELS crosscheck COST 60)

add_test(NAME crosscheck/no-chromium
         COMMAND ${CMAKE_COMMAND} -E env GLINT_CHROMIUM=/nonexistent/chromium
                 ${CMAKE_COMMAND} -DEXPECT=0 "-DMATCH=cross-check browser: not run: .GLINT_CHROMIUM is not an executable"
                 -P "${PROJECT_SOURCE_DIR}/tests/expect_exit.cmake" --
                 $<TARGET_FILE:glint> check --task lambert ${PROJECT_SOURCE_DIR}/shaders/lambert.vert
                 ${PROJECT_SOURCE_DIR}/shaders/lambert.frag --root ${PROJECT_SOURCE_DIR} --cross-check browser)
set_tests_properties(crosscheck/no-chromium PROPERTIES LABELS crosscheck)
add_test(NAME crosscheck/unknown-kind
         COMMAND ${CMAKE_COMMAND} -DEXPECT=3 "-DMATCH=--cross-check"
                 -P "${PROJECT_SOURCE_DIR}/tests/expect_exit.cmake" --
                 $<TARGET_FILE:glint> check --task lambert ${PROJECT_SOURCE_DIR}/shaders/lambert.vert
                 ${PROJECT_SOURCE_DIR}/shaders/lambert.frag --root ${PROJECT_SOURCE_DIR} --cross-check firefox)
set_tests_properties(crosscheck/unknown-kind PROPERTIES LABELS crosscheck)

# Issue 22, round 3: Chromium never as root, in its sandbox where the kernel
# allows (finding 6), and its time tied to --timeout (finding 14).
add_test(NAME crosscheck/sandbox
         COMMAND ${CMAKE_COMMAND} -DGLINT=$<TARGET_FILE:glint> -DSOURCE=${PROJECT_SOURCE_DIR}
                 -DWORK=${CMAKE_CURRENT_BINARY_DIR}/sandbox -P ${CMAKE_CURRENT_SOURCE_DIR}/sandbox.cmake)
set_tests_properties(crosscheck/sandbox PROPERTIES LABELS crosscheck TIMEOUT 300)
add_test(NAME crosscheck/browser-endless-loop
         COMMAND ${CMAKE_COMMAND} -DGLINT=$<TARGET_FILE:glint> -DSOURCE=${PROJECT_SOURCE_DIR}
                 -DWORK=${CMAKE_CURRENT_BINARY_DIR}/browser-endless -P ${CMAKE_CURRENT_SOURCE_DIR}/browser_timeout.cmake)
set_tests_properties(crosscheck/browser-endless-loop PROPERTIES
  SKIP_REGULAR_EXPRESSION "GLINT_SKIP:" TIMEOUT 400 RESOURCE_LOCK chromium LABELS crosscheck COST 70)

# Issue 24: where Chromium and llvmpipe differ on a case in which the shader
# itself meets an undefined operation (pow of a negative base, clamped only
# after pow), the warning names the sanitizer's finding there.
add_test(NAME crosscheck/undefined-operation-named
         COMMAND ${CMAKE_COMMAND} -DEXPECT=1
                 "-DMATCH=implementation-dependent: .*the shader meets an undefined operation in this case \\(pow at [^ ]*shader.vert:35 on [0-9]+ px"
                 -P "${PROJECT_SOURCE_DIR}/tests/expect_exit.cmake" --
                 $<TARGET_FILE:glint> check --task gouraud
                 ${PROJECT_SOURCE_DIR}/tests/corpus/gouraud/buggy/pow-clamped-after/shader.vert
                 ${PROJECT_SOURCE_DIR}/tests/corpus/gouraud/buggy/pow-clamped-after/shader.frag
                 --root ${PROJECT_SOURCE_DIR} --no-fix --cross-check browser)
set_tests_properties(crosscheck/undefined-operation-named PROPERTIES
  SKIP_REGULAR_EXPRESSION "cross-check browser: not run" TIMEOUT 600 RESOURCE_LOCK chromium LABELS crosscheck
  COST 15)

# Issue 23 target 5: glint grade --cross-check browser, its result in grade's
# reports (summary.csv, grade.json, each check.json). Two submissions of two
# cases: one browser for the grade worker, a page for each submission.
add_test(NAME crosscheck/grade
         COMMAND ${CMAKE_COMMAND} -DGLINT=$<TARGET_FILE:glint> -DSOURCE=${PROJECT_SOURCE_DIR}
                 -DWORK=${CMAKE_CURRENT_BINARY_DIR}/grade -P ${CMAKE_CURRENT_SOURCE_DIR}/grade_cross_check.cmake)
set_tests_properties(crosscheck/grade PROPERTIES
  SKIP_REGULAR_EXPRESSION "GLINT_SKIP:" TIMEOUT 600 RESOURCE_LOCK chromium LABELS crosscheck)
