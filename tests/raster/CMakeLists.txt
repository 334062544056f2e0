# The CPU rasteriser's exact coverage against llvmpipe's, pixel by pixel, on
# awkward triangles. Needs a headless llvmpipe GLES 3 context (EGL surfaceless).
add_executable(glint_raster_tests
  raster_vs_llvmpipe_test.cpp
)
target_link_libraries(glint_raster_tests PRIVATE glint_core GTest::gtest_main)
gtest_discover_tests(glint_raster_tests
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}
  PROPERTIES LABELS raster
  DISCOVERY_TIMEOUT 30
)
