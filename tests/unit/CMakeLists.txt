# Unit tests of glint_core's pieces: pure CPU, no GL context, no GPU.
add_executable(glint_unit_tests
  lighting_terms_test.cpp
  lighting_model_test.cpp
  scene_test.cpp
  mesh_test.cpp
  value_and_semantics_test.cpp
  binding_forms_test.cpp
  binding_course_forms_test.cpp
  constant_attribute_test.cpp
  case_file_test.cpp
  compare_test.cpp
  png_io_test.cpp
  conditioning_compare_test.cpp
  reference_properties_test.cpp
  explains_test.cpp
  compact_sample_test.cpp
  bounded_screen_test.cpp
  combined_diagnosis_test.cpp
  normal_derivative_test.cpp
  catalogue_words_test.cpp
  parameter_fit_test.cpp
  parallel_test.cpp
  rasteriser_depth_test.cpp
  glsl_tokens_test.cpp
  shader_rewrites_test.cpp
  shader_facts_test.cpp
  compile_hints_test.cpp
  fact_diagnosis_test.cpp
  repair_candidates_test.cpp
  repair_space_edits_test.cpp
  zero_init_test.cpp
  sanitizer_instrument_test.cpp
  repair_json_test.cpp
)
target_include_directories(glint_unit_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
# The bundled shaders and the corpus, which the hint and fact tests read: the
# tree's absolute path only on the units that read it, since ccache cannot make
# a define relative and each unit given it misses the cache in any other clone
# (CI's). A new test that reads GLINT_SOURCE_DIR goes on this list.
set_source_files_properties(compile_hints_test.cpp fact_diagnosis_test.cpp
                            PROPERTIES COMPILE_DEFINITIONS "GLINT_SOURCE_DIR=\"${PROJECT_SOURCE_DIR}\"")
find_package(rapidcheck REQUIRED CONFIG)
target_link_libraries(glint_unit_tests PRIVATE glint_core GTest::gtest_main rapidcheck)
gtest_discover_tests(glint_unit_tests
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}
  PROPERTIES LABELS unit
  DISCOVERY_TIMEOUT 30
)
