# The house rules (docs/architecture.md's folder table) kept by the build.
add_executable(glint_layering_tests layering.cpp layering_test.cpp)
target_compile_definitions(glint_layering_tests PRIVATE GLINT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(glint_layering_tests PRIVATE GTest::gtest_main)
gtest_discover_tests(glint_layering_tests PROPERTIES LABELS "unit;layering" DISCOVERY_TIMEOUT 30)
