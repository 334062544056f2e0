#pragma once
// The self-contained page Chromium loads: every case's mesh (binary, base64),
// shader pair, attribute bindings and uniform values (those glint uploads, from
// evaluate_uniforms) as inline JSON, and a script that compiles the pair and
// uploads each mesh once, then draws the case glint asks for (window.glintPage
// .draw(n), over the DevTools protocol) under ShaderLabWeb's Model pass state
// (RGBA8 + depth24 target, depth LESS, no culling, SRC_ALPHA /
// ONE_MINUS_SRC_ALPHA blending, clear (0,0,0,1), no antialiasing) and returns
// its readPixels, base64. Opened by a person, it shows every case. Nothing is
// fetched: the Content-Security-Policy allows only the inline script.
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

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

// The URL fragment glint loads the page with: the page then waits to be asked.
constexpr const char* kDrivenPageFragment = "#glint";

struct BrowserResult {
    bool ok = false;
    std::string error;      // the browser's compile/link log or exception when not ok
    Rgba8Image model_pass;  // bottom-up, as readPixels returns it
};

// One case's answer from window.glintPage.draw(n): {ok, pixels (base64 RGBA)}
// or {ok: false, error}; the pixels must fill `width` x `height`.
BrowserResult browser_result(const nlohmann::json& value, int width, int height);

}  // namespace glint
