# The house rules (docs/architecture.md's folder table) kept by the build.
add_executable(glint_layering_tests layering.cpp layering_test.cpp)
# The tree's absolute path only where it is read: a define ccache cannot make
# relative, so every unit given it misses the cache in any other clone (CI's).
set_source_files_properties(layering_test.cpp PROPERTIES COMPILE_DEFINITIONS "GLINT_SOURCE_DIR=\"${PROJECT_SOURCE_DIR}\"")
target_link_libraries(glint_layering_tests PRIVATE GTest::gtest_main)
gtest_discover_tests(glint_layering_tests PROPERTIES LABELS "unit;layering" DISCOVERY_TIMEOUT 30)
