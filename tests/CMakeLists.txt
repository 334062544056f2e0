find_package(GTest REQUIRED)
include(GoogleTest)

# GLINT_DATA_TESTS_ONLY skips the compiled test programs (a quick loop over
# cases and corpora while editing them).
option(GLINT_DATA_TESTS_ONLY "Register only the case, corpus and CLI tests" OFF)
if(NOT GLINT_DATA_TESTS_ONLY)
  # Unit tests of the library's pieces.
  add_subdirectory(unit)
  # The folder table of docs/architecture.md, kept: no include against it, no cycle.
  add_subdirectory(layering)
  # The CPU rasteriser's coverage against llvmpipe's on awkward triangles, and
  # glint sweep (knob parser, a small sweep end to end, the verb's command
  # line): not in the sanitize build, whose ctest (scripts/test.sh) runs the
  # labels unit|reliability|fuzz|sanitize-sample, none of which these carry;
  # building them under ASan cost CI time for tests it never ran.
  if(NOT GLINT_SANITIZE)
    add_subdirectory(raster)
    add_subdirectory(sweep)
  endif()
  # The shader sanitizer's instrumented render on llvmpipe, one operation at a time.
  add_subdirectory(sanitizer)
endif()
# Every case file as its own test, the shader corpora, the CLI's exit codes.
include(cases.cmake)
# Reports (HTML in headless Chromium, JUnit, Gradescope) and glint grade.
add_subdirectory(report)
add_subdirectory(grade)
# Third-party conventions (LearnOpenGL, three.js) with --bind and --param;
# ShaderLabWeb project files (--project).
add_subdirectory(conventions)
add_subdirectory(project)
# cmake --install into a staging prefix and the .deb (tests/install).
add_subdirectory(install)
# glint autograder against a simulated /autograder (tests/autograder).
add_subdirectory(autograder)
# --cross-check browser (tests/crosscheck).
add_subdirectory(crosscheck)
# glint export --piglit under piglit's shader_runner.
add_subdirectory(piglit)
# Hostile inputs and faults (issue 11): exit codes and messages, and the gtest
# programs of the parsers, writers and the supervisor.
if(NOT GLINT_DATA_TESTS_ONLY)
  add_subdirectory(reliability)
endif()
