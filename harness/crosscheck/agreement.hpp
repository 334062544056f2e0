#pragma once
// How far two implementations' images of the same shader agree: llvmpipe's
// (what glint judges) and Chromium's WebGL 2 on SwiftShader (what a student's
// browser may show), both as ShaderLabWeb's canvas shows them, classified by
// the CPU rasteriser's coverage. A pixel beyond the threshold counts against
// the shader ("implementation-dependent") only where no difference two correct
// implementations may both make explains it:
// * edge: partial coverage — GL lets two rasterisers give a pixel on a
//   triangle's border to different primitives; next to an edge: beside a
//   silhouette (a partial pixel that may show the background or a surface at
//   another depth), where the depth test and the edge's sub-pixel position
//   decide which surface a pixel shows;
// * shift: the value lies within the other image's 3x3 neighbourhood (per
//   channel, both ways) — the same picture sampled a sub-pixel apart, as
//   interpolation that a correct implementation may do in another order gives
//   at a sharp gradient (a terminator, a highlight's rim, a sliver triangle);
// * undefined: the case's own reference meets an operation GLSL leaves
//   undefined there (pow(0, 0) at shininess 0): the case's matter, not the
//   student's, which glint's verdict already excludes.
#include <cstddef>
#include <cstdint>
#include <string>

#include "reference/rasteriser.hpp"
#include "util/image.hpp"

namespace glint {

struct BrowserAgreement {
    std::string browser;         // the renderer Chromium reported, e.g. "ANGLE (Google, Vulkan ... SwiftShader ...)"
    bool sandboxed = false;      // Chromium ran with its own sandbox (else --no-sandbox; the run says why)
    std::string chromium_user;   // whom Chromium ran as, e.g. "nobody (uid 65534)"
    double threshold_lsb = 2.0;  // a pixel differs beyond this (max channel difference)
    int max_full_lsb = 0;        // largest difference on fully covered pixels
    int max_edge_lsb = 0;        // largest difference on partial (edge) pixels
    int max_flagged_lsb = 0;     // largest difference on the pixels that count against the shader
    size_t full = 0, edge = 0, background = 0;  // pixels of each coverage class
    size_t full_differ = 0;                     // fully covered pixels beyond the threshold that nothing below explains
    size_t background_differ = 0;               // uncovered pixels beyond the threshold that nothing below explains
    size_t edge_differ = 0;                     // partial (edge) pixels beyond the threshold
    size_t near_edge_differ = 0;                // full or background pixels beyond it, next to an edge pixel
    size_t shift_differ = 0;                    // beyond it, but within the other image's 3x3 neighbourhood
    size_t undefined_differ = 0;                // beyond it where the case's reference itself is undefined
    size_t off_edge_differ() const { return full_differ + background_differ; }
    bool implementation_dependent() const { return off_edge_differ() > 0; }
};

// Both images bottom-up, the same size as `coverage`. `threshold_lsb`: two
// correct implementations may each be `tolerance` from the exact value, so the
// check uses twice the case's tolerance. Per pixel, nonzero where:
// `silhouette`, a partial pixel lies on a silhouette (null: every partial pixel
// counts as one); `undefined`, the case's reference meets an undefined operation.
struct AgreementMasks {
    const Image<uint8_t>* silhouette = nullptr;
    const Image<uint8_t>* undefined = nullptr;
};
BrowserAgreement measure_agreement(const Rgba8Image& llvmpipe, const Rgba8Image& browser,
                                   const Image<Coverage>& coverage, double threshold_lsb, AgreementMasks masks = {});

// Where they differ: grey context, edge pixels blue, differences that two
// correct implementations may make cyan, the rest from red (just over the
// threshold) to yellow (64 LSB and more).
Rgba8Image agreement_map(const Rgba8Image& llvmpipe, const Rgba8Image& browser, const Image<Coverage>& coverage,
                         double threshold_lsb, AgreementMasks masks = {});

// "implementation-dependent: ..." for the case's warnings.
std::string agreement_warning(const BrowserAgreement& a);

}  // namespace glint
