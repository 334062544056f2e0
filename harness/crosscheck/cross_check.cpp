#include "crosscheck/cross_check.hpp"

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <ostream>
#include <thread>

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

// One browser per glint process, started early (start_cross_check_browser)
// and reused by every cross-check the process runs; a browser that ended (a
// timeout kills it) is replaced by the next one that needs it.
std::unique_ptr<ChromiumBrowser>& shared_browser() {
    static std::unique_ptr<ChromiumBrowser> browser;
    return browser;
}

ChromiumBrowser& running_browser(const fs::path& chromium) {
    auto& b = shared_browser();
    if (b && !b->alive()) b.reset();
    if (!b) b = std::make_unique<ChromiumBrowser>(chromium);
    return *b;
}

// Waits until the navigated page's script has run (compiled the pair,
// uploaded the meshes); an answer from the page that was there before is
// asked again.
constexpr const char* kPageReady = R"js(new Promise(function (resolve) {
  function done() {
    resolve(window.glintPage ? {renderer: glintPage.renderer, error: glintPage.error, ms: glintPage.ms}
                             : {error: "the page's script did not run"});
  }
  if (location.hash === '#glint' && document.readyState === 'complete') done();
  else addEventListener('load', done);
}))js";

constexpr auto kPageAskedAgain = std::chrono::milliseconds(20);
constexpr double kMsPerS = 1000.0;

// A page script's value, or why there is none.
nlohmann::json evaluated(const DevToolsReply& r, std::string& error) {
    if (!r.ok) {
        error = r.error;
        return nullptr;
    }
    if (r.result.contains("exceptionDetails")) {
        const auto& e = r.result["exceptionDetails"];
        error = e.contains("exception")
                    ? e["exception"].value("description", e.value("text", std::string("an exception")))
                    : e.value("text", std::string("an exception"));
        return nullptr;
    }
    return r.result.contains("result") ? r.result["result"].value("value", nlohmann::json()) : nlohmann::json();
}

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
    return kBrowserLaunchAllowance_s + timeout_s * double(cases + 1);
}

void start_cross_check_browser() {
    const auto chromium = find_chromium();
    if (!chromium) return;  // the cross-check says so when it runs
    try {
        running_browser(*chromium);
    } catch (const std::exception&) {
        // The cross-check tries again, and reports what fails then.
    }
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

    s.page = browser_page(in.shaders, page_cases);
    s.time_limit_s = browser_time_limit_s(in.timeout_s, planned.size());
    const auto t0 = std::chrono::steady_clock::now();
    auto spent = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(); };
    std::vector<BrowserResult> results;
    try {
        ChromiumBrowser& browser = running_browser(*chromium);
        const bool up = browser.connect(kBrowserLaunchAllowance_s);
        s.chromium_user = browser.user();
        s.no_sandbox = browser.no_sandbox();
        s.launch_s = browser.launch_s();
        s.launch_wait_s = spent();
        if (!up) {
            s.not_run = browser.error();
            s.browser_s = spent();
            return s;
        }
        // A name of its own: navigating to the URL already shown would only move to its fragment, and
        // the page before (another submission's pair) would answer.
        static unsigned pages = 0;
        const fs::path page_file = browser.put_file(fmt::format("cross-check-{}.html", ++pages), s.page);
        // The page's load (parsing, the compile, the meshes' upload) gets one --timeout, each case another.
        const double load_until = spent() + in.timeout_s;
        std::string error;
        nlohmann::json ready;
        const DevToolsReply nav =
            browser.page_call("Page.navigate", {{"url", "file://" + page_file.string() + kDrivenPageFragment}},
                              in.timeout_s);
        if (!nav.ok || nav.result.contains("errorText")) {
            error = nav.ok ? nav.result.value("errorText", std::string()) : nav.error;
        } else {
            while (browser.connected()) {
                error.clear();
                ready = evaluated(
                    browser.page_call("Runtime.evaluate",
                                      {{"expression", kPageReady}, {"awaitPromise", true}, {"returnByValue", true}},
                                      std::max(0.0, load_until - spent())),
                    error);
                if (error.empty() || spent() >= load_until) break;  // else the page before ours was asked
                std::this_thread::sleep_for(kPageAskedAgain);
            }
        }
        if (error.empty() && ready.is_object()) {
            s.renderer = ready.value("renderer", std::string());
            const auto ms = ready.value("ms", nlohmann::json::object());
            auto part = [&](const char* key) { return ms.value(key, 0.0) / kMsPerS; };
            s.load_parts = fmt::format("{:.1f} s to the script, {:.1f} s for the WebGL context, {:.1f} s to compile "
                                       "and link, {:.1f} s for the meshes",
                                       part("before_script"), part("context"), part("program"), part("meshes"));
            error = ready.value("error", std::string());
            if (!error.empty()) error = "Chromium's page: " + error;
        } else if (error.empty()) {
            error = "the page did not load";
        }
        if (!error.empty()) {
            s.not_run = browser.connected() ? error
                                            : fmt::format("Chromium did not load the page (compile the shaders, "
                                                          "upload the meshes) within --timeout {:g} s: a shader "
                                                          "SwiftShader cannot compile in time? ({})",
                                                          in.timeout_s, error);
            s.browser_s = spent();
            return s;
        }
        s.load_s = spent() - s.launch_wait_s;
        for (size_t i = 0; i < planned.size(); ++i) {
            const DevToolsReply r =
                browser.page_call("Runtime.evaluate",
                                  {{"expression", fmt::format("glintPage.draw({})", i)}, {"returnByValue", true}},
                                  in.timeout_s);
            if (r.timed_out || !browser.connected()) {
                s.not_run =
                    r.timed_out
                        ? fmt::format("Chromium did not draw {} within --timeout {:g} s: a shader that runs "
                                      "forever on SwiftShader?",
                                      planned[i].in->file->name, in.timeout_s)
                        : fmt::format("Chromium ended while drawing {}: {}", planned[i].in->file->name, r.error);
                s.browser_s = spent();
                return s;
            }
            const nlohmann::json value = evaluated(r, error);
            results.push_back(error.empty() ? browser_result(value, page_cases[i].width, page_cases[i].height)
                                            : BrowserResult{false, error, {}});
            error.clear();
        }
    } catch (const std::exception& e) {
        s.not_run = std::string("Chromium: ") + e.what();
        return s;
    }
    s.browser_s = spent();
    s.ran = true;
    std::string program_error;
    for (size_t i = 0; i < planned.size(); ++i) {
        const Planned& p = planned[i];
        const std::string& name = p.in->file->name;
        const BrowserResult& r = results[i];
        const Rgba8Image& llvmpipe = p.in->llvmpipe;
        const int w = llvmpipe.width, h = llvmpipe.height;
        if (!r.ok || r.model_pass.pixels.size() != size_t(w) * size_t(h)) {
            const std::string why = r.ok ? fmt::format("{}x{} pixels read back, expected {}x{}", r.model_pass.width,
                                                       r.model_pass.height, w, h)
                                    : r.error.empty() ? "no result from the page"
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
        const Rgba8Image& model_pass = r.model_pass;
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
        a.browser = short_renderer(s.renderer);
        a.sandboxed = s.no_sandbox.empty();
        a.chromium_user = s.chromium_user;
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
    // Where the time went: the launch (once per process, mostly beside the
    // check), the page's load (the compile, the meshes), the draws.
    out << fmt::format("cross-check against Chromium's WebGL 2 ({}), {:.1f} s: {:.1f} s waiting for the browser's "
                       "launch ({:.1f} s from its start, once per process), {:.1f} s loading the page ({}), {:.1f} s "
                       "for {} draws:\n",
                       s.renderer, s.browser_s, s.launch_wait_s, s.launch_s, s.load_s, s.load_parts,
                       s.browser_s - s.launch_wait_s - s.load_s, s.cases.size());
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
