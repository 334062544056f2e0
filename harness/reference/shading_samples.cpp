#include "reference/shading_samples.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <glm/geometric.hpp>
#include <glm/matrix.hpp>

#include "reference/undefined_ops.hpp"
#include "util/parallel.hpp"

namespace glint {

namespace {
// Candidates per chunk of work at least: below a few thousand, a second
// thread costs more than it saves.
constexpr size_t kGrain = 4096;
// The flat task's face normal from the derivatives of the normal varying
// (normal_derivative_turn): the ulps of |N| a quad's fp32 difference of the
// interpolated normal may be off by (each of its two values a rounding or
// two of the interpolation and the perspective divide), and the shown error
// (LSB) that turn may cause before the mistake declines to predict the face.
constexpr int kInterpolationUlps = 4;
constexpr double kRoundingLsb = 0.25;
}  // namespace

template <typename T>
ShadingSamples<T>::ShadingSamples(const Scene& scene, const RasterResult& raster, const Formulation& f, Jitter jitter,
                                  const std::vector<uint8_t>* only, VertexCache<T>* cache)
    : raster_(raster), mesh_(*scene.mesh), g_(f.geometry), jitter_(jitter), in_(model_inputs<T>(scene)),
      stage_(f.stage_for(scene.task)) {
    // A shader lighting in view space that leaves the light (or the camera) in
    // world space: in world terms, the uniform's value taken back through the view matrix.
    const glm::dmat4 view = scene.view_matrix();
    const glm::dmat4 world_from_view = glm::inverse(view);
    if (g_.light_in_view_space) {
        // A world-space shader that moved the light alone to view space: V L.
        const glm::dvec3 light(in_.light);
        in_.light = Vec3<T>(scene.light.type == LightType::point ? glm::dvec3(view * glm::dvec4(light, 1.0))
                                                                 : glm::dvec3(view * glm::dvec4(light, 0.0)));
    }
    if (g_.light_left_in_world) {
        const glm::dvec3 light(in_.light);
        in_.light = Vec3<T>(scene.light.type == LightType::point ? glm::dvec3(world_from_view * glm::dvec4(light, 1.0))
                                                                 : glm::dvec3(world_from_view * glm::dvec4(light, 0.0)));
    }
    // The scene's values as uploaded (cast to T), nudged in the perturbed evaluations.
    in_.light = jitter_(in_.light, 1);
    glm::dvec3 camera = scene.camera_position();
    switch (g_.camera) {
        case CameraAsWritten::position: break;
        case CameraAsWritten::world_origin: camera = glm::dvec3(0.0); break;
        case CameraAsWritten::view_translation: camera = glm::dvec3(view[3]); break;
        case CameraAsWritten::view_translation_negated: camera = -glm::dvec3(view[3]); break;
        case CameraAsWritten::left_in_world: camera = glm::dvec3(world_from_view * glm::dvec4(camera, 1.0)); break;
    }
    camera_ = jitter_(Vec3<T>(camera), 2);
    view_rotation_ = Mat3<T>(glm::mat<4, 4, T>(view));
    model_transpose_ = glm::transpose(Mat3<T>(glm::mat<4, 4, T>(scene.model_matrix())));
    model_mirrors_ = glm::determinant(glm::dmat3(scene.model_matrix())) < 0.0;
    clip_from_world_ = glm::mat<4, 4, T>(scene.projection_matrix() * view);
    viewport_ = {T(scene.width), T(scene.height)};
    towards_viewer_ = Vec3<T>(scene.camera.position - scene.camera.target);
    eye_ = Vec3<T>(scene.camera_position());
    perspective_ = scene.camera.projection == Projection::perspective;
    view_ = glm::mat<4, 4, T>(scene.view_matrix());
    // A channel's slope in the normal's angle: kd for I_d, and at most about
    // sqrt(s) for cos^s (s sin cos^(s-1), largest near 1/sqrt(s) off the peak).
    const T light = std::max({in_.light_color.x, in_.light_color.y, in_.light_color.z, T(0)});
    const T object = std::max({in_.object_color.x, in_.object_color.y, in_.object_color.z, T(0)});
    colour_per_radian_ = T(255) * light * (in_.kd * object + in_.ks * std::sqrt(std::max(in_.shininess, T(1))));
    colour_flat_ = stage_ == EvaluationStage::per_vertex && g_.colour_flat;
    evaluate_vertices(scene, cache);
    if (stage_ != EvaluationStage::per_vertex) evaluate_candidates(only, samples_, undefined_);
    else if (g_.specular_per_fragment) evaluate_candidates(only, fragment_samples_, fragment_undefined_);
}

template <typename T>
const std::vector<Vec3<T>>& ShadingSamples<T>::lighting_positions() const {
    switch (g_.position) {
        case PositionAsWritten::world: break;
        case PositionAsWritten::object: return vertices_->object;
        case PositionAsWritten::clip: return vertices_->clip;
        case PositionAsWritten::ndc: return vertices_->ndc;
    }
    return vertices_->world;
}

template <typename T>
VertexData<T> ShadingSamples<T>::transform_vertices(const Scene& scene) const {
    // The matrices as uploaded; (M^-1)^T computed in T, as the shader does.
    const glm::mat<4, 4, T> model(scene.model_matrix());
    const Mat3<T> model3(model);
    const Mat3<T> normal_matrix = glm::transpose(glm::inverse(model3));
    const glm::mat<4, 4, T> clip_from_object = clip_from_world_ * model;
    // inverse(mat3(V M)) in a view-space shader; in world terms its normal goes back through V's rotation.
    const Mat3<T> inverse_model = glm::inverse(model3);
    const Mat3<T> inverse_model_view = glm::transpose(view_rotation_) * glm::inverse(view_rotation_ * model3);
    const size_t n = mesh_.vertex_count();
    VertexData<T> v;
    v.world.resize(n);
    v.object.resize(n);
    v.clip.resize(n);
    v.ndc.resize(n);
    v.normal.assign(n, Vec3<T>(0));
    v.undefined.assign(n, 0);
    for (size_t i = 0; i < n; ++i) {
        UndefinedScope scope;
        v.object[i] = jitter_(Vec3<T>(mesh_.positions[i]), 100 + 2 * i);
        v.world[i] = Vec3<T>(model * glm::vec<4, T>(v.object[i], T(1)));
        const glm::vec<4, T> clip = clip_from_object * glm::vec<4, T>(v.object[i], T(1));
        v.clip[i] = Vec3<T>(clip);
        v.ndc[i] = Vec3<T>(clip) / clip.w;
        if (mesh_.has_normals()) {
            const Vec3<T> on = jitter_(Vec3<T>(mesh_.normals[i]), 101 + 2 * i);
            switch (g_.normal_transform) {
                case NormalTransform::inverse_transpose: v.normal[i] = world_normal(normal_matrix, on); break;
                case NormalTransform::model_matrix: v.normal[i] = model3 * on; break;
                case NormalTransform::none: v.normal[i] = on; break;
                case NormalTransform::inverse_model: v.normal[i] = inverse_model * on; break;
                case NormalTransform::inverse_model_view: v.normal[i] = inverse_model_view * on; break;
            }
        }
        if (g_.normal_in_view_space) v.normal[i] = view_rotation_ * v.normal[i];
        if (normalise_vertex_normals()) v.normal[i] = glsl_normalize(v.normal[i]);
        v.undefined[i] = scope.ops();
    }
    return v;
}

template <typename T>
void ShadingSamples<T>::evaluate_vertices(const Scene& scene, VertexCache<T>* cache) {
    const typename VertexCache<T>::Key key{g_.normal_transform, g_.normal_in_view_space, normalise_vertex_normals(),
                                           jitter_.k};
    const auto make = [&] { return transform_vertices(scene); };
    vertices_ = cache ? cache->get(key, make) : std::make_shared<const VertexData<T>>(make());
    if (stage_ != EvaluationStage::per_vertex) return;
    const size_t n = mesh_.vertex_count();
    samples_.resize(n);
    undefined_.assign(n, 0);
    for (size_t i = 0; i < n; ++i) {
        UndefinedScope scope;
        const Vec3<T> p = lighting_positions()[i];
        const Vec3<T> pv = g_.view_mixed_spaces ? Vec3<T>(view_ * glm::vec<4, T>(vertices_->world[i], T(1))) : p;
        const Vec3<T> nn = g_.renormalise_normal ? glsl_normalize(vertices_->normal[i]) : vertices_->normal[i];
        TermSample<T> s = term_sample(in_, g_, SurfacePoint<T>{p, pv, nn, camera_});
        s.n_dot_l = jitter_(s.n_dot_l, 7 * i + 1, kCosineUlps);
        s.specular_dot = jitter_(s.specular_dot, 7 * i + 2, kCosineUlps);
        samples_[i] = s;
        undefined_[i] = uint8_t(scope.ops() | vertices_->undefined[i]);
    }
}

template <typename T>
Vec3<T> ShadingSamples<T>::weights(const Candidate& c) const {
    return {jitter_(T(c.weights[0]), 10 + c.triangle), jitter_(T(c.weights[1]), 11 + c.triangle),
            jitter_(T(c.weights[2]), 12 + c.triangle)};
}

template <typename T>
Vec3<T> ShadingSamples<T>::interpolate(const std::vector<Vec3<T>>& data, uint32_t triangle, const Vec3<T>& w) const {
    const uint32_t* tri = &mesh_.indices[3 * size_t(triangle)];
    return w[0] * data[tri[0]] + w[1] * data[tri[1]] + w[2] * data[tri[2]];
}

// What cross(dFdx(p), dFdy(p)) gives a flat-shading shader: the triangle's
// geometric normal, on the side the viewer sees — or, in two mistakes, a vertex normal.
template <typename T>
Vec3<T> ShadingSamples<T>::face_normal(uint32_t triangle, const Vec3<T>& p, const Vec3<T>& smooth) const {
    const uint32_t* tri = &mesh_.indices[3 * size_t(triangle)];
    Vec3<T> n;
    switch (g_.face_normal) {
        case FaceNormal::interpolated: n = glsl_normalize(smooth); break;
        case FaceNormal::provoking_vertex: n = glsl_normalize(vertices_->normal[tri[2]]); break;
        case FaceNormal::window_derivative: n = window_face_normal(tri); break;
        case FaceNormal::normal_derivative: n = normal_derivative_face_normal(tri, p); break;
        case FaceNormal::derivative: {
            n = glsl_normalize(glm::cross(vertices_->world[tri[1]] - vertices_->world[tri[0]], vertices_->world[tri[2]] - vertices_->world[tri[0]]));
            // The side the viewer sees is geometry: the real eye, whatever camera the shader believes in.
            const Vec3<T> towards = perspective_ ? eye_ - p : towards_viewer_;
            if (glm::dot(n, towards) < T(0)) n = -n;
            // On a visible back face the handout's "orthogonal vector" may as well
            // point outwards, as the mesh's own normals do.
            if (g_.face_side == FaceSide::outward && glm::dot(n, smooth) < T(0)) n = -n;
            // The same derivatives of another space's position: view space
            // rotates the normal; object space, p = M^-1 p_world, gives
            // cross(M^-1 a, M^-1 b) = det(M^-1) M^T cross(a, b).
            if (g_.normal_in_view_space) n = view_rotation_ * n;
            if (g_.face_normal_object_space) n = glsl_normalize(model_mirrors_ ? -(model_transpose_ * n) : model_transpose_ * n);
            if (g_.face_normal_unnormalised) n *= derivative_cross_length(tri);
            break;
        }
    }
    return g_.face_side == FaceSide::flipped ? -n : n;
}

// |cross(dFdx(p), dFdy(p))|: the surface area one pixel covers, taken per
// triangle (world area over screen area in pixels; exact for an orthographic
// camera, the triangle's mean under perspective).
template <typename T>
T ShadingSamples<T>::derivative_cross_length(const uint32_t* tri) const {
    Vec3<T> screen[3];
    for (int k = 0; k < 3; ++k) {
        const glm::vec<4, T> clip = clip_from_world_ * glm::vec<4, T>(vertices_->world[tri[k]], T(1));
        screen[k] = Vec3<T>(clip.x / clip.w * T(0.5) * viewport_.x, clip.y / clip.w * T(0.5) * viewport_.y, T(0));
    }
    const T world = glm::length(glm::cross(vertices_->world[tri[1]] - vertices_->world[tri[0]], vertices_->world[tri[2]] - vertices_->world[tri[0]]));
    const T pixels = glm::length(glm::cross(screen[1] - screen[0], screen[2] - screen[0]));
    return pixels > T(0) ? world / pixels : T(0);
}

// cross(dFdx(gl_FragCoord.xyz), dFdy(gl_FragCoord.xyz)) = (-dz/dx, -dz/dy, 1):
// the normal of the triangle's plane in window coordinates (pixels, depth in
// [0, 1]), which a shader then dots with world-space vectors.
template <typename T>
Vec3<T> ShadingSamples<T>::window_face_normal(const uint32_t* tri) const {
    Vec3<T> window[3];
    for (int k = 0; k < 3; ++k) {
        const glm::vec<4, T> clip = clip_from_world_ * glm::vec<4, T>(vertices_->world[tri[k]], T(1));
        window[k] = Vec3<T>(clip.x / clip.w * T(0.5) * viewport_.x, clip.y / clip.w * T(0.5) * viewport_.y,
                            clip.z / clip.w * T(0.5) + T(0.5));
    }
    Vec3<T> n = glm::cross(window[1] - window[0], window[2] - window[0]);
    if (n.z < T(0)) n = -n;
    return glsl_normalize(n);
}

// Whether the vertex stage normalises the normal it passes on: a per-fragment
// task's variant, or the flat task's face normal taken from that varying's derivatives.
template <typename T>
bool ShadingSamples<T>::normalise_vertex_normals() const {
    if (!g_.normal_normalised_per_vertex) return false;
    return stage_ == EvaluationStage::per_fragment ||
           (stage_ == EvaluationStage::per_face && g_.face_normal == FaceNormal::normal_derivative);
}

// cross(dFdx(N), dFdy(N)) of the interpolated vertex normal N = sum w_i n_i.
// A quad's difference of a perspective-correct varying is that of its
// barycentric weights, dN = sum dw_i n_i with sum dw_i = 0, on whichever pixel
// pair the GPU differences (coarse or fine, a covered pixel or a helper past
// the edge, where the same plane equations extrapolate). So
//   cross(dN_x, dN_y) = det(dw_x, dw_y) cross(n1 - n0, n2 - n0),
// and the same determinant makes cross(dFdx(p), dFdy(p)) =
// det(dw_x, dw_y) cross(p1 - p0, p2 - p0) face the viewer: the mistake's
// normal is one direction per triangle, cross(n1 - n0, n2 - n0) on the side
// the position's cross product takes. (On a sphere, n = p / r and it is the
// right face normal; on a saddle it flips; where the normals do not vary,
// it is normalize(0).) Where the GPU's fp32 differences decide the direction
// instead (normal_derivative_turn), the triangle's pixels get kRoundingDecides.
template <typename T>
Vec3<T> ShadingSamples<T>::normal_derivative_face_normal(const uint32_t* tri, const Vec3<T>& p) const {
    const std::vector<Vec3<T>>& w = vertices_->world;
    const std::vector<Vec3<T>>& n = vertices_->normal;
    const Vec3<T> geometric = glm::cross(w[tri[1]] - w[tri[0]], w[tri[2]] - w[tri[0]]);
    const Vec3<T> towards = perspective_ ? eye_ - p : towards_viewer_;
    const Vec3<T> c = glm::cross(n[tri[1]] - n[tri[0]], n[tri[2]] - n[tri[0]]);
    if (normal_derivative_turn(tri) * colour_per_radian_ > T(kRoundingLsb)) {
        UndefinedScope::record(kRoundingDecides);
        return Vec3<T>(0, 0, 1);  // any unit vector: the pixel is not judged against it
    }
    return glsl_normalize(glm::dot(geometric, towards) < T(0) ? -c : c);
}

// About how far (radians) fp32 rounding may turn the GPU's cross(dFdx(N),
// dFdy(N)) away from its exact direction. The GPU interpolates N per pixel in
// fp32 (under perspective, N/w over 1/w), so each component of a quad's
// difference carries a few ulps of |N| of error, against differences that
// are only |n_k - n_0| over the triangle's size in pixels: the error turns
// the cross product by about delta (|dN_x| + |dN_y|) / |dN_x x dN_y|. The
// barycentric gradients are taken on screen (affine), which under perspective
// is the triangle's mean; kRoundingLsb's margin covers the difference.
template <typename T>
T ShadingSamples<T>::normal_derivative_turn(const uint32_t* tri) const {
    const std::vector<Vec3<T>>& n = vertices_->normal;
    glm::vec<2, T> screen[3];
    for (int k = 0; k < 3; ++k) {
        const glm::vec<4, T> clip = clip_from_world_ * glm::vec<4, T>(vertices_->world[tri[k]], T(1));
        if (!(clip.w > T(0))) return std::numeric_limits<T>::infinity();
        screen[k] = {clip.x / clip.w * T(0.5) * viewport_.x, clip.y / clip.w * T(0.5) * viewport_.y};
    }
    const glm::vec<2, T> e1 = screen[1] - screen[0], e2 = screen[2] - screen[0];
    const T area2 = e1.x * e2.y - e1.y * e2.x;  // twice the signed screen area, in pixels
    const Vec3<T> dn1 = n[tri[1]] - n[tri[0]], dn2 = n[tri[2]] - n[tri[0]];
    const T cross_length = glm::length(glm::cross(dn1, dn2)) / std::abs(area2);
    if (!(cross_length > T(0))) return std::numeric_limits<T>::infinity();
    // d(w1, w2)/dx and /dy of the screen-affine barycentrics.
    const Vec3<T> dx = (e2.y * dn1 - e1.y * dn2) / area2, dy = (e1.x * dn2 - e2.x * dn1) / area2;
    const T largest = std::max({glm::length(n[tri[0]]), glm::length(n[tri[1]]), glm::length(n[tri[2]])});
    const T delta = T(kInterpolationUlps) * T(std::numeric_limits<float>::epsilon()) * largest;
    return delta * (glm::length(dx) + glm::length(dy)) / cross_length;
}

template <typename T>
SurfacePoint<T> ShadingSamples<T>::fragment_point(const Candidate& c) const {
    const Vec3<T> w = weights(c);
    const Vec3<T> world = interpolate(vertices_->world, c.triangle, w);
    const Vec3<T> p = g_.position == PositionAsWritten::world ? world : interpolate(lighting_positions(), c.triangle, w);
    const Vec3<T> pv = g_.view_mixed_spaces ? Vec3<T>(view_ * glm::vec<4, T>(world, T(1))) : p;
    Vec3<T> n;
    if (stage_ == EvaluationStage::per_face) {
        const bool needs_smooth = g_.face_normal == FaceNormal::interpolated || g_.face_side == FaceSide::outward;
        n = face_normal(c.triangle, world, needs_smooth ? interpolate(vertices_->normal, c.triangle, w) : Vec3<T>(0));
    } else {
        n = interpolate(vertices_->normal, c.triangle, w);
        if (g_.renormalise_normal) n = glsl_normalize(n);
    }
    return {p, pv, n, camera_};
}

template <typename T>
void ShadingSamples<T>::evaluate_candidates(const std::vector<uint8_t>* only, std::vector<TermSample<T>>& samples,
                                            std::vector<uint8_t>& undefined) const {
    const size_t count = raster_.candidates.size();
    samples.assign(count, TermSample<T>{});
    undefined.assign(count, 0);
    parallel_for(count, kGrain, [&](size_t, size_t begin, size_t end) {
        for (size_t i = begin; i < end; ++i) {
            if (only && !only->empty() && !(*only)[i]) continue;
            UndefinedScope scope;
            TermSample<T> s = term_sample(in_, g_, fragment_point(raster_.candidates[i]));
            s.n_dot_l = jitter_(s.n_dot_l, 7 * i + 1, kCosineUlps);
            s.specular_dot = jitter_(s.specular_dot, 7 * i + 2, kCosineUlps);
            samples[i] = s;
            undefined[i] = scope.ops();
        }
    });
}

template <typename T>
typename ShadingSamples<T>::Shaded ShadingSamples<T>::shade(const Composition& c, const std::vector<uint8_t>* only) const {
    const size_t count = raster_.candidates.size();
    const bool masked = only && !only->empty();
    Shaded out;
    out.colour.assign(count, Vec3<T>(0));
    out.undefined.assign(count, 0);
    if (stage_ == EvaluationStage::per_vertex) {
        // The vertex stage composes the colour; the rasteriser interpolates it.
        const bool specular_per_fragment = !fragment_samples_.empty();
        std::vector<Vec3<T>> vertex_colour(samples_.size());
        std::vector<uint8_t> vertex_undefined(samples_.size());
        for (size_t v = 0; v < samples_.size(); ++v) {
            UndefinedScope scope;
            vertex_colour[v] = compose(in_, c, samples_[v], specular_per_fragment ? Terms::without_specular : Terms::all);
            vertex_undefined[v] = uint8_t(scope.ops() | undefined_[v]);
        }
        parallel_for(count, kGrain, [&](size_t, size_t begin, size_t end) {
            for (size_t i = begin; i < end; ++i) {
                if (masked && !(*only)[i]) continue;
                const Candidate& cand = raster_.candidates[i];
                const uint32_t* tri = &mesh_.indices[3 * size_t(cand.triangle)];
                if (colour_flat_) {
                    out.colour[i] = vertex_colour[tri[2]];
                    out.undefined[i] = vertex_undefined[tri[2]];
                } else {
                    out.colour[i] = interpolate(vertex_colour, cand.triangle, weights(cand));
                    out.undefined[i] = uint8_t(vertex_undefined[tri[0]] | vertex_undefined[tri[1]] | vertex_undefined[tri[2]]);
                }
                if (specular_per_fragment) {
                    UndefinedScope scope;
                    out.colour[i] += compose(in_, c, fragment_samples_[i], Terms::specular_only);
                    out.undefined[i] = uint8_t(out.undefined[i] | scope.ops() | fragment_undefined_[i]);
                }
            }
        });
        return out;
    }
    parallel_for(count, kGrain, [&](size_t, size_t begin, size_t end) {
        for (size_t i = begin; i < end; ++i) {
            if (masked && !(*only)[i]) continue;
            UndefinedScope scope;
            out.colour[i] = compose(in_, c, samples_[i]);
            out.undefined[i] = uint8_t(scope.ops() | undefined_[i]);
        }
    });
    return out;
}

template class ShadingSamples<float>;
template class ShadingSamples<double>;

}  // namespace glint
