#include "crosscheck/browser_page.hpp"

#include <array>
#include <stdexcept>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "util/base64.hpp"

namespace glint {

namespace {

using nlohmann::json;

// Each value as the float32 glint's GL path uploads (static_cast<float>),
// printed so the page's Float32Array receives exactly that float.
template <typename Vec, int N>
json floats(const std::vector<Vec>& data) {
    json out = json::array();
    for (const auto& v : data)
        for (int i = 0; i < N; ++i) out.push_back(double(static_cast<float>(v[i])));
    return out;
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
  var data = JSON.parse(document.getElementById('glint-data').textContent);
  var out = document.getElementById('glint-results');
  function result(i, status, text) {
    var pre = document.createElement('pre');
    pre.id = 'glint-case-' + i;
    pre.setAttribute('data-status', status);
    pre.textContent = text;
    out.appendChild(pre);
  }
  function base64(bytes) {
    var s = '', chunk = 0x8000;
    for (var i = 0; i < bytes.length; i += chunk)
      s += String.fromCharCode.apply(null, bytes.subarray(i, i + chunk));
    return btoa(s);
  }
  var canvas = document.getElementById('glint-canvas');
  var gl = canvas.getContext('webgl2', {antialias: false, depth: true, alpha: true, premultipliedAlpha: false,
                                        preserveDrawingBuffer: false, powerPreference: 'default'});
  if (!gl) { document.body.setAttribute('data-page-error', 'no WebGL 2 context'); return; }
  var dbg = gl.getExtension('WEBGL_debug_renderer_info');
  document.body.setAttribute('data-renderer', String(gl.getParameter(dbg ? dbg.UNMASKED_RENDERER_WEBGL : gl.RENDERER)));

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

  var meshes = data.meshes.map(function (m) {
    function buffer(target, array) {
      var b = gl.createBuffer();
      gl.bindBuffer(target, b);
      gl.bufferData(target, array, gl.STATIC_DRAW);
      return b;
    }
    return {
      position: buffer(gl.ARRAY_BUFFER, new Float32Array(m.positions)),
      normal: m.normals.length ? buffer(gl.ARRAY_BUFFER, new Float32Array(m.normals)) : null,
      uv: m.uvs.length ? buffer(gl.ARRAY_BUFFER, new Float32Array(m.uvs)) : null,
      index: buffer(gl.ELEMENT_ARRAY_BUFFER, new Uint32Array(m.indices)),
      count: m.indices.length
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

  data.cases.forEach(function (c, n) {
    if (!program) { result(n, 'error', programError); return; }
    try {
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
      if (err !== gl.NO_ERROR) throw new Error('GL error 0x' + err.toString(16));
      if (gl.isContextLost()) throw new Error('WebGL context lost');
      result(n, 'ok', base64(pixels));
      gl.bindVertexArray(null);
      gl.deleteVertexArray(vao);
      gl.deleteFramebuffer(fbo);
      gl.deleteRenderbuffer(colour);
      gl.deleteRenderbuffer(depth);
    } catch (e) { result(n, 'error', String(e.message || e)); }
  });
  document.body.setAttribute('data-done', String(data.cases.length));
})();
)js";

std::string attribute_value(const std::string& dom, const std::string& attr) {
    const std::string key = " " + attr + "=\"";
    const size_t at = dom.find(key);
    if (at == std::string::npos) return {};
    const size_t from = at + key.size();
    const size_t to = dom.find('"', from);
    return to == std::string::npos ? std::string() : dom.substr(from, to - from);
}

std::string unescape_html(std::string s) {
    static const std::array<std::pair<std::string_view, char>, 5> kEntities{
        {{"&lt;", '<'}, {"&gt;", '>'}, {"&quot;", '"'}, {"&#39;", '\''}, {"&amp;", '&'}}};
    std::string out;
    for (size_t i = 0; i < s.size();) {
        bool matched = false;
        if (s[i] == '&')
            for (const auto& [entity, ch] : kEntities)
                if (s.compare(i, entity.size(), entity) == 0) {
                    out += ch;
                    i += entity.size();
                    matched = true;
                    break;
                }
        if (!matched) out += s[i++];
    }
    return out;
}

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
                              {"indices", c.mesh->indices}});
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
        jcases.push_back({{"name", c.name}, {"width", c.width}, {"height", c.height}, {"mesh", mesh_index},
                          {"attributes", attributes}, {"uniforms", uniforms}});
    }
    const json data = {{"vertex", shaders.vertex.text}, {"fragment", shaders.fragment.text}, {"meshes", meshes},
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

BrowserRun parse_browser_dom(const std::string& dom, size_t case_count) {
    BrowserRun run;
    const size_t body = dom.find("<body");
    const std::string body_tag = body == std::string::npos ? std::string() : dom.substr(body, dom.find('>', body) - body);
    run.renderer = unescape_html(attribute_value(body_tag, "data-renderer"));
    run.page_error = unescape_html(attribute_value(body_tag, "data-page-error"));
    if (run.page_error.empty() && attribute_value(body_tag, "data-done") != std::to_string(case_count))
        run.page_error = "the page's script did not finish";
    run.cases.resize(case_count);
    for (size_t i = 0; i < case_count; ++i) {
        const std::string open = fmt::format("<pre id=\"glint-case-{}\" data-status=\"", i);
        const size_t at = dom.find(open);
        if (at == std::string::npos) continue;
        const size_t status_end = dom.find('"', at + open.size());
        const size_t text_from = dom.find('>', status_end) + 1;
        const size_t text_to = dom.find("</pre>", text_from);
        if (status_end == std::string::npos || text_to == std::string::npos) continue;
        const std::string status = dom.substr(at + open.size(), status_end - at - open.size());
        const std::string text = dom.substr(text_from, text_to - text_from);
        BrowserResult& r = run.cases[i];
        if (status != "ok") {
            r.error = unescape_html(text);
            continue;
        }
        try {
            const std::vector<uint8_t> bytes = decode_base64(text);
            r.model_pass.pixels.resize(bytes.size() / 4);
            for (size_t p = 0; p < r.model_pass.pixels.size(); ++p)
                r.model_pass.pixels[p] = {bytes[4 * p], bytes[4 * p + 1], bytes[4 * p + 2], bytes[4 * p + 3]};
            r.ok = true;
        } catch (const std::exception& e) {
            r.error = e.what();
        }
    }
    return run;
}

}  // namespace glint
