#include "diagnose/sanitizer_verdict.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>

#include <fmt/format.h>

namespace glint {
namespace {

// What the canvas shows of a raw value, 0..255 per channel (NaN as 0, as the RGBA8 target stores it).
double shown(float v) {
    if (std::isnan(v)) return 0.0;
    return std::round(std::clamp(double(v), 0.0, 1.0) * 255.0);
}

bool decides(const glm::vec4& a, const glm::vec4& b, double tolerance_lsb) {
    for (int c = 0; c < 3; ++c)
        if (std::abs(shown(a[c]) - shown(b[c])) > 2.0 * tolerance_lsb) return true;
    return false;
}

}  // namespace

std::vector<SanitizerFinding> sanitizer_findings(const InstrumentedPair& instrumented, const SanitizerRenders& r,
                                                 const Image<PixelStatus>& status, double tolerance_lsb) {
    std::vector<SanitizerFinding> out;
    const size_t n = r.fragment_flags.size();
    const bool resolved = r.resolved_zero.size() == n && r.resolved_one.size() == n;
    const bool judged_known = status.size() == n;
    for (const SanitizerSite& site : instrumented.sites) {
        SanitizerFinding f;
        f.operation = sanitizer_op_name(site.op);
        f.file = instrumented.pair[site.stage].name;
        f.line = site.line;
        const uint32_t bit = 1u << unsigned(site.bit);
        const auto& flags = site.stage == Stage::vertex ? r.vertex_flags : r.fragment_flags;
        for (size_t p = 0; p < n && p < flags.size(); ++p) {
            if (!(flags.pixels[p] & bit)) continue;
            ++f.pixels;
            if (resolved && judged_known && status.pixels[p] == PixelStatus::judged &&
                decides(r.resolved_zero.pixels[p], r.resolved_one.pixels[p], tolerance_lsb))
                ++f.decided;
        }
        if (f.pixels) out.push_back(f);
    }
    return out;
}

std::string sanitizer_advice(const std::string& operation) {
    // Not dot(r, v): the same words serve Phong's and Blinn-Phong's dot product.
    if (operation == "pow") return "clamp the dot product before pow, as the handout hints: pow(max(dot(...), 0.0), ...)";
    if (operation == "normalize") return "make sure the vector cannot be zero before normalize";
    if (operation == "inversesqrt") return "keep inversesqrt's argument above 0";
    if (operation == "sqrt") return "keep sqrt's argument at or above 0";
    if (operation == "log") return "keep log's argument above 0";
    if (operation == "division") return "guard the divisor so that it cannot be 0, e.g. max(d, 1e-4)";
    return "find where the NaN or Inf comes from";
}

std::string sanitizer_verdict_text(const SanitizerFinding& f) {
    SanitizerOp op = SanitizerOp::nan_or_inf_output;
    for (SanitizerOp o : {SanitizerOp::pow_undefined, SanitizerOp::normalize_zero, SanitizerOp::inversesqrt_domain,
                          SanitizerOp::sqrt_negative, SanitizerOp::log_domain, SanitizerOp::division_by_zero})
        if (sanitizer_op_name(o) == f.operation) op = o;
    // The file's name, as the fix line gives it: the student knows where it lies.
    const std::string file = std::filesystem::path(f.file).filename().string();
    const std::string where = f.line > 0 ? fmt::format("{}:{}", file, f.line) : file;
    return fmt::format("{} ({}) decides {} px: undefined in GLSL, so a browser or GPU may show them otherwise — {}",
                       sanitizer_op_words(op), where, f.decided, sanitizer_advice(f.operation));
}

}  // namespace glint
