#pragma once
// The executor: one case through both paths (GL render and CPU reference),
// then the comparison.
#include <filesystem>

#include "case/case_file.hpp"
#include "gl/gl_renderer.hpp"
#include "run/case_outcome.hpp"
#include "run/shader_under_test.hpp"

namespace glint {

struct RunOptions {
    std::filesystem::path mesh_dir;         // where OBJ meshes are found
    std::filesystem::path references_dir;   // when set, also check the reference against its stored image
    std::filesystem::path image_dir;        // when set, each case's PNGs are written there as it finishes
    bool diagnose = true;                   // evaluate the mistake catalogue on failing cases
    bool estimate_spread = false;           // the fp32 spread at every pixel, even where the plain tolerance suffices
    int repeat = 1;                         // renders per case; the reported GL time is their median
    int progress_fd = -1;                   // isolated child: JSON lines about each shader and case, as they finish
};

CaseOutcome run_case(const ShaderUnderTest& shader, const CaseFile& c, GlRenderer& renderer, const RunOptions& options);

// The scene with its mesh built: the single place a CaseFile becomes a Scene.
Scene build_scene(const CaseFile& c, const std::filesystem::path& mesh_dir);

}  // namespace glint
