#include "reference/reference_renderer.hpp"

#include <glm/geometric.hpp>

#include "reference/lighting_terms.hpp"

namespace glint {
namespace {

glm::dvec3 read3(const double* v) { return {v[0], v[1], v[2]}; }
void write3(std::vector<double>& out, const glm::dvec3& v) { out.insert(out.end(), {v.x, v.y, v.z}); }

// The face normal a flat-shading shader gets from cross(dFdx(p), dFdy(p)):
// the triangle's geometric normal, on the side the viewer sees.
glm::dvec3 face_normal(const Scene& scene, const std::vector<glm::dvec3>& world, const Mesh& mesh, uint32_t triangle,
                       const glm::dvec3& p) {
    const glm::dvec3& a = world[mesh.indices[3 * triangle]];
    const glm::dvec3& b = world[mesh.indices[3 * triangle + 1]];
    const glm::dvec3& c = world[mesh.indices[3 * triangle + 2]];
    glm::dvec3 n = glm::normalize(glm::cross(b - a, c - a));
    const glm::dvec3 towards_viewer = scene.camera.projection == Projection::perspective
                                          ? scene.camera_position() - p
                                          : scene.camera.position - scene.camera.target;
    return glm::dot(n, towards_viewer) < 0.0 ? -n : n;
}

}  // namespace

ReferenceImage render_reference(const Scene& scene, const ModelVariant& variant, double coverage_margin) {
    const Mesh& mesh = *scene.mesh;
    const glm::dmat4 model = scene.model_matrix();
    const glm::dmat4 clip_from_object = scene.projection_matrix() * scene.view_matrix() * model;
    const glm::dmat3 normal_matrix = scene.normal_matrix();
    const glm::dvec3 camera = scene.camera_position();
    const EvaluationStage stage = evaluation_stage(scene.task);

    RasterInput in;
    in.width = scene.width;
    in.height = scene.height;
    in.indices = mesh.indices;
    in.coverage_margin = coverage_margin;
    std::vector<glm::dvec3> world(mesh.vertex_count());
    for (size_t i = 0; i < mesh.vertex_count(); ++i) {
        const glm::dvec4 pos(mesh.positions[i], 1.0);
        in.clip.push_back(clip_from_object * pos);
        world[i] = glm::dvec3(model * pos);
        const glm::dvec3 n = mesh.has_normals() ? world_normal(normal_matrix, mesh.normals[i]) : glm::dvec3(0.0);
        switch (stage) {
            case EvaluationStage::per_vertex:
                write3(in.varyings, shade(scene, variant, world[i], glm::normalize(n), camera));
                break;
            case EvaluationStage::per_fragment:
                write3(in.varyings, world[i]);
                write3(in.varyings, n);
                break;
            case EvaluationStage::per_face:
                write3(in.varyings, world[i]);
                break;
        }
    }
    in.varying_count = stage == EvaluationStage::per_fragment ? 6 : 3;

    ReferenceImage ref;
    ref.raster = rasterise(in);
    const RasterResult& r = ref.raster;
    ref.candidate_colour.reserve(r.candidates.size());
    for (const Candidate& c : r.candidates) {
        const double* v = r.varyings_of(c);
        glm::dvec3 colour;
        switch (stage) {
            case EvaluationStage::per_vertex: colour = read3(v); break;
            case EvaluationStage::per_fragment:
                colour = shade(scene, variant, read3(v), glm::normalize(read3(v + 3)), camera);
                break;
            case EvaluationStage::per_face: {
                const glm::dvec3 p = read3(v);
                colour = shade(scene, variant, p, face_normal(scene, world, mesh, c.triangle, p), camera);
                break;
            }
        }
        ref.candidate_colour.emplace_back(colour, 1.0);
    }
    ref.exact = DoubleImage(scene.width, scene.height, kBackground);
    for (size_t p = 0; p < ref.exact.size(); ++p)
        if (r.has_winner[p]) ref.exact.pixels[p] = ref.candidate_colour[r.first[p]];
    return ref;
}

}  // namespace glint
