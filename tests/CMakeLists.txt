find_package(GTest REQUIRED)
include(GoogleTest)

# Unit tests of the library's pieces (no GL unless a test says so).
add_subdirectory(unit)
# The CPU rasteriser's coverage against llvmpipe's on awkward triangles.
add_subdirectory(raster)
# Every case file as its own test, the shader corpora, the CLI's exit codes.
include(cases.cmake)
