#pragma once
// One evaluation of a formulation's geometry over a rasterisation: per
// candidate (per-fragment and per-face tasks) or per vertex (per-vertex
// tasks), the cosines the lighting equation needs and the undefined operations
// met computing them. Every composition of the terms — the reference, the
// accepted variants that only reweigh them, the parameter fit — is then a
// cheap pass over these samples, not another evaluation of the geometry.
#include <cstdint>
#include <map>
#include <memory>
#include <vector>

#include "reference/lighting_model.hpp"
#include "reference/rasteriser.hpp"
#include "scene/scene.hpp"

namespace glint {

// Nudges values by a few ulps up or down, the sign chosen by a hash of (what,
// which perturbation): perturbation 0 leaves everything as is. It stands for
// the rounding a correct fp32 shader may do differently: inputs rounded one ulp
// the other way, and other evaluation orders and pow's own error on the
// cosines (see kCosineUlps).
struct Jitter {
    unsigned k = 0;

    template <typename T>
    T operator()(T x, uint64_t key, int ulps = 1) const {
        if (k == 0) return x;
        uint64_t h = (key + 0x9e3779b97f4a7c15ull * (k + 1)) * 0xbf58476d1ce4e5b9ull;
        h ^= h >> 31;
        const T towards = (h & 1) ? std::numeric_limits<T>::infinity() : -std::numeric_limits<T>::infinity();
        for (int i = 0; i < ulps; ++i) x = std::nextafter(x, towards);
        return x;
    }
    template <typename T>
    Vec3<T> operator()(const Vec3<T>& v, uint64_t key) const {
        return {(*this)(v.x, 3 * key), (*this)(v.y, 3 * key + 1), (*this)(v.z, 3 * key + 2)};
    }
};

// A correct shader's cosines may differ from another correct shader's by a few
// ulps: dot products of vectors normalised in another order or another space,
// and the error GLSL allows pow (exp2(y log2 x)) amplified by the exponent.
inline constexpr int kCosineUlps = 3;

// The mesh's vertices through the vertex stage's transforms: positions in
// world and object space and the normals as the geometry transforms them.
// Many formulations share these (they differ in l, v or the composition), so
// one case's judgement computes each distinct kind once (VertexCache).
template <typename T>
struct VertexData {
    std::vector<Vec3<T>> world, object, normal;
    std::vector<Vec3<T>> clip, ndc;  // gl_Position's xyz, and divided by its w: positions some mistakes light from
    std::vector<uint8_t> undefined;  // UndefinedOp bits met transforming each vertex
};

template <typename T>
class VertexCache {
public:
    struct Key {
        NormalTransform transform;
        bool in_view_space, normalised;
        unsigned jitter;
        auto operator<=>(const Key&) const = default;
    };
    template <typename Make>
    std::shared_ptr<const VertexData<T>> get(const Key& key, Make&& make) {
        auto it = entries_.find(key);
        if (it == entries_.end()) it = entries_.emplace(key, std::make_shared<const VertexData<T>>(make())).first;
        return it->second;
    }

private:
    std::map<Key, std::shared_ptr<const VertexData<T>>> entries_;
};

template <typename T>
class ShadingSamples {
public:
    // `only`: when not empty, a mask over the raster's candidates; samples are
    // evaluated for the marked ones only (the others stay zero). `cache`: vertex
    // data shared with the case's other formulations (one thread's, per case).
    ShadingSamples(const Scene& scene, const RasterResult& raster, const Formulation& f, Jitter jitter = {},
                   const std::vector<uint8_t>* only = nullptr, VertexCache<T>* cache = nullptr);

    const ModelInputs<T>& inputs() const { return in_; }

    // Candidate i's colour under composition c, OR-ing into `undefined` the
    // undefined operations met (geometry and composition).
    struct Shaded {
        std::vector<Vec3<T>> colour;     // per candidate
        std::vector<uint8_t> undefined;  // per candidate
    };
    Shaded shade(const Composition& c, const std::vector<uint8_t>* only = nullptr) const;

    // Any function of the samples at candidate i: read there (per-fragment, per-face)
    // or interpolated from the triangle's vertices (per-vertex). For the parameter fit.
    template <typename F>
    T interpolated(size_t candidate, F&& value) const {
        if (stage_ != EvaluationStage::per_vertex) return value(samples_[candidate]);
        const Candidate& c = raster_.candidates[candidate];
        const uint32_t* tri = &mesh_.indices[3 * size_t(c.triangle)];
        if (colour_flat_) return value(samples_[tri[2]]);
        return T(c.weights[0]) * value(samples_[tri[0]]) + T(c.weights[1]) * value(samples_[tri[1]]) +
               T(c.weights[2]) * value(samples_[tri[2]]);
    }

private:
    VertexData<T> transform_vertices(const Scene& scene) const;
    void evaluate_vertices(const Scene& scene, VertexCache<T>* cache);
    void evaluate_candidates(const std::vector<uint8_t>* only, std::vector<TermSample<T>>& samples,
                             std::vector<uint8_t>& undefined) const;
    const std::vector<Vec3<T>>& lighting_positions() const;  // the vertex positions l and v are measured from
    Vec3<T> window_face_normal(const uint32_t* tri) const;
    Vec3<T> normal_derivative_face_normal(const uint32_t* tri, const Vec3<T>& p) const;
    T normal_derivative_turn(const uint32_t* tri) const;
    bool normalise_vertex_normals() const;
    SurfacePoint<T> fragment_point(const Candidate& c) const;
    Vec3<T> face_normal(uint32_t triangle, const Vec3<T>& p, const Vec3<T>& smooth) const;
    T derivative_cross_length(const uint32_t* tri) const;
    Vec3<T> interpolate(const std::vector<Vec3<T>>& data, uint32_t triangle, const Vec3<T>& w) const;
    Vec3<T> weights(const Candidate& c) const;

    const RasterResult& raster_;
    const Mesh& mesh_;
    Geometry g_;
    Jitter jitter_;
    ModelInputs<T> in_;
    EvaluationStage stage_;
    bool colour_flat_ = false;
    bool perspective_ = true;
    Vec3<T> camera_{0}, towards_viewer_{0}, eye_{0};
    glm::mat<4, 4, T> view_{1};
    Mat3<T> view_rotation_{1}, model_transpose_{1};
    bool model_mirrors_ = false;
    T colour_per_radian_ = 0;  // about the most a shown channel moves (LSB) as the normal turns by a radian
    glm::mat<4, 4, T> clip_from_world_{1};
    glm::vec<2, T> viewport_{0};
    std::shared_ptr<const VertexData<T>> vertices_;
    std::vector<TermSample<T>> samples_;   // per candidate, or per vertex
    std::vector<uint8_t> undefined_;      // parallel to samples_
    // Per-vertex stage with the specular term per fragment (a Gouraud mistake): that term's samples per candidate.
    std::vector<TermSample<T>> fragment_samples_;
    std::vector<uint8_t> fragment_undefined_;
};

extern template class ShadingSamples<float>;
extern template class ShadingSamples<double>;

}  // namespace glint
