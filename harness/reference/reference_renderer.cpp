#include "reference/reference_renderer.hpp"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>
#include <glm/matrix.hpp>

#include "compare/shown_image.hpp"
#include "reference/lighting_model.hpp"
#include "reference/lighting_terms.hpp"

namespace glint {
namespace {

// Nudges shader inputs by one ulp up or down, the sign chosen by a hash of
// (what, which perturbation): perturbation 0 leaves everything as is.
struct Jitter {
    unsigned k = 0;

    template <typename T>
    T operator()(T x, uint64_t key) const {
        if (k == 0) return x;
        uint64_t h = (key + 0x9e3779b97f4a7c15ull * (k + 1)) * 0xbf58476d1ce4e5b9ull;
        h ^= h >> 31;
        return std::nextafter(x, (h & 1) ? std::numeric_limits<T>::infinity() : -std::numeric_limits<T>::infinity());
    }
    template <typename T>
    Vec3<T> operator()(const Vec3<T>& v, uint64_t key) const {
        return {(*this)(v.x, 3 * key), (*this)(v.y, 3 * key + 1), (*this)(v.z, 3 * key + 2)};
    }
};

// The model evaluated the way a shader does, in scalar type T: the scene's
// values as uploaded (cast to T), the vertex stage per vertex, interpolation
// with the rasteriser's weights, the fragment stage per candidate.
template <typename T>
class Evaluator {
public:
    Evaluator(const Scene& scene, const Formulation& f, Jitter jitter)
        : scene_(scene), mesh_(*scene.mesh), f_(f), jitter_(jitter), in_(model_inputs<T>(scene)),
          stage_(f.stage_for(scene.task)) {
        in_.light = jitter_(in_.light, 1);
        camera_ = jitter_(Vec3<T>(f.camera_from_view_translation ? glm::dvec3(scene.view_matrix()[3])
                                                                  : scene.camera_position()),
                          2);
        towards_viewer_ = Vec3<T>(scene.camera.position - scene.camera.target);
        eye_ = Vec3<T>(scene.camera_position());
        run_vertex_stage();
    }

    // Undefined operations the vertex stage met at any of the triangle's vertices.
    uint8_t vertex_undefined(uint32_t triangle) const {
        if (vertex_undefined_.empty()) return 0;
        const uint32_t* tri = &mesh_.indices[3 * size_t(triangle)];
        return uint8_t(vertex_undefined_[tri[0]] | vertex_undefined_[tri[1]] | vertex_undefined_[tri[2]]);
    }

    Vec3<T> colour(const Candidate& c) const {
        const Vec3<T> w(jitter_(T(c.weights[0]), 10 + c.triangle), jitter_(T(c.weights[1]), 11 + c.triangle),
                        jitter_(T(c.weights[2]), 12 + c.triangle));
        switch (stage_) {
            case EvaluationStage::per_vertex: return interpolate(colour_, c.triangle, w);
            case EvaluationStage::per_fragment: {
                const Vec3<T> n = interpolate(normal_, c.triangle, w);
                return shade(in_, f_, interpolate(world_, c.triangle, w), f_.renormalise_normal ? glsl_normalize(n) : n,
                             camera_);
            }
            case EvaluationStage::per_face: {
                const Vec3<T> p = interpolate(world_, c.triangle, w);
                const Vec3<T> n = face_normal(c.triangle, p);
                return shade(in_, f_, p, f_.face_normal_flipped ? -n : n, camera_);
            }
        }
        return Vec3<T>(0);
    }

private:
    Vec3<T> transformed_normal(const Mat3<T>& normal_matrix, const Mat3<T>& model3, const Vec3<T>& n) const {
        switch (f_.normal_transform) {
            case NormalTransform::inverse_transpose: return world_normal(normal_matrix, n);
            case NormalTransform::model_matrix: return model3 * n;
            case NormalTransform::none: return n;
        }
        return n;
    }

    void run_vertex_stage() {
        // The matrices as uploaded; (M^-1)^T computed in T, as the shader does.
        const glm::mat<4, 4, T> model(scene_.model_matrix());
        const Mat3<T> model3(model);
        const Mat3<T> normal_matrix = glm::transpose(glm::inverse(model3));
        const size_t n = mesh_.vertex_count();
        world_.resize(n);
        normal_.assign(n, Vec3<T>(0));
        for (size_t i = 0; i < n; ++i) {
            const Vec3<T> pos = jitter_(Vec3<T>(mesh_.positions[i]), 100 + 2 * i);
            world_[i] = Vec3<T>(model * glm::vec<4, T>(pos, T(1)));
            if (mesh_.has_normals())
                normal_[i] = transformed_normal(normal_matrix, model3, jitter_(Vec3<T>(mesh_.normals[i]), 101 + 2 * i));
            if (f_.normal_normalised_per_vertex && stage_ == EvaluationStage::per_fragment) normal_[i] = glsl_normalize(normal_[i]);
        }
        if (stage_ != EvaluationStage::per_vertex) return;
        colour_.resize(n);
        vertex_undefined_.assign(n, 0);
        for (size_t i = 0; i < n; ++i) {
            UndefinedScope scope;
            colour_[i] = shade(in_, f_, world_[i], f_.renormalise_normal ? glsl_normalize(normal_[i]) : normal_[i], camera_);
            vertex_undefined_[i] = scope.ops();
        }
    }

    Vec3<T> interpolate(const std::vector<Vec3<T>>& data, uint32_t triangle, const Vec3<T>& w) const {
        const uint32_t* tri = &mesh_.indices[3 * size_t(triangle)];
        return w[0] * data[tri[0]] + w[1] * data[tri[1]] + w[2] * data[tri[2]];
    }

    // What cross(dFdx(p), dFdy(p)) gives a flat-shading shader: the triangle's
    // geometric normal, on the side the viewer sees.
    Vec3<T> face_normal(uint32_t triangle, const Vec3<T>& p) const {
        const uint32_t* tri = &mesh_.indices[3 * size_t(triangle)];
        const Vec3<T> n = glsl_normalize(glm::cross(world_[tri[1]] - world_[tri[0]], world_[tri[2]] - world_[tri[0]]));
        // The side the viewer sees is geometry: the real eye, whatever camera the shader believes in.
        const Vec3<T> towards = scene_.camera.projection == Projection::perspective ? eye_ - p : towards_viewer_;
        return glm::dot(n, towards) < T(0) ? -n : n;
    }

    const Scene& scene_;
    const Mesh& mesh_;
    const Formulation& f_;
    Jitter jitter_;
    ModelInputs<T> in_;
    EvaluationStage stage_;
    Vec3<T> camera_{0}, towards_viewer_{0}, eye_{0};
    std::vector<Vec3<T>> world_, normal_, colour_;
    std::vector<uint8_t> vertex_undefined_;
};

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
    ReferenceImage ref;
    ref.raster = std::move(raster);
    const RasterResult& r = *ref.raster;
    const Evaluator<double> eval(scene, f, Jitter{});
    ref.candidate_colour.reserve(r.candidates.size());
    ref.candidate_undefined.reserve(r.candidates.size());
    for (const Candidate& c : r.candidates) {
        UndefinedScope scope;
        ref.candidate_colour.emplace_back(eval.colour(c), 1.0);
        ref.candidate_undefined.push_back(uint8_t(scope.ops() | eval.vertex_undefined(c.triangle)));
    }
    ref.exact = DoubleImage(scene.width, scene.height, kBackground);
    for (size_t p = 0; p < ref.exact.size(); ++p)
        if (r.has_winner[p]) ref.exact.pixels[p] = ref.candidate_colour[r.first[p]];
    return ref;
}

Conditioning estimate_conditioning(const Scene& scene, const ReferenceImage& reference, const Formulation& f) {
    constexpr unsigned kPerturbations = 4;  // plus the plain fp32 evaluation
    const RasterResult& r = *reference.raster;
    Conditioning out;
    out.spread.assign(r.candidates.size(), 0.0f);
    for (unsigned k = 0; k <= kPerturbations; ++k) {
        UndefinedScope scope;  // fp32's own undefined operations show up as NaN below
        const Evaluator<float> eval(scene, f, Jitter{k});
        for (size_t i = 0; i < r.candidates.size(); ++i) {
            const glm::vec3 c = eval.colour(r.candidates[i]);
            const glm::dvec4& ref = reference.candidate_colour[i];
            float worst = 0.0f;
            for (int ch = 0; ch < 3; ++ch) {
                const bool fp32_nan = std::isnan(c[ch]), fp64_nan = std::isnan(ref[ch]);
                const double d = fp32_nan != fp64_nan ? 255.0 : std::abs(on_screen(c[ch]) - on_screen(ref[ch]));
                worst = std::max(worst, float(d));
            }
            out.spread[i] = std::max(out.spread[i], worst);
        }
    }
    return out;
}

ReferenceImage render_reference(const Scene& scene, const Formulation& f, double coverage_margin) {
    return shade_reference(scene, rasterise_scene(scene, coverage_margin), f);
}

}  // namespace glint
