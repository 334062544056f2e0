# The shader sanitizer on the GL path (llvmpipe): per operation, a shader doing
# exactly that op sets its site's flag where its arguments leave the domain,
# and does not where they stay inside.
add_executable(glint_sanitizer_tests sanitizer_gl_test.cpp)
target_link_libraries(glint_sanitizer_tests PRIVATE glint_core GTest::gtest_main)
gtest_discover_tests(glint_sanitizer_tests
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}
  PROPERTIES LABELS "unit;sanitizer"
  DISCOVERY_TIMEOUT 30
)
