#include "crosscheck/cross_check.hpp"

#include <algorithm>
#include <cstdlib>
#include <ostream>

#include <fmt/format.h>

#include "case/case_scene.hpp"
#include "compare/shown_image.hpp"
#include "crosscheck/browser_page.hpp"
#include "crosscheck/chromium.hpp"
#include "reference/reference_renderer.hpp"
#include "util/atomic_file.hpp"
#include "util/error.hpp"

namespace glint {

namespace fs = std::filesystem;

namespace {

// The browser's scratch directory (its profile, the page, the DOM), removed after.
struct Scratch {
    fs::path path;
    Scratch() {
        std::string t = (fs::temp_directory_path() / "glint-crosscheck-XXXXXX").string();
        if (!::mkdtemp(t.data())) throw std::runtime_error("cannot create a temporary directory " + t);
        path = t;
    }
    ~Scratch() {
        std::error_code ec;
        fs::remove_all(path, ec);
    }
};

std::string short_renderer(const std::string& r) {
    return r.find("SwiftShader") != std::string::npos ? "ANGLE on SwiftShader" : r;
}

struct Planned {
    const CrossCheckCase* in;
    Scene scene;
    std::shared_ptr<const RasterResult> raster;
};

// Per pixel, nonzero where the case's own reference meets an operation GLSL
// leaves undefined at one of the pixel's candidates (pow(0, 0) at shininess
// 0): every correct shader meets it there, so a difference there is the case's,
// not the student's. Shaded only for a case that differs otherwise.
// Per pixel, nonzero where a partial pixel lies on a silhouette: the sample may
// stay background, or its candidates lie on surfaces at different depths (a
// sphere's front and back faces at its rim, a lid over a body) rather than on
// two neighbouring triangles of one surface, whose shading is continuous there.
constexpr double kSurfaceDepthGap = 1e-3;  // window z: further apart than one surface's slope across a pixel
Image<uint8_t> silhouettes(const RasterResult& r) {
    Image<uint8_t> out(r.width, r.height);
    for (size_t px = 0; px + 1 < r.first.size() && px < out.pixels.size(); ++px) {
        if (r.coverage.pixels[px] != Coverage::partial) continue;
        double lo = 1.0, hi = 0.0;
        for (uint32_t c = r.first[px]; c < r.first[px + 1]; ++c) {
            lo = std::min(lo, r.candidates[c].depth);
            hi = std::max(hi, r.candidates[c].depth);
        }
        out.pixels[px] = r.background_possible[px] || hi - lo > kSurfaceDepthGap;
    }
    return out;
}

Image<uint8_t> reference_undefined(const Planned& p) {
    const ReferenceImage ref = shade_reference(p.scene, p.raster, Formulation{});
    const RasterResult& r = *p.raster;
    Image<uint8_t> out(r.width, r.height);
    for (size_t px = 0; px + 1 < r.first.size() && px < out.pixels.size(); ++px)
        for (uint32_t c = r.first[px]; c < r.first[px + 1]; ++c)
            if (c < ref.candidate_undefined.size() && ref.candidate_undefined[c]) out.pixels[px] = 1;
    return out;
}

}  // namespace

double browser_time_limit_s(double timeout_s, size_t cases) {
    return kBrowserLaunchAllowance_s + timeout_s * double(std::max<size_t>(cases, 1));
}

size_t CrossCheckSummary::compared() const {
    size_t n = 0;
    for (const auto& c : cases) n += c.agreement.has_value();
    return n;
}

size_t CrossCheckSummary::flagged() const {
    size_t n = 0;
    for (const auto& c : cases) n += c.agreement && c.agreement->implementation_dependent();
    return n;
}

CrossCheckSummary cross_check_browser(const CrossCheckInput& in) {
    CrossCheckSummary s;
    const auto chromium = find_chromium();
    if (!chromium) {
        s.not_run = std::getenv("GLINT_CHROMIUM")
                        ? "$GLINT_CHROMIUM is not an executable"
                        : "no Chromium on PATH (Debian: apt-get install chromium; or set $GLINT_CHROMIUM)";
        return s;
    }
    if (!in.validation) {
        s.not_run = in.validation_failure.empty() ? "no glslang validation of the shaders" : in.validation_failure;
        return s;
    }
    const ValidationResult& v = *in.validation;
    if (!v.ok) {
        s.not_run = "glslang rejects the shaders";
        return s;
    }
    if (!v.version.es) {
        s.not_run = fmt::format("WebGL 2 takes GLSL ES shaders only (#version 300 es or 100); these are #version {}",
                                v.version.str());
        return s;
    }
    const Binding binding = resolve_binding(v.reflection, in.binds);

    std::vector<Planned> planned;
    std::vector<BrowserCase> page_cases;
    for (const CrossCheckCase& c : in.cases) {
        if (!c.file || c.llvmpipe.pixels.empty()) continue;
        try {
            const Scene scene = build_scene(*c.file, in.mesh_dir);
            BrowserCase bc{c.file->name, scene.width,        scene.height,
                           scene.mesh,   binding.attributes, evaluate_uniforms(binding, scene)};
            auto raster = rasterise_scene(scene, c.file->tolerance.coverage_margin);
            planned.push_back({&c, scene, std::move(raster)});
            page_cases.push_back(std::move(bc));
        } catch (const std::exception& e) {
            s.notes.push_back(fmt::format("{}: not cross-checked: {}", c.file->name, e.what()));
        }
    }
    if (planned.empty()) {
        s.not_run = "no case rendered on llvmpipe";
        return s;
    }

    Scratch scratch;
    s.page = browser_page(in.shaders, page_cases);
    const fs::path page_file = scratch.path / "cross-check.html";
    write_file_atomically(page_file, s.page);
    s.time_limit_s = browser_time_limit_s(in.timeout_s, planned.size());
    const ChromiumRun run = dump_dom(*chromium, page_file, scratch.path, s.time_limit_s);
    s.browser_s = run.wall_s;
    s.chromium_user = run.user;
    s.no_sandbox = run.no_sandbox;
    if (!run.ok) {
        s.not_run = run.error;
        if (run.timed_out) {
            // The why goes on the first line, before the tail of Chromium's log.
            const size_t nl = std::min(s.not_run.find('\n'), s.not_run.size());
            s.not_run.insert(nl, fmt::format(" (the launch allowance, {:g} s, plus --timeout {:g} s for each of its {} "
                                             "cases): a shader that runs forever on SwiftShader?",
                                             kBrowserLaunchAllowance_s, in.timeout_s, planned.size()));
        }
        return s;
    }
    const BrowserRun br = parse_browser_dom(run.dom, planned.size());
    s.renderer = br.renderer;
    if (!br.page_error.empty()) {
        s.not_run = "Chromium's page: " + br.page_error;
        return s;
    }
    s.ran = true;
    std::string program_error;
    for (size_t i = 0; i < planned.size(); ++i) {
        const Planned& p = planned[i];
        const std::string& name = p.in->file->name;
        const BrowserResult& r = br.cases[i];
        const Rgba8Image& llvmpipe = p.in->llvmpipe;
        const int w = llvmpipe.width, h = llvmpipe.height;
        if (!r.ok || r.model_pass.pixels.size() != size_t(w) * size_t(h)) {
            const std::string why =
                r.ok              ? fmt::format("{} pixels read back, expected {}x{}", r.model_pass.pixels.size(), w, h)
                : r.error.empty() ? "no result in the page"
                                  : r.error;
            if (why.starts_with("vertex shader:") || why.starts_with("fragment shader:") || why.starts_with("link:")) {
                program_error = why;  // the same for every case: said once, on the shaders
            } else {
                s.cases.push_back(
                    {name, std::nullopt, "cross-check: Chromium's WebGL 2 could not draw this case: " + why, {}, {}});
                s.notes.push_back(fmt::format("{}: {}", name, why));
            }
            continue;
        }
        Rgba8Image model_pass = r.model_pass;
        model_pass.width = w;
        model_pass.height = h;
        CaseAgreement out{name, std::nullopt, "", {}, {}};
        const Rgba8Image browser = shown_image(model_pass);
        // Two correct fp32 implementations may each be a tolerance from the exact value.
        const double threshold = 2.0 * p.in->file->tolerance.lsb;
        const Image<Coverage>& coverage = p.raster->coverage;
        const Image<uint8_t> silhouette = silhouettes(*p.raster);
        AgreementMasks masks{&silhouette, nullptr};
        BrowserAgreement a = measure_agreement(llvmpipe, browser, coverage, threshold, masks);
        std::optional<Image<uint8_t>> undefined;
        if (a.implementation_dependent()) {
            undefined = reference_undefined(p);
            masks.undefined = &*undefined;
            a = measure_agreement(llvmpipe, browser, coverage, threshold, masks);
        }
        a.browser = short_renderer(br.renderer);
        a.sandboxed = run.no_sandbox.empty();
        a.chromium_user = run.user;
        if (a.implementation_dependent()) {
            out.warning = agreement_warning(a);
            if (in.keep_images) {
                out.browser = browser;
                out.difference = agreement_map(llvmpipe, browser, coverage, threshold, masks);
            }
        }
        out.agreement = a;
        s.cases.push_back(std::move(out));
    }
    if (!program_error.empty()) {
        s.shader_warning = "cross-check: Chromium's WebGL 2 rejects the shaders that llvmpipe accepted (a browser, "
                           "ShaderLabWeb too, may not run them): " +
                           program_error;
        s.notes.push_back(s.shader_warning);
    }
    return s;
}

namespace {

void write_sandbox_line(std::ostream& out, const CrossCheckSummary& s) {
    if (s.chromium_user.empty()) return;
    if (s.no_sandbox.empty()) out << fmt::format("  Chromium ran as {}, in its sandbox\n", s.chromium_user);
    else
        out << fmt::format("  Chromium ran as {} WITHOUT its sandbox (--no-sandbox): {}\n", s.chromium_user,
                           s.no_sandbox);
}

}  // namespace

void write_cross_check_text(std::ostream& out, const CrossCheckSummary& s) {
    if (!s.ran) {
        out << "cross-check browser: not run: " << s.not_run << "\n";
        write_sandbox_line(out, s);
        for (const auto& n : s.notes) out << "  " << n << "\n";
        return;
    }
    out << fmt::format("cross-check against Chromium's WebGL 2 ({}), one launch, {:.1f} s:\n", s.renderer, s.browser_s);
    write_sandbox_line(out, s);
    out << fmt::format("  {:<40} {:>8} {:>9} {:>10} {:>8} {:>9} {:>10} {:>10} {:>6} {:>6}\n", "case", "full px",
                       "max LSB", "off-edge", "edge px", "edge LSB", "edge diff", "near edge", "shift", "undef");
    const BrowserAgreement* first = nullptr;
    for (const auto& c : s.cases) {
        if (!c.agreement) continue;
        const BrowserAgreement& a = *c.agreement;
        if (!first) first = &a;
        out << fmt::format("  {:<40} {:>8} {:>9} {:>10} {:>8} {:>9} {:>10} {:>10} {:>6} {:>6}{}\n", c.name, a.full,
                           a.max_full_lsb, a.off_edge_differ(), a.edge, a.max_edge_lsb, a.edge_differ,
                           a.near_edge_differ, a.shift_differ, a.undefined_differ,
                           a.implementation_dependent() ? "  implementation-dependent" : "");
    }
    if (first)
        out << fmt::format(
            "  (pixels differing by more than {:g} LSB, twice the tolerance: off-edge, which count against "
            "the shader; on edges, next to them, within a sub-pixel shift, or where the case's "
            "reference is undefined, which two correct implementations may both show)\n",
            first->threshold_lsb);
    for (const auto& n : s.notes) out << "  " << n << "\n";
    out << fmt::format(
        "cross-check: {} of {} cases implementation-dependent (a warning; the verdicts are llvmpipe's)\n", s.flagged(),
        s.compared());
}

}  // namespace glint
