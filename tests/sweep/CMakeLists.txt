# glint sweep: the knob and series parsers, slopes and CSV (pure CPU), a small
# sweep end to end through the isolated children (headless llvmpipe), and the
# verb's command line.
add_executable(glint_sweep_tests
  knob_test.cpp
  sweep_end_to_end_test.cpp
)
# The tree's absolute path only where it is read (a define ccache cannot make relative).
set_source_files_properties(sweep_end_to_end_test.cpp PROPERTIES COMPILE_DEFINITIONS "GLINT_SOURCE_DIR=\"${PROJECT_SOURCE_DIR}\"")
target_link_libraries(glint_sweep_tests PRIVATE glint_core GTest::gtest_main)
gtest_discover_tests(glint_sweep_tests
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}
  PROPERTIES LABELS sweep
  DISCOVERY_TIMEOUT 30
)

function(glint_sweep_cli_test name code match)
  add_test(NAME "sweep/cli/${name}"
           COMMAND ${CMAKE_COMMAND} -DEXPECT=${code} "-DMATCH=${match}"
                   -P "${CMAKE_CURRENT_SOURCE_DIR}/../expect_exit.cmake" -- $<TARGET_FILE:glint> ${ARGN})
  set_tests_properties("sweep/cli/${name}" PROPERTIES LABELS sweep)
endfunction()
set(sweep_root --root "${PROJECT_SOURCE_DIR}")
glint_sweep_cli_test(help 0 "--series TASK\\[@AGAINST\\]\\[:VERT:FRAG\\]" sweep --help)
glint_sweep_cli_test(bad-knob 3 "unknown knob \"colour\"" sweep --task gouraud --case gouraud/sphere-coarse
                     --vary colour=1,2 ${sweep_root})
glint_sweep_cli_test(bad-progression 3 "FROM is larger than TO" sweep --task gouraud --case gouraud/sphere-coarse
                     --vary tessellation=64:8:x2 ${sweep_root})
glint_sweep_cli_test(unknown-case 3 "no such case" sweep --task gouraud --case gouraud/nonexistent
                     --vary tessellation=8 ${sweep_root})
glint_sweep_cli_test(shader-pair-needs-one-task 3 "exactly one --task" sweep --task gouraud --task phong
                     "${PROJECT_SOURCE_DIR}/shaders/phong.vert" "${PROJECT_SOURCE_DIR}/shaders/phong.frag"
                     --case gouraud/sphere-coarse --vary tessellation=8 ${sweep_root})
glint_sweep_cli_test(two-points 0 "gouraud vs phong .*phong vs phong .*fitted slopes.*wrote .*sweep\\.csv.*sweep\\.png"
                     sweep --task gouraud --task phong --against phong --case gouraud/sphere-coarse
                     --vary tessellation=8,32 --repeat 1 -o "${CMAKE_CURRENT_BINARY_DIR}/cli-two-points/sweep.csv"
                     ${sweep_root})
