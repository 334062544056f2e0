#pragma once
// The self-contained page Chromium renders: every case's mesh, shader pair,
// attribute bindings and uniform values (those glint uploads, from
// evaluate_uniforms) as inline JSON, and a script that draws each case under
// ShaderLabWeb's Model pass state (RGBA8 + depth24 target, depth LESS, no
// culling, SRC_ALPHA / ONE_MINUS_SRC_ALPHA blending, clear (0,0,0,1), no
// antialiasing), reads the pixels back with readPixels and writes them, base64,
// into the DOM for --dump-dom. Nothing is fetched: the Content-Security-Policy
// allows only the inline script.
#include <memory>
#include <string>
#include <vector>

#include "mesh/mesh.hpp"
#include "scene/binding.hpp"
#include "shader/shader_source.hpp"
#include "util/image.hpp"

namespace glint {

struct BrowserCase {
    std::string name;
    int width = 0, height = 0;
    std::shared_ptr<const Mesh> mesh;
    std::vector<AttributeBinding> attributes;
    std::vector<UniformValue> uniforms;
};

// One shader pair for every case (a check has one).
std::string browser_page(const ShaderPair& shaders, const std::vector<BrowserCase>& cases);

struct BrowserResult {
    bool ok = false;
    std::string error;        // the browser's compile/link log or exception when not ok
    Rgba8Image model_pass;    // bottom-up, as readPixels returns it
};

struct BrowserRun {
    std::string renderer;     // WEBGL_debug_renderer_info's unmasked renderer
    std::string page_error;   // no WebGL 2 context, or the script did not finish
    std::vector<BrowserResult> cases;  // parallel to the page's cases
};

// Reads the results back out of Chromium's --dump-dom output.
BrowserRun parse_browser_dom(const std::string& dom, size_t case_count);

}  // namespace glint
