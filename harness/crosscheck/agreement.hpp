#pragma once
// How far two implementations' images of the same shader agree: llvmpipe's
// (what glint judges) and Chromium's WebGL 2 on SwiftShader (what a student's
// browser may show), both as ShaderLabWeb's canvas shows them, classified by
// the CPU rasteriser's coverage. Edge pixels (partial coverage) may differ
// between any two rasterisers; fully covered and background pixels may not,
// beyond what two correct fp32 evaluations allow.
#include <cstddef>
#include <string>

#include "reference/rasteriser.hpp"
#include "util/image.hpp"

namespace glint {

struct BrowserAgreement {
    std::string browser;            // the renderer Chromium reported, e.g. "ANGLE (Google, Vulkan ... SwiftShader ...)"
    bool sandboxed = false;         // Chromium ran with its own sandbox (else --no-sandbox; the run says why)
    std::string chromium_user;      // whom Chromium ran as, e.g. "nobody (uid 65534)"
    double threshold_lsb = 2.0;     // a pixel differs beyond this (max channel difference)
    int max_full_lsb = 0;           // largest difference on fully covered pixels
    int max_edge_lsb = 0;           // largest difference on partial (edge) pixels
    size_t full = 0, edge = 0, background = 0;   // pixels of each coverage class
    size_t full_differ = 0;         // fully covered pixels beyond the threshold
    size_t background_differ = 0;   // uncovered pixels beyond the threshold
    size_t edge_differ = 0;         // edge pixels beyond the threshold
    size_t off_edge_differ() const { return full_differ + background_differ; }
    bool implementation_dependent() const { return off_edge_differ() > 0; }
};

// Both images bottom-up, the same size as `coverage`. `threshold_lsb`: two
// correct implementations may each be `tolerance` from the exact value, so the
// check uses twice the case's tolerance.
BrowserAgreement measure_agreement(const Rgba8Image& llvmpipe, const Rgba8Image& browser,
                                   const Image<Coverage>& coverage, double threshold_lsb);

// Where they differ: grey context, edge pixels blue, differences beyond the
// threshold from red (just over) to yellow (64 LSB and more).
Rgba8Image agreement_map(const Rgba8Image& llvmpipe, const Rgba8Image& browser, const Image<Coverage>& coverage,
                         double threshold_lsb);

// "implementation-dependent: ..." for the case's warnings.
std::string agreement_warning(const BrowserAgreement& a);

}  // namespace glint
