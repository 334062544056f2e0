# The reports: JUnit XML, Gradescope JSON and the HTML page from hand-made
# RunReports (unit tests), and the HTML page of real checks in headless Chromium.
if(NOT GLINT_DATA_TESTS_ONLY)
  add_executable(glint_report_tests
    junit_report_test.cpp
    gradescope_report_test.cpp
    html_report_test.cpp
    cannot_check_report_test.cpp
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
  SKIP_REGULAR_EXPRESSION "GLINT_SKIP:" TIMEOUT 600 RESOURCE_LOCK chromium LABELS report)
