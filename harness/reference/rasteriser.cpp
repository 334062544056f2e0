#include "reference/rasteriser.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numeric>

#include <glm/vec3.hpp>

namespace glint {
namespace {

constexpr int kSubpixelBits = 8;
constexpr double kSubpixelScale = 1 << kSubpixelBits;
constexpr int64_t kHalfPixel = 1 << (kSubpixelBits - 1);
// After clipping at the viewport every window coordinate lies in [0, size];
// one beyond this bound (or not finite) comes from clip coordinates so large
// that clipping itself overflowed (an OBJ vertex at 1e38, a shader writing
// inf). Such a triangle is dropped, as GL leaves it undefined: snapped to
// 2^28 sub-pixels at most, the edge functions' products stay far inside int64.
constexpr double kMaxWindowCoordinate = double(1 << 20);

bool usable(const glm::dvec3& window) {
    return std::isfinite(window.x) && std::isfinite(window.y) && std::isfinite(window.z) &&
           std::fabs(window.x) <= kMaxWindowCoordinate && std::fabs(window.y) <= kMaxWindowCoordinate;
}

// ---- clipping -------------------------------------------------------------

struct ClipVertex {
    glm::dvec4 clip;
    uint32_t var;    // offset into the clip arena
    uint64_t id;     // stable identity: intersections are computed from the lower id
};

using PlaneFn = double (*)(const glm::dvec4&, double);

// Near and far planes, and the viewport's sides in x and y: llvmpipe runs with
// no guard band, so it clips at the viewport and snaps the new vertices, and
// so must we for edges near the image border to land where its edges do.
const std::array<PlaneFn, 6> kPlanes{
    [](const glm::dvec4& c, double) { return c.z + c.w; },
    [](const glm::dvec4& c, double) { return c.w - c.z; },
    [](const glm::dvec4& c, double g) { return g * c.w + c.x; },
    [](const glm::dvec4& c, double g) { return g * c.w - c.x; },
    [](const glm::dvec4& c, double g) { return g * c.w + c.y; },
    [](const glm::dvec4& c, double g) { return g * c.w - c.y; },
};

// Clipped vertices carry their barycentric coordinates in the source triangle,
// so every later stage can interpolate any per-vertex quantity it likes.
struct Clipper {
    static constexpr int k = 3;
    double guard;
    std::vector<double> arena;
    uint64_t next_id;

    std::vector<ClipVertex> clip(std::vector<ClipVertex> poly) {
        for (PlaneFn plane : kPlanes) {
            if (poly.empty()) break;
            std::vector<ClipVertex> out;
            for (size_t i = 0; i < poly.size(); ++i) {
                const ClipVertex& a = poly[i];
                const ClipVertex& b = poly[(i + 1) % poly.size()];
                const double da = plane(a.clip, guard), db = plane(b.clip, guard);
                if (da >= 0) out.push_back(a);
                if ((da >= 0) != (db >= 0)) out.push_back(intersect(a, da, b, db));
            }
            poly = std::move(out);
        }
        return poly;
    }

    ClipVertex intersect(ClipVertex a, double da, ClipVertex b, double db) {
        if (a.id > b.id) {
            std::swap(a, b);
            std::swap(da, db);
        }
        const double t = da / (da - db);
        ClipVertex v{a.clip + t * (b.clip - a.clip), uint32_t(arena.size()), next_id++};
        for (int i = 0; i < k; ++i) {
            const double va = arena[a.var + i], vb = arena[b.var + i];
            arena.push_back(va + t * (vb - va));
        }
        return v;
    }
};

// ---- screen-space triangles -----------------------------------------------

struct ScreenTriangle {
    uint32_t source;                    // input triangle
    std::array<glm::dvec3, 3> window;   // x, y in pixels; z in [0,1]
    std::array<double, 3> inv_w;
    std::array<int64_t, 3> fx, fy;      // snapped to the sub-pixel grid, counter-clockwise
    std::array<bool, 3> top_left;       // edge i runs from vertex i to vertex i+1
    std::array<double, 3> edge_length;  // in sub-pixel units
    uint32_t var;                       // 3 x 3 source barycentrics in the screen arena
};

int64_t edge_value(const ScreenTriangle& t, int e, int64_t px, int64_t py) {
    const int a = e, b = (e + 1) % 3;
    const int64_t dx = t.fx[b] - t.fx[a], dy = t.fy[b] - t.fy[a];
    return dx * (py - t.fy[a]) - dy * (px - t.fx[a]);
}

struct Fragment {
    uint32_t pixel;
    uint32_t tri;        // screen triangle
    uint32_t depth24;    // for the LESS test
    double depth;
    bool exact;          // GL's fill rule gives it the sample
    bool robust;         // inside by more than the margin on every edge
    uint8_t near_edges;  // bit e: the sample is within the margin of edge e
};

struct Setup {
    std::vector<ScreenTriangle> tris;
    std::vector<double> vars;  // screen arena
};

Setup set_up(const RasterInput& in) {
    Setup s;
    constexpr int k = Clipper::k;
    Clipper clipper{1.0, {}, 0};
    clipper.next_id = in.clip.size();
    const size_t triangles = in.indices.size() / 3;
    for (size_t t = 0; t < triangles; ++t) {
        std::vector<ClipVertex> poly;
        clipper.arena.clear();
        bool inside = true;
        for (int c = 0; c < 3; ++c) {
            const uint32_t v = in.indices[3 * t + c];
            poly.push_back({in.clip[v], uint32_t(clipper.arena.size()), v});
            for (int e = 0; e < 3; ++e) clipper.arena.push_back(e == c ? 1.0 : 0.0);
            for (PlaneFn p : kPlanes) inside = inside && p(in.clip[v], clipper.guard) >= 0;
        }
        if (!inside) poly = clipper.clip(std::move(poly));
        for (size_t f = 1; f + 1 < poly.size(); ++f) {
            const ClipVertex* v[3] = {&poly[0], &poly[f], &poly[f + 1]};
            ScreenTriangle st{};
            st.source = uint32_t(t);
            bool drawable = true;
            for (int c = 0; c < 3; ++c) {
                const glm::dvec4& p = v[c]->clip;
                const double iw = 1.0 / p.w;
                st.window[c] = {(p.x * iw + 1.0) * 0.5 * in.width, (p.y * iw + 1.0) * 0.5 * in.height,
                                (p.z * iw + 1.0) * 0.5};
                st.inv_w[c] = iw;
                drawable = drawable && usable(st.window[c]) && std::isfinite(iw);
                if (!drawable) break;
                // Round half to even (the FPU's default mode), as llvmpipe's snapping does.
                st.fx[c] = std::llrint(st.window[c].x * kSubpixelScale);
                st.fy[c] = std::llrint(st.window[c].y * kSubpixelScale);
            }
            if (!drawable) continue;
            const int64_t area = (st.fx[1] - st.fx[0]) * (st.fy[2] - st.fy[0]) -
                                 (st.fx[2] - st.fx[0]) * (st.fy[1] - st.fy[0]);
            if (area == 0) continue;  // zero area after snapping: GL draws nothing
            std::array<int, 3> order{0, 1, 2};
            if (area < 0) order = {0, 2, 1};  // both faces are drawn: orient every triangle the same way
            ScreenTriangle o = st;
            st.var = uint32_t(s.vars.size());
            for (int c = 0; c < 3; ++c) {
                o.window[c] = st.window[order[c]];
                o.inv_w[c] = st.inv_w[order[c]];
                o.fx[c] = st.fx[order[c]];
                o.fy[c] = st.fy[order[c]];
                const double* src = clipper.arena.data() + v[order[c]]->var;
                s.vars.insert(s.vars.end(), src, src + k);
            }
            o.var = st.var;
            for (int e = 0; e < 3; ++e) {
                const int b = (e + 1) % 3;
                const int64_t dx = o.fx[b] - o.fx[e], dy = o.fy[b] - o.fy[e];
                // Rows count upwards from the bottom of the framebuffer, and llvmpipe
                // calls the lower rows "top" there: an edge owns its samples if the
                // interior lies towards +x (a left edge) or, when horizontal, towards +y.
                o.top_left[e] = dy < 0 || (dy == 0 && dx > 0);
                o.edge_length[e] = std::sqrt(double(dx) * double(dx) + double(dy) * double(dy));
            }
            s.tris.push_back(o);
        }
    }
    return s;
}

// Screen-space barycentrics of the pixel centre (unsnapped positions, as
// attribute interpolation uses), then the perspective-correct weights.
std::array<double, 3> perspective_weights(const ScreenTriangle& t, double px, double py, double* depth) {
    const auto& a = t.window[0];
    const auto& b = t.window[1];
    const auto& c = t.window[2];
    const double area = (b.x - a.x) * (c.y - a.y) - (c.x - a.x) * (b.y - a.y);
    std::array<double, 3> l{1.0 / 3, 1.0 / 3, 1.0 / 3};
    if (area != 0.0) {
        l[1] = ((px - a.x) * (c.y - a.y) - (c.x - a.x) * (py - a.y)) / area;
        l[2] = ((b.x - a.x) * (py - a.y) - (px - a.x) * (b.y - a.y)) / area;
        l[0] = 1.0 - l[1] - l[2];
    }
    // Relative to vertex a: coplanar triangles then agree exactly on the depth
    // of a shared plane, so the 24-bit rounding keeps the draw order.
    if (depth) *depth = a.z + l[1] * (b.z - a.z) + l[2] * (c.z - a.z);
    const double p0 = l[0] * t.inv_w[0], p1 = l[1] * t.inv_w[1], p2 = l[2] * t.inv_w[2];
    const double sum = p0 + p1 + p2;
    return {p0 / sum, p1 / sum, p2 / sum};
}

bool has_reverse_twin(const Setup& s, const std::vector<const Fragment*>& set, const ScreenTriangle& t, int e) {
    const int b = (e + 1) % 3;
    for (const Fragment* f : set) {
        const ScreenTriangle& u = s.tris[f->tri];
        for (int g = 0; g < 3; ++g) {
            const int h = (g + 1) % 3;
            if (u.fx[g] == t.fx[b] && u.fy[g] == t.fy[b] && u.fx[h] == t.fx[e] && u.fy[h] == t.fy[e]) return true;
        }
    }
    return false;
}

// Does the union of the set certainly cover the sample? Yes when one member
// covers it with margin, or when every edge the sample is near is shared with
// another member lying on its other side (an interior edge of the surface).
bool covers(const Setup& s, const std::vector<const Fragment*>& set) {
    for (const Fragment* f : set)
        if (f->robust) return true;
    for (const Fragment* f : set) {
        const ScreenTriangle& t = s.tris[f->tri];
        for (int e = 0; e < 3; ++e)
            if ((f->near_edges >> e & 1) && !has_reverse_twin(s, set, t, e)) return false;
    }
    return true;
}

}  // namespace

RasterResult rasterise(const RasterInput& in) {
    const Setup s = set_up(in);
    const int W = in.width, H = in.height;
    constexpr int k = Clipper::k;
    const double margin = in.coverage_margin * kSubpixelScale;  // in sub-pixel units

    std::vector<Fragment> frags;
    for (uint32_t ti = 0; ti < s.tris.size(); ++ti) {
        const ScreenTriangle& t = s.tris[ti];
        const auto [minx, maxx] = std::minmax({t.fx[0], t.fx[1], t.fx[2]});
        const auto [miny, maxy] = std::minmax({t.fy[0], t.fy[1], t.fy[2]});
        const auto lo = [&](int64_t v) { return int(std::ceil((double(v) - margin - kHalfPixel) / kSubpixelScale)); };
        const auto hi = [&](int64_t v) { return int(std::floor((double(v) + margin - kHalfPixel) / kSubpixelScale)); };
        const int x0 = std::max(0, lo(minx)), x1 = std::min(W - 1, hi(maxx));
        const int y0 = std::max(0, lo(miny)), y1 = std::min(H - 1, hi(maxy));
        for (int y = y0; y <= y1; ++y) {
            const int64_t py = int64_t(y) * (1 << kSubpixelBits) + kHalfPixel;
            for (int x = x0; x <= x1; ++x) {
                const int64_t px = int64_t(x) * (1 << kSubpixelBits) + kHalfPixel;
                bool exact = true, robust = true, may = true;
                uint8_t near = 0;
                for (int e = 0; e < 3; ++e) {
                    const int64_t v = edge_value(t, e, px, py);
                    exact = exact && (v > 0 || (v == 0 && t.top_left[e]));
                    const double dist = double(v) / t.edge_length[e];
                    may = may && dist >= -margin;
                    robust = robust && dist >= margin;
                    if (std::abs(dist) < margin) near |= uint8_t(1u << e);
                }
                if (!may) continue;
                double depth = 0.0;
                perspective_weights(t, x + 0.5, y + 0.5, &depth);
                const double clamped = std::clamp(depth, 0.0, 1.0);
                const auto depth24 = uint32_t(std::llround(clamped * 16777215.0));
                // Depth LESS against the cleared 1.0: a fragment at the far end (0xFFFFFF) is never drawn.
                if (depth24 >= 16777215u) continue;
                frags.push_back({uint32_t(y * W + x), ti, depth24, depth, exact, robust, near});
            }
        }
    }

    // Group by pixel, each group in depth-test order: nearest first, earlier draw first on ties.
    std::sort(frags.begin(), frags.end(), [](const Fragment& a, const Fragment& b) {
        if (a.pixel != b.pixel) return a.pixel < b.pixel;
        if (a.depth24 != b.depth24) return a.depth24 < b.depth24;
        return a.tri < b.tri;
    });

    RasterResult r;
    r.width = W;
    r.height = H;
    r.coverage = Image<Coverage>(W, H, Coverage::none);
    r.first.assign(size_t(W) * H + 1, 0);
    r.has_winner.assign(size_t(W) * H, 0);
    r.background_possible.assign(size_t(W) * H, 1);

    std::vector<const Fragment*> set;
    size_t i = 0;
    for (uint32_t p = 0; p < uint32_t(W) * uint32_t(H); ++p) {
        r.first[p] = uint32_t(r.candidates.size());
        size_t j = i;
        while (j < frags.size() && frags[j].pixel == p) ++j;
        if (j == i) continue;
        // The sample goes to the nearest fragment that covers it (first in order).
        const Fragment* winner = nullptr;
        for (size_t f = i; f < j && !winner; ++f)
            if (frags[f].exact) winner = &frags[f];
        set.clear();
        if (winner) set.push_back(winner);
        bool covered = false;
        for (size_t f = i; f < j && !covered; ++f) {
            if (&frags[f] != winner) set.push_back(&frags[f]);
            covered = covers(s, set);
        }
        // Anything behind the point where the front surface certainly covers the sample is hidden.
        r.background_possible[p] = !covered || !winner;
        r.has_winner[p] = winner != nullptr;
        const int x = int(p % uint32_t(W)), y = int(p / uint32_t(W));
        for (const Fragment* f : set) {
            const ScreenTriangle& t = s.tris[f->tri];
            const auto w = perspective_weights(t, x + 0.5, y + 0.5, nullptr);
            Candidate c{t.source, f->depth, {}};
            for (int v = 0; v < k; ++v)
                c.weights[v] = w[0] * s.vars[t.var + v] + w[1] * s.vars[t.var + k + v] + w[2] * s.vars[t.var + 2 * k + v];
            r.candidates.push_back(c);
        }
        r.coverage.at(x, y) = set.size() == 1 && !r.background_possible[p] ? Coverage::full : Coverage::partial;
        i = j;
    }
    r.first[size_t(W) * H] = uint32_t(r.candidates.size());
    return r;
}

Image<int32_t> exact_coverage(const RasterInput& input) {
    const RasterResult r = rasterise(input);
    Image<int32_t> out(r.width, r.height, -1);
    for (size_t p = 0; p < out.size(); ++p)
        if (r.has_winner[p]) out.pixels[p] = int32_t(r.candidates[r.first[p]].triangle);
    return out;
}

}  // namespace glint
