#include "crosscheck/browser_page.hpp"

#include <array>
#include <bit>
#include <stdexcept>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "util/base64.hpp"

namespace glint {

namespace {

using nlohmann::json;

// Each value as the float32 glint's GL path uploads (static_cast<float>),
// little-endian in base64: the page's Float32Array gets exactly those floats,
// at a quarter of the size of printed numbers and without parsing them.
template <typename Vec, int N>
std::string floats(const std::vector<Vec>& data) {
    static_assert(std::endian::native == std::endian::little, "typed arrays are read little-endian");
    std::vector<float> out;
    out.reserve(data.size() * N);
    for (const auto& v : data)
        for (int i = 0; i < N; ++i) out.push_back(static_cast<float>(v[i]));
    return encode_base64(reinterpret_cast<const uint8_t*>(out.data()), out.size() * sizeof(float));
}

std::string indices(const std::vector<uint32_t>& data) {
    return encode_base64(reinterpret_cast<const uint8_t*>(data.data()), data.size() * sizeof(uint32_t));
}

bool is_float_type(GlslType t) {
    return t == GlslType::float_ || t == GlslType::vec2 || t == GlslType::vec3 || t == GlslType::vec4 ||
           t == GlslType::mat2 || t == GlslType::mat3 || t == GlslType::mat4;
}

json uniform_json(const UniformValue& u) {
    json data = json::array();
    for (double d : u.value.data) {
        if (is_float_type(u.value.type)) data.push_back(double(static_cast<float>(d)));
        else data.push_back(static_cast<long long>(d));  // as the GL path's GLint / GLuint conversion
    }
    return {{"name", u.name}, {"type", std::string(glsl_type_name(u.value.type))}, {"data", data}};
}

bool same_mesh(const Mesh& a, const Mesh& b) {
    return a.positions == b.positions && a.normals == b.normals && a.uvs == b.uvs && a.indices == b.indices;
}

// The draw, as glint's GlRenderer::draw does it for the RGBA8 Model pass.
const char* kScript = R"js(
(function () {
  'use strict';
  var start = performance.now();  // from the navigation's start
  var data = JSON.parse(document.getElementById('glint-data').textContent);
  var page = {renderer: '', error: '', draw: null, ms: {before_script: start}};
  window.glintPage = page;
  function base64(bytes) {
    var s = '', chunk = 0x8000;
    for (var i = 0; i < bytes.length; i += chunk)
      s += String.fromCharCode.apply(null, bytes.subarray(i, i + chunk));
    return btoa(s);
  }
  function bytes(text) {  // base64 of little-endian binary, as glint writes its meshes
    var s = atob(text), b = new Uint8Array(s.length);
    for (var i = 0; i < s.length; ++i) b[i] = s.charCodeAt(i);
    return b.buffer;
  }
  var canvas = document.getElementById('glint-canvas');
  var gl = canvas.getContext('webgl2', {antialias: false, depth: true, alpha: true, premultipliedAlpha: false,
                                        preserveDrawingBuffer: false, powerPreference: 'default'});
  if (!gl) { page.error = 'no WebGL 2 context'; return; }
  var dbg = gl.getExtension('WEBGL_debug_renderer_info');
  page.renderer = String(gl.getParameter(dbg ? dbg.UNMASKED_RENDERER_WEBGL : gl.RENDERER));
  page.ms.context = performance.now() - start;

  function compile(type, source) {
    var s = gl.createShader(type);
    gl.shaderSource(s, source);
    gl.compileShader(s);
    if (!gl.getShaderParameter(s, gl.COMPILE_STATUS))
      throw new Error((type === gl.VERTEX_SHADER ? 'vertex' : 'fragment') + ' shader: ' + gl.getShaderInfoLog(s));
    return s;
  }
  var program = null, programError = '';
  try {
    program = gl.createProgram();
    gl.attachShader(program, compile(gl.VERTEX_SHADER, data.vertex));
    gl.attachShader(program, compile(gl.FRAGMENT_SHADER, data.fragment));
    gl.linkProgram(program);
    if (!gl.getProgramParameter(program, gl.LINK_STATUS)) throw new Error('link: ' + gl.getProgramInfoLog(program));
  } catch (e) { programError = String(e.message || e); program = null; }
  page.ms.program = performance.now() - start - page.ms.context;

  // Each mesh once, for every case that draws it.
  var meshes = data.meshes.map(function (m) {
    function buffer(target, array) {
      var b = gl.createBuffer();
      gl.bindBuffer(target, b);
      gl.bufferData(target, array, gl.STATIC_DRAW);
      return b;
    }
    var index = new Uint32Array(bytes(m.indices));
    return {
      position: buffer(gl.ARRAY_BUFFER, new Float32Array(bytes(m.positions))),
      normal: m.normals.length ? buffer(gl.ARRAY_BUFFER, new Float32Array(bytes(m.normals))) : null,
      uv: m.uvs.length ? buffer(gl.ARRAY_BUFFER, new Float32Array(bytes(m.uvs))) : null,
      index: buffer(gl.ELEMENT_ARRAY_BUFFER, index),
      count: index.length
    };
  });

  function upload(u) {
    var loc = gl.getUniformLocation(program, u.name);
    if (loc === null) return;  // the driver may drop what glslang kept
    var f = new Float32Array(u.data), i = new Int32Array(u.data);
    switch (u.type) {
      case 'float': gl.uniform1fv(loc, f); break;
      case 'vec2': gl.uniform2fv(loc, f); break;
      case 'vec3': gl.uniform3fv(loc, f); break;
      case 'vec4': gl.uniform4fv(loc, f); break;
      case 'int': case 'bool': gl.uniform1iv(loc, i); break;
      case 'ivec2': case 'bvec2': gl.uniform2iv(loc, i); break;
      case 'ivec3': case 'bvec3': gl.uniform3iv(loc, i); break;
      case 'ivec4': case 'bvec4': gl.uniform4iv(loc, i); break;
      case 'uint': gl.uniform1uiv(loc, new Uint32Array(u.data)); break;
      case 'mat2': gl.uniformMatrix2fv(loc, false, f); break;
      case 'mat3': gl.uniformMatrix3fv(loc, false, f); break;
      case 'mat4': gl.uniformMatrix4fv(loc, false, f); break;
    }
  }

  // One case: its pixels, bottom-up as readPixels gives them.
  function draw(n) {
    var c = data.cases[n];
    if (!program) throw new Error(programError);
    var fbo = gl.createFramebuffer(), colour = gl.createRenderbuffer(), depth = gl.createRenderbuffer();
    gl.bindRenderbuffer(gl.RENDERBUFFER, colour);
    gl.renderbufferStorage(gl.RENDERBUFFER, gl.RGBA8, c.width, c.height);
    gl.bindRenderbuffer(gl.RENDERBUFFER, depth);
    gl.renderbufferStorage(gl.RENDERBUFFER, gl.DEPTH_COMPONENT24, c.width, c.height);
    gl.bindFramebuffer(gl.FRAMEBUFFER, fbo);
    gl.framebufferRenderbuffer(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.RENDERBUFFER, colour);
    gl.framebufferRenderbuffer(gl.FRAMEBUFFER, gl.DEPTH_ATTACHMENT, gl.RENDERBUFFER, depth);
    if (gl.checkFramebufferStatus(gl.FRAMEBUFFER) !== gl.FRAMEBUFFER_COMPLETE) throw new Error('framebuffer incomplete');

    gl.viewport(0, 0, c.width, c.height);
    gl.enable(gl.DEPTH_TEST);
    gl.depthFunc(gl.LESS);
    gl.depthMask(true);
    gl.disable(gl.CULL_FACE);
    gl.frontFace(gl.CCW);
    gl.enable(gl.BLEND);
    gl.blendEquation(gl.FUNC_ADD);
    gl.blendFuncSeparate(gl.SRC_ALPHA, gl.ONE_MINUS_SRC_ALPHA, gl.SRC_ALPHA, gl.ONE_MINUS_SRC_ALPHA);
    gl.clearColor(0, 0, 0, 1);
    gl.clearDepth(1);
    gl.clear(gl.COLOR_BUFFER_BIT | gl.DEPTH_BUFFER_BIT);

    gl.useProgram(program);
    c.uniforms.forEach(upload);
    var m = meshes[c.mesh];
    var vao = gl.createVertexArray();
    gl.bindVertexArray(vao);
    c.attributes.forEach(function (a) {
      var loc = gl.getAttribLocation(program, a.name);
      if (loc < 0) return;
      if (a.value) {  // bound to a constant or a semantic: the generic value, as glint sets it
        gl.disableVertexAttribArray(loc);
        gl.vertexAttrib4f(loc, a.value[0], a.value[1], a.value[2], a.value[3]);
        return;
      }
      var b = a.semantic === 0 ? m.position : a.semantic === 1 ? m.normal : m.uv;
      if (!b) { gl.vertexAttrib4f(loc, 0, 0, 0, 1); return; }  // ShaderLabWeb leaves the array disabled
      gl.bindBuffer(gl.ARRAY_BUFFER, b);
      gl.enableVertexAttribArray(loc);
      gl.vertexAttribPointer(loc, a.semantic === 2 ? 2 : 3, gl.FLOAT, false, 0, 0);
    });
    gl.bindBuffer(gl.ELEMENT_ARRAY_BUFFER, m.index);
    gl.drawElements(gl.TRIANGLES, m.count, gl.UNSIGNED_INT, 0);
    var pixels = new Uint8Array(c.width * c.height * 4);
    gl.pixelStorei(gl.PACK_ALIGNMENT, 4);
    gl.readPixels(0, 0, c.width, c.height, gl.RGBA, gl.UNSIGNED_BYTE, pixels);
    var err = gl.getError();
    gl.bindVertexArray(null);
    gl.deleteVertexArray(vao);
    gl.deleteFramebuffer(fbo);
    gl.deleteRenderbuffer(colour);
    gl.deleteRenderbuffer(depth);
    if (err !== gl.NO_ERROR) throw new Error('GL error 0x' + err.toString(16));
    if (gl.isContextLost()) throw new Error('WebGL context lost');
    return pixels;
  }
  page.ms.meshes = performance.now() - start - page.ms.context - page.ms.program;
  // What glint asks for, case by case, over the DevTools protocol.
  page.draw = function (n) {
    try { return {ok: true, pixels: base64(draw(n))}; }
    catch (e) { return {ok: false, error: String(e.message || e)}; }
  };
  if (location.hash === '#glint') return;
  // Opened by a person (the report's cross-check.html): every case, as the browser draws it.
  data.cases.forEach(function (c, n) {
    var figure = document.createElement('figure'), caption = document.createElement('figcaption');
    caption.textContent = c.name;
    figure.appendChild(caption);
    try {
      var px = draw(n), shown = document.createElement('canvas');
      shown.width = c.width;
      shown.height = c.height;
      var ctx = shown.getContext('2d'), img = ctx.createImageData(c.width, c.height), row = c.width * 4;
      for (var y = 0; y < c.height; ++y)  // readPixels is bottom-up
        img.data.set(px.subarray((c.height - 1 - y) * row, (c.height - y) * row), y * row);
      ctx.putImageData(img, 0, 0);
      figure.appendChild(shown);
    } catch (e) { caption.textContent += ': ' + String(e.message || e); }
    document.body.appendChild(figure);
  });
})();
)js";

}  // namespace

std::string browser_page(const ShaderPair& shaders, const std::vector<BrowserCase>& cases) {
    json meshes = json::array();
    std::vector<const Mesh*> seen;
    json jcases = json::array();
    for (const auto& c : cases) {
        size_t mesh_index = seen.size();
        for (size_t i = 0; i < seen.size(); ++i)
            if (seen[i] == c.mesh.get() || same_mesh(*seen[i], *c.mesh)) mesh_index = i;
        if (mesh_index == seen.size()) {
            seen.push_back(c.mesh.get());
            meshes.push_back({{"positions", floats<glm::dvec3, 3>(c.mesh->positions)},
                              {"normals", floats<glm::dvec3, 3>(c.mesh->normals)},
                              {"uvs", floats<glm::dvec2, 2>(c.mesh->uvs)},
                              {"indices", indices(c.mesh->indices)}});
        }
        json attributes = json::array();
        for (const auto& a : c.attributes) {
            json ja = {{"name", a.name}, {"semantic", int(a.semantic)}};
            if (a.semantic == AttributeSemantic::constant) {
                const std::array<double, 4> v = attribute_value(a, c.uniforms);
                ja["value"] = json::array({float(v[0]), float(v[1]), float(v[2]), float(v[3])});
            }
            attributes.push_back(std::move(ja));
        }
        json uniforms = json::array();
        for (const auto& u : c.uniforms)
            if (!u.texel && !u.attribute) uniforms.push_back(uniform_json(u));  // neither is a uniform
        jcases.push_back({{"name", c.name},
                          {"width", c.width},
                          {"height", c.height},
                          {"mesh", mesh_index},
                          {"attributes", attributes},
                          {"uniforms", uniforms}});
    }
    const json data = {{"vertex", shaders.vertex.text},
                       {"fragment", shaders.fragment.text},
                       {"meshes", meshes},
                       {"cases", jcases}};
    // '<' only occurs inside JSON strings, where \u003c means the same: no
    // shader text can close the data block or open a comment in it.
    std::string text = data.dump(-1, ' ', false, json::error_handler_t::replace);
    std::string safe;
    safe.reserve(text.size());
    for (char ch : text) {
        if (ch == '<') safe.append("\\u003c");
        else safe.push_back(ch);
    }

    std::string h = "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n";
    h += "<meta http-equiv=\"Content-Security-Policy\" content=\"default-src 'none'; script-src 'unsafe-inline'\">\n";
    h += "<title>glint cross-check</title>\n</head>\n<body>\n";
    h += "<canvas id=\"glint-canvas\" width=\"1\" height=\"1\"></canvas>\n<div id=\"glint-results\"></div>\n";
    h += "<script type=\"application/json\" id=\"glint-data\">" + safe + "</script>\n";
    h += std::string("<script>") + kScript + "</script>\n</body>\n</html>\n";
    return h;
}

BrowserResult browser_result(const nlohmann::json& value, int width, int height) {
    BrowserResult r;
    if (!value.is_object()) {
        r.error = "the page gave no result";
        return r;
    }
    if (!value.value("ok", false)) {
        r.error = value.value("error", std::string("the page gave no reason"));
        return r;
    }
    try {
        const std::vector<uint8_t> bytes = decode_base64(value.value("pixels", std::string()));
        if (bytes.size() != size_t(width) * size_t(height) * 4) {
            r.error = fmt::format("{} bytes read back, expected {}x{} RGBA", bytes.size(), width, height);
            return r;
        }
        r.model_pass = Rgba8Image(width, height);
        for (size_t p = 0; p < r.model_pass.pixels.size(); ++p)
            r.model_pass.pixels[p] = {bytes[4 * p], bytes[4 * p + 1], bytes[4 * p + 2], bytes[4 * p + 3]};
        r.ok = true;
    } catch (const std::exception& e) {
        r.error = e.what();
    }
    return r;
}

}  // namespace glint
