#include "export/piglit_export.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <fmt/format.h>

#include "compare/shown_image.hpp"
#include "reference/rasteriser.hpp"
#include "reference/reference_renderer.hpp"

namespace glint {
namespace {

// What GL receives: glint converts to float32 once, at the upload.
std::string f32(double v) { return fmt::format("{:.9g}", double(float(v))); }

// shader_runner's `uniform TYPE` names; booleans go in as integers (glUniform1i
// sets a bool uniform). Samplers have no value to give.
const char* runner_type(GlslType t) {
    switch (t) {
        case GlslType::float_: return "float";
        case GlslType::vec2: return "vec2";
        case GlslType::vec3: return "vec3";
        case GlslType::vec4: return "vec4";
        case GlslType::int_: case GlslType::bool_: return "int";
        case GlslType::ivec2: case GlslType::bvec2: return "ivec2";
        case GlslType::ivec3: case GlslType::bvec3: return "ivec3";
        case GlslType::ivec4: case GlslType::bvec4: return "ivec4";
        case GlslType::uint_: return "uint";
        case GlslType::mat2: return "mat2";
        case GlslType::mat3: return "mat3";
        case GlslType::mat4: return "mat4";
        default: return nullptr;
    }
}

bool integer_type(GlslType t) {
    return t == GlslType::int_ || t == GlslType::bool_ || t == GlslType::ivec2 || t == GlslType::ivec3 ||
           t == GlslType::ivec4 || t == GlslType::bvec2 || t == GlslType::bvec3 || t == GlslType::bvec4 ||
           t == GlslType::uint_;
}

std::string require_section(const GlslVersion& v, const Scene& scene) {
    std::string r = "[require]\n";
    if (v.es) {
        r += "GL ES >= 3.0\n";
        r += fmt::format("GLSL ES >= {}.{:02}\n", v.number / 100, v.number % 100);
    } else {
        r += fmt::format("GLSL >= {}.{:02}\n", v.number / 100, v.number % 100);
    }
    r += fmt::format("SIZE {} {}\n", scene.width, scene.height);
    return r;
}

// The mesh as a triangle list (shader_runner draws arrays): only the active
// attributes the mesh has; a missing one stays disabled, as in ShaderLabWeb.
// An attribute bound to a constant or a semantic (AttributeSemantic::constant)
// is a column repeating this case's value on every vertex: what the generic
// value glint sets gives each vertex, in the attribute's own type.
std::string vertex_data(const Binding& binding, const Mesh& mesh, const std::vector<uint32_t>& order,
                        const std::optional<std::vector<std::string>>& active,
                        const std::vector<UniformValue>& uniforms, size_t& vertices) {
    struct Column {
        std::string header;
        AttributeSemantic semantic;
        std::string constant;  // the row text of a constant column
    };
    std::vector<Column> columns;
    for (const auto& a : binding.attributes) {
        if (a.semantic == AttributeSemantic::constant) {
            if (active && std::find(active->begin(), active->end(), a.name) == active->end()) continue;
            const std::array<double, 4> v = attribute_value(a, uniforms);
            const int n = component_count(a.type);
            std::string text;
            for (int i = 0; i < n; ++i) {
                if (i) text += ' ';
                text += f32(v[size_t(i)]);
            }
            columns.push_back({fmt::format("{}/float/{}", a.name, n == 1 ? "float" : fmt::format("vec{}", n)),
                               a.semantic, text});
            continue;
        }
        const bool has = a.semantic == AttributeSemantic::position                ? true
                         : a.semantic == AttributeSemantic::normal                ? mesh.has_normals()
                         : a.semantic == AttributeSemantic::texture_coordinates ? mesh.has_uvs()
                                                                                  : false;
        if (!has) continue;
        if (active && std::find(active->begin(), active->end(), a.name) == active->end()) continue;
        const bool uv = a.semantic == AttributeSemantic::texture_coordinates;
        columns.push_back({fmt::format("{}/float/{}", a.name, uv ? "vec2" : "vec3"), a.semantic, ""});
    }
    std::string s = "[vertex data]\n";
    for (size_t i = 0; i < columns.size(); ++i) s += (i ? " " : "") + columns[i].header;
    s += "\n";
    for (uint32_t tri : order)
      for (int corner = 0; corner < 3; ++corner) {
        const uint32_t index = mesh.indices[3 * size_t(tri) + size_t(corner)];
        std::string row;
        for (const auto& col : columns) {
            if (!row.empty()) row += "  ";
            if (col.semantic == AttributeSemantic::constant) {
                row += col.constant;
            } else if (col.semantic == AttributeSemantic::texture_coordinates) {
                const auto& t = mesh.uvs[index];
                row += f32(t.x) + " " + f32(t.y);
            } else {
                const auto& p = col.semantic == AttributeSemantic::position ? mesh.positions[index] : mesh.normals[index];
                row += f32(p.x) + " " + f32(p.y) + " " + f32(p.z);
            }
        }
        s += row + "\n";
      }
    vertices = 3 * order.size();
    return s;
}

// shader_runner_gles3 cannot clear a depth buffer (its `clear depth` calls
// desktop GL's glClearDepth), so the file draws without the depth test, far
// triangles first (painter's order by their farthest vertex).
std::vector<uint32_t> painter_order(const Scene& scene, std::vector<glm::dvec4>& clip) {
    const Mesh& mesh = *scene.mesh;
    const glm::dmat4 clip_from_object = scene.projection_matrix() * scene.view_matrix() * scene.model_matrix();
    clip.clear();
    for (const auto& p : mesh.positions) clip.push_back(clip_from_object * glm::dvec4(p, 1.0));
    std::vector<double> far(mesh.triangle_count());
    for (size_t t = 0; t < far.size(); ++t) {
        double d = -std::numeric_limits<double>::infinity();
        for (int k = 0; k < 3; ++k) {
            const glm::dvec4& c = clip[mesh.indices[3 * t + size_t(k)]];
            d = std::max(d, c.w > 0 ? c.z / c.w : std::numeric_limits<double>::infinity());
        }
        far[t] = d;
    }
    std::vector<uint32_t> order(far.size());
    for (uint32_t t = 0; t < order.size(); ++t) order[t] = t;
    std::stable_sort(order.begin(), order.end(), [&](uint32_t a, uint32_t b) { return far[a] > far[b]; });
    return order;
}

// Per pixel, the triangle (original index) that painting in `order` leaves on
// top: GL's rules with each triangle at a constant depth, later ones nearer.
Image<int32_t> painted_triangles(const Scene& scene, const std::vector<glm::dvec4>& clip,
                                 const std::vector<uint32_t>& order) {
    const Mesh& mesh = *scene.mesh;
    RasterInput in;
    in.width = scene.width;
    in.height = scene.height;
    const double n = double(order.size()) + 1.0;
    for (size_t i = 0; i < order.size(); ++i) {
        const double d = 0.9 - 1.8 * double(i + 1) / n;
        for (int k = 0; k < 3; ++k) {
            glm::dvec4 c = clip[mesh.indices[3 * size_t(order[i]) + size_t(k)]];
            c.z = d * c.w;
            in.indices.push_back(uint32_t(in.clip.size()));
            in.clip.push_back(c);
        }
    }
    Image<int32_t> painted = exact_coverage(in);
    for (auto& t : painted.pixels)
        if (t >= 0) t = int32_t(order[size_t(t)]);
    return painted;
}

}  // namespace

std::string shader_runner_section_text(const std::string& shader) {
    std::string out;
    out.reserve(shader.size() + 16);
    for (size_t i = 0; i < shader.size(); ++i) {
        // shader_runner splits its file at LF only.
        if (shader[i] == '[' && (i == 0 || shader[i - 1] == '\n')) out += ' ';
        out += shader[i];
    }
    if (!out.ends_with('\n')) out += '\n';
    return out;
}

PiglitTest piglit_shader_test(const ShaderPair& shaders, const GlslVersion& version, const Binding& binding,
                              const CaseFile& c, const Scene& scene, const PiglitExportOptions& options) {
    PiglitTest out;
    std::string& t = out.text;
    t += fmt::format("# glint export --piglit: case {} ({})\n", c.name, c.description);
    t += "# Probes: the CPU reference (fp64) at fully covered pixels, tolerance = glint's per-case tolerance\n"
         "# plus the pixel's fp32 spread, in 1/255. Uniforms: the values glint uploads.\n";
    t += require_section(version, scene) + "\n";
    t += "[vertex shader]\n" + shader_runner_section_text(shaders.vertex.text) + "\n";
    t += "[fragment shader]\n" + shader_runner_section_text(shaders.fragment.text) + "\n";
    std::vector<glm::dvec4> clip;
    const std::vector<uint32_t> order = painter_order(scene, clip);
    size_t vertices = 0;
    const std::vector<UniformValue> uniforms = evaluate_uniforms(binding, scene);
    t += vertex_data(binding, *scene.mesh, order, options.active_attributes, uniforms, vertices) + "\n";

    t += "[test]\n";
    // ShaderLabWeb's Model pass (gl/gl_renderer.cpp): no culling, an opaque
    // black clear, an RGBA8 target; its depth test is the painter's order above
    // (only pixels where both agree are probed). shader_runner cannot set its
    // alpha blending either, which changes nothing where alpha is 1 (the probes
    // are rgb only; glint warns of any other alpha).
    t += "clear color 0.0 0.0 0.0 1.0\nclear\n";
    for (const UniformValue& u : uniforms) {
        const char* type = runner_type(u.value.type);
        // A sampler's colour is its texture's, an attribute's is its vertex data column: neither is a uniform.
        if (!type || u.texel || u.attribute) continue;
        std::string values;
        for (double d : u.value.data) {
            values += ' ';  // (appending, not " " + ...: GCC 12 misreads that as an overlapping copy)
            values += integer_type(u.value.type) ? fmt::format("{}", (long long)std::llround(d)) : f32(d);
        }
        t += fmt::format("uniform {} {}{}\n", type, u.name, values);
    }
    t += fmt::format("draw arrays GL_TRIANGLES 0 {}\n", vertices);

    // Probes: fully covered pixels with one defined, well-conditioned value
    // whose triangle the painter's order leaves on top, on an even stride.
    const Image<int32_t> painted = painted_triangles(scene, clip, order);
    const ReferenceImage ref = render_reference(scene, Formulation{}, c.tolerance.coverage_margin);
    const Conditioning cond = estimate_conditioning(scene, ref, Formulation{});
    const RasterResult& raster = *ref.raster;
    struct Probe {
        int x, y;
        glm::dvec3 colour;
        double spread;
    };
    std::vector<Probe> eligible;
    for_each_full_pixel(raster, [&](int x, int y, size_t, uint32_t k) {
        if (ref.candidate_undefined[k] || cond.spread[k] > options.max_spread_lsb) return;
        if (painted.at(x, y) != int32_t(raster.candidates[k].triangle)) return;
        const glm::dvec3 v = ref.candidate_colour[k];
        eligible.push_back({x, y, {on_screen(v.r) / 255.0, on_screen(v.g) / 255.0, on_screen(v.b) / 255.0},
                            double(cond.spread[k])});
    });
    const size_t n = std::min(eligible.size(), size_t(std::max(0, options.max_probes)));
    double spread = 0.0;
    std::vector<const Probe*> chosen;
    for (size_t i = 0; i < n; ++i) {
        chosen.push_back(&eligible[i * eligible.size() / n]);
        spread = std::max(spread, chosen.back()->spread);
    }
    const double tol = (c.tolerance.lsb + spread) / 255.0;
    if (!chosen.empty()) t += fmt::format("tolerance {0:.6f} {0:.6f} {0:.6f} 1.0\n", tol);
    for (const Probe* p : chosen)
        t += fmt::format("probe rgb {} {} {:.6f} {:.6f} {:.6f}\n", p->x, p->y, p->colour.r, p->colour.g, p->colour.b);
    out.probes = chosen.size();
    return out;
}

}  // namespace glint
