# The reports: JUnit XML, Gradescope JSON and the HTML page from hand-made
# RunReports (unit tests), and the HTML page of real checks in headless Chromium.
if(NOT GLINT_DATA_TESTS_ONLY)
  add_executable(glint_report_tests
    junit_report_test.cpp
    gradescope_report_test.cpp
    html_report_test.cpp
    cannot_check_report_test.cpp
    student_answer_test.cpp
  )
  target_include_directories(glint_report_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(glint_report_tests PRIVATE glint_core GTest::gtest_main)
  gtest_discover_tests(glint_report_tests
    WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}
    PROPERTIES LABELS "unit;report"
    DISCOVERY_TIMEOUT 30
  )
endif()

# glint check --report into the build tree, index.html loaded in Chromium: the
# page loads, every image decodes, nothing markup-like from a shader message
# becomes an element; screenshots are kept in tests/report/html/ of the build tree.
# Skipped (not failed) where no chromium is installed (scripts/install-deps.sh installs it).
add_test(NAME report/html-in-chromium
         COMMAND ${CMAKE_COMMAND} -DGLINT=$<TARGET_FILE:glint> -DSOURCE=${PROJECT_SOURCE_DIR}
                 -DWORK=${CMAKE_CURRENT_BINARY_DIR}/html -DMESHES=${GLINT_TEST_MESHES}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/html_in_chromium.cmake)
set_tests_properties(report/html-in-chromium PROPERTIES
  SKIP_REGULAR_EXPRESSION "GLINT_SKIP:" TIMEOUT 600 RESOURCE_LOCK chromium LABELS report COST 30)

# Issue 19: the default text of a failing check (a buggy corpus shader with a
# pinned diagnosis) and of a passing one (the bundled solution), per task:
# line counts, the diagnosis's place, no internal mistake name.
set(glint_output_limit_shaders
  "lambert:gamma-applied" "gouraud:camera-from-view-translation" "phong:normal-not-renormalised"
  "blinn-phong:camera-from-view-translation" "flat:ambient-without-object-color")
foreach(entry IN LISTS glint_output_limit_shaders)
  string(REPLACE ":" ";" parts "${entry}")
  list(GET parts 0 task)
  list(GET parts 1 shader)
  set(buggy "${PROJECT_SOURCE_DIR}/tests/corpus/${task}/buggy/${shader}")
  if(NOT EXISTS "${buggy}/diagnosis.txt")
    message(FATAL_ERROR "${buggy}: output-limits needs a buggy shader with a pinned diagnosis.txt")
  endif()
  add_test(NAME report/output-limits/${task}/failing
           COMMAND ${CMAKE_COMMAND} -DGLINT=$<TARGET_FILE:glint> -DTASK=${task} -DKIND=failing
                   -DVERT=${buggy}/shader.vert -DFRAG=${buggy}/shader.frag -DSOURCE=${PROJECT_SOURCE_DIR}
                   -DWORK=${CMAKE_CURRENT_BINARY_DIR}/output-limits/${task}/failing -DMESHES=${GLINT_TEST_MESHES}
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/output_limits.cmake)
  add_test(NAME report/output-limits/${task}/passing
           COMMAND ${CMAKE_COMMAND} -DGLINT=$<TARGET_FILE:glint> -DTASK=${task} -DKIND=passing
                   -DVERT=${PROJECT_SOURCE_DIR}/shaders/${task}.vert -DFRAG=${PROJECT_SOURCE_DIR}/shaders/${task}.frag
                   -DSOURCE=${PROJECT_SOURCE_DIR} -DWORK=${CMAKE_CURRENT_BINARY_DIR}/output-limits/${task}/passing
                   -DMESHES=${GLINT_TEST_MESHES} -P ${CMAKE_CURRENT_SOURCE_DIR}/output_limits.cmake)
  set_tests_properties(report/output-limits/${task}/failing report/output-limits/${task}/passing
                       PROPERTIES LABELS report TIMEOUT 600)
endforeach()
