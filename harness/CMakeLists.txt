# The harness library. Its folders, what each holds and what each may include,
# are the table in docs/architecture.md (tests/layering keeps it):
#   case/ -> scene/ (+ shader/, mesh/) -> gl/ (render) | reference/ (CPU) -> compare/
#   -> diagnose/ -> outcome/ (the results) -> report/ (for people and tools)
# run/ drives a shader pair through it, check/ one student's check or a batch,
# grade/ a class, cli/ (the glint executable) the verbs.
add_library(glint_core STATIC
  util/allocator_tuning.cpp
  util/parallel.cpp
  util/atomic_file.cpp
  util/json_dump.cpp
  util/base64.cpp
  util/utf8.cpp
  util/input_limits.cpp
  util/printable.cpp
  case/case_file.cpp
  case/case_scene.cpp
  scene/task.cpp
  scene/scene.cpp
  shader/glsl_value.cpp
  scene/semantics.cpp
  scene/binding.cpp
  scene/bind_expression.cpp
  scene/param_overrides.cpp
  project/json_guard.cpp
  project/project_file.cpp
  project/project_case.cpp
  mesh/procedural.cpp
  mesh/obj_validate.cpp
  mesh/obj_loader.cpp
  mesh/mesh_spec.cpp
  shader/shader_source.cpp
  shader/glslang_validator.cpp
  shader/shader_facts.cpp
  shader/compile_hints.cpp
  shader/convention.cpp
  shader/precision.cpp
  shader/zero_init.cpp
  shader/sanitizer.cpp
  shader/glsl_tokens.cpp
  shader/source_rewriter.cpp
  shader/repair_edit.cpp
  shader/declared_uniforms.cpp
  gl/egl_context.cpp
  gl/gl_program.cpp
  gl/gl_renderer.cpp
  reference/rasteriser.cpp
  reference/undefined_ops.cpp
  reference/lighting_terms.cpp
  reference/lighting_model.cpp
  isolate/supervisor.cpp
  isolate/worker_pool.cpp
  export/piglit_export.cpp
  reference/formulation.cpp
  reference/shading_samples.cpp
  reference/reference_renderer.cpp
  diagnose/material_parameter.cpp
  diagnose/parameter_fit.cpp
  diagnose/bounded_screen.cpp
  diagnose/compact_sample.cpp
  diagnose/judge.cpp
  diagnose/sanitizer_verdict.cpp
  diagnose/diagnosis.cpp
  diagnose/shader_fact_diagnosis.cpp
  compare/shown_image.cpp
  compare/student_image.cpp
  compare/image_compare.cpp
  util/png_io.cpp
  outcome/verdict.cpp
  outcome/case_outcome.cpp
  outcome/run_report.cpp
  outcome/run_diagnosis.cpp
  outcome/outcome_json.cpp
  report/text_report.cpp
  report/student_answer.cpp
  report/fix_text.cpp
  report/image_report.cpp
  report/outcome_text.cpp
  report/html_report.cpp
  report/junit_report.cpp
  report/gradescope_report.cpp
  report/course_file.cpp
  report/class_index.cpp
  run/shader_under_test.cpp
  run/case_runner.cpp
  run/inert_samplers.cpp
  run/reference_images.cpp
  run/suite_runner.cpp
  run/isolated_validation.cpp
  repair/repair_candidates.cpp
  repair/repair_search.cpp
  check/data_paths.cpp
  check/check_args.cpp
  check/check_run.cpp
  check/check_job.cpp
  check/check_batch.cpp
  check/submission.cpp
  check/submission_files.cpp
  check/batch_entries.cpp
  grade/grade_result.cpp
  grade/grade_runner.cpp
  grade/autograder_script.cpp
  grade/autograder_bundle.cpp
  grade/grade_in_workers.cpp
  grade/shards.cpp
  sweep/knob.cpp
  sweep/sweep.cpp
  sweep/sweep_output.cpp
  sweep/progress_bar.cpp
  crosscheck/agreement.cpp
  crosscheck/browser_page.cpp
  crosscheck/chromium.cpp
  crosscheck/cross_check.cpp
)
target_include_directories(glint_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(glint_core PUBLIC
  glm::glm
  fmt::fmt
  nlohmann_json::nlohmann_json
  tomlplusplus::tomlplusplus
  tinyobjloader::tinyobjloader
  glslang::glslang
  glslang::glslang-default-resource-limits
  PkgConfig::EPOXY
  PkgConfig::EGL
  PNG::PNG
  PkgConfig::LIBZIP
  CLI11::CLI11
)
target_compile_definitions(glint_core PUBLIC GLM_FORCE_CTOR_INIT)
# Only the file that resolves the data root sees the source tree's path, so a
# move of the tree recompiles one object.
set_source_files_properties(check/data_paths.cpp PROPERTIES COMPILE_DEFINITIONS GLINT_DATA_DIR="${GLINT_DATA_DIR}")

add_executable(glint
  cli/main.cpp
  cli/version.cpp
  cli/check_verb.cpp
  cli/batch_verb.cpp
  cli/export_verb.cpp
  cli/run_verb.cpp
  cli/bless_verb.cpp
  cli/stability_verb.cpp
  cli/grade_verb.cpp
  cli/sweep_verb.cpp
  cli/autograder_verb.cpp
)
target_compile_definitions(glint PRIVATE
  GLINT_VERSION="${PROJECT_VERSION}"
  GLINT_BUILD_EGL_VERSION="${EGL_VERSION}"
  GLINT_BUILD_MESA_VERSION="${GLINT_BUILD_MESA_VERSION}")
target_link_libraries(glint PRIVATE glint_core)
# CLI11 (2.1, header-only) is most of a cold build's time in every file that
# includes it (about 15 s of CPU each, the heaviest units of the build): the
# verbs compile as one unit, and the library's two files that parse check's
# arguments as another, so it is parsed and optimised twice, not thirteen times.
# (A unity file is plain text, so ccache caches it like any other.)
set_target_properties(glint PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 0)
set_target_properties(glint_core PROPERTIES UNITY_BUILD ON UNITY_BUILD_MODE GROUP)
set_source_files_properties(check/check_args.cpp check/batch_entries.cpp PROPERTIES UNITY_GROUP cli11)
