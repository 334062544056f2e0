# The harness library, one folder per stage of the data flow:
#   case/ -> scene/ (+ mesh/) -> gl/ (render) | reference/ (CPU) -> compare/ -> report/
# shader/ is glslang's validation; run/ is the executor that drives a case
# through both paths; cli/ is the glint executable.
# project/ reads ShaderLabWeb's saved projects (.json, or .zip through libzip).
add_library(glint_core STATIC
  util/allocator_tuning.cpp
  util/parallel.cpp
  util/atomic_file.cpp
  util/input_limits.cpp
  case/case_file.cpp
  scene/task.cpp
  scene/scene.cpp
  scene/value.cpp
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
  shader/convention.cpp
  shader/precision.cpp
  shader/glsl_tokens.cpp
  shader/source_rewriter.cpp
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
  diagnose/parameter_fit.cpp
  diagnose/judge.cpp
  diagnose/diagnosis.cpp
  compare/shown_image.cpp
  compare/image_compare.cpp
  report/png_io.cpp
  report/run_report.cpp
  report/text_report.cpp
  report/json_report.cpp
  report/image_report.cpp
  report/outcome_text.cpp
  report/html_report.cpp
  report/junit_report.cpp
  report/gradescope_report.cpp
  run/shader_under_test.cpp
  run/case_runner.cpp
  run/reference_images.cpp
  run/suite_runner.cpp
  grade/submission.cpp
  grade/grade_result.cpp
  grade/grade_runner.cpp
  grade/autograder_script.cpp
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
)
target_compile_definitions(glint_core PUBLIC GLM_FORCE_CTOR_INIT)

add_executable(glint
  cli/main.cpp
  cli/paths.cpp
  cli/version.cpp
  cli/common_options.cpp
  cli/check_job.cpp
  cli/check_verb.cpp
  cli/check_batch.cpp
  cli/batch_verb.cpp
  cli/export_verb.cpp
  cli/run_verb.cpp
  cli/bless_verb.cpp
  cli/stability_verb.cpp
  cli/grade_verb.cpp
  cli/grade_in_workers.cpp
  cli/sweep_verb.cpp
  cli/autograder_verb.cpp
)
string(REPLACE ";" " " glint_runtime_packages "${GLINT_RUNTIME_PACKAGES}")
target_compile_definitions(glint PRIVATE
  GLINT_DATA_DIR="${GLINT_DATA_DIR}"
  GLINT_VERSION="${PROJECT_VERSION}"
  GLINT_BUILD_EGL_VERSION="${EGL_VERSION}"
  GLINT_BUILD_MESA_VERSION="${GLINT_BUILD_MESA_VERSION}"
  GLINT_RUNTIME_PACKAGES="${glint_runtime_packages}")
target_link_libraries(glint PRIVATE glint_core CLI11::CLI11)
