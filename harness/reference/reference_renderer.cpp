#include "reference/reference_renderer.hpp"

#include <glm/geometric.hpp>

#include "reference/lighting_model.hpp"
#include "reference/lighting_terms.hpp"

namespace glint {
namespace {

// The vertex stage as the formulation writes it: world position and the
// normal after its (possibly mistaken) transform, not yet renormalised.
struct VertexStage {
    std::vector<glm::dvec3> world;
    std::vector<glm::dvec3> normal;
    std::vector<glm::dvec3> colour;  // per-vertex evaluation only
};

glm::dvec3 transformed_normal(const Scene& scene, const Formulation& f, const glm::dvec3& n) {
    switch (f.normal_transform) {
        case NormalTransform::inverse_transpose: return world_normal(scene.normal_matrix(), n);
        case NormalTransform::model_matrix: return glm::dmat3(scene.model_matrix()) * n;
        case NormalTransform::none: return n;
    }
    return n;
}

glm::dvec3 camera_as_written(const Scene& scene, const Formulation& f) {
    return f.camera_from_view_translation ? glm::dvec3(scene.view_matrix()[3]) : scene.camera_position();
}

VertexStage run_vertex_stage(const Scene& scene, const Formulation& f) {
    const Mesh& mesh = *scene.mesh;
    const glm::dmat4 model = scene.model_matrix();
    VertexStage vs;
    vs.world.resize(mesh.vertex_count());
    vs.normal.resize(mesh.vertex_count(), glm::dvec3(0.0));
    for (size_t i = 0; i < mesh.vertex_count(); ++i) {
        vs.world[i] = glm::dvec3(model * glm::dvec4(mesh.positions[i], 1.0));
        if (mesh.has_normals()) vs.normal[i] = transformed_normal(scene, f, mesh.normals[i]);
    }
    if (f.stage_for(scene.task) == EvaluationStage::per_vertex) {
        const glm::dvec3 camera = camera_as_written(scene, f);
        vs.colour.resize(mesh.vertex_count());
        for (size_t i = 0; i < mesh.vertex_count(); ++i) {
            const glm::dvec3 n = f.renormalise_normal ? glm::normalize(vs.normal[i]) : vs.normal[i];
            vs.colour[i] = shade(scene, f, vs.world[i], n, camera);
        }
    }
    return vs;
}

template <typename T>
T interpolate(const std::vector<T>& data, const Mesh& mesh, const Candidate& c) {
    const uint32_t* tri = &mesh.indices[3 * size_t(c.triangle)];
    return c.weights[0] * data[tri[0]] + c.weights[1] * data[tri[1]] + c.weights[2] * data[tri[2]];
}

// What cross(dFdx(p), dFdy(p)) gives a flat-shading shader: the triangle's
// geometric normal, on the side the viewer sees.
glm::dvec3 face_normal(const Scene& scene, const VertexStage& vs, const Mesh& mesh, uint32_t triangle, const glm::dvec3& p) {
    const glm::dvec3& a = vs.world[mesh.indices[3 * size_t(triangle)]];
    const glm::dvec3& b = vs.world[mesh.indices[3 * size_t(triangle) + 1]];
    const glm::dvec3& c = vs.world[mesh.indices[3 * size_t(triangle) + 2]];
    const glm::dvec3 n = glm::normalize(glm::cross(b - a, c - a));
    const glm::dvec3 towards_viewer = scene.camera.projection == Projection::perspective
                                          ? scene.camera_position() - p
                                          : scene.camera.position - scene.camera.target;
    return glm::dot(n, towards_viewer) < 0.0 ? -n : n;
}

}  // namespace

std::shared_ptr<const RasterResult> rasterise_scene(const Scene& scene, double coverage_margin) {
    const Mesh& mesh = *scene.mesh;
    const glm::dmat4 clip_from_object = scene.projection_matrix() * scene.view_matrix() * scene.model_matrix();
    RasterInput in;
    in.width = scene.width;
    in.height = scene.height;
    in.indices = mesh.indices;
    in.coverage_margin = coverage_margin;
    in.clip.reserve(mesh.vertex_count());
    for (const auto& p : mesh.positions) in.clip.push_back(clip_from_object * glm::dvec4(p, 1.0));
    return std::make_shared<const RasterResult>(rasterise(in));
}

ReferenceImage shade_reference(const Scene& scene, std::shared_ptr<const RasterResult> raster, const Formulation& f) {
    const Mesh& mesh = *scene.mesh;
    const VertexStage vs = run_vertex_stage(scene, f);
    const glm::dvec3 camera = camera_as_written(scene, f);
    const EvaluationStage stage = f.stage_for(scene.task);

    ReferenceImage ref;
    ref.raster = std::move(raster);
    const RasterResult& r = *ref.raster;
    ref.candidate_colour.reserve(r.candidates.size());
    for (const Candidate& c : r.candidates) {
        glm::dvec3 colour;
        switch (stage) {
            case EvaluationStage::per_vertex: colour = interpolate(vs.colour, mesh, c); break;
            case EvaluationStage::per_fragment: {
                const glm::dvec3 n = interpolate(vs.normal, mesh, c);
                colour = shade(scene, f, interpolate(vs.world, mesh, c), f.renormalise_normal ? glm::normalize(n) : n, camera);
                break;
            }
            case EvaluationStage::per_face: {
                const glm::dvec3 p = interpolate(vs.world, mesh, c);
                const glm::dvec3 n = face_normal(scene, vs, mesh, c.triangle, p);
                colour = shade(scene, f, p, f.face_normal_flipped ? -n : n, camera);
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

ReferenceImage render_reference(const Scene& scene, const Formulation& f, double coverage_margin) {
    return shade_reference(scene, rasterise_scene(scene, coverage_margin), f);
}

}  // namespace glint
