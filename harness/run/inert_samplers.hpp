#pragma once
// A sampler no --bind gives a texture makes a shader "cannot check": its image
// depends on data glint does not have. Unless it cannot change the image (it
// is sampled and multiplied by 0, or its result is unused but the sampler
// stays active): then the check should run. Whether it can is measured, not
// guessed: every case the shader takes is drawn with each unbound sampler
// white, black and a third colour; when all three images are the same bit for
// bit in every case, the samplers are bound to an inert 1x1 white texture
// and a warning says so.
#include <vector>

#include "case/case_file.hpp"
#include "gl/gl_renderer.hpp"
#include "run/case_runner.hpp"
#include "run/shader_under_test.hpp"

namespace glint {

// True when it bound them (the binding has no unbound sampler left); false
// (nothing changed) when one changes some case's image, or nothing could be drawn.
bool bind_inert_samplers(ShaderUnderTest& shader, const std::vector<const CaseFile*>& cases, GlRenderer& renderer,
                         const RunOptions& options);

}  // namespace glint
