#include "reference/rasteriser.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numeric>
#include <utility>

#include <glm/vec3.hpp>

#include "util/parallel.hpp"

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
    double depth;
    uint32_t pixel;
    uint32_t tri;        // screen triangle
    uint32_t depth24;    // for the LESS test
    bool exact;          // GL's fill rule gives it the sample
    bool robust;         // inside by more than the margin on every edge
    uint8_t near_edges;  // bit e: the sample is within the margin of edge e
};
struct Setup {
    std::vector<ScreenTriangle> tris;
    std::vector<double> vars;  // screen arena
};

// A clip-space vertex in window coordinates, snapped to the sub-pixel grid.
struct Projected {
    glm::dvec3 window;  // x, y in pixels; z in [0,1]
    double inv_w = 0.0;
    int64_t fx = 0, fy = 0;
    bool drawable = false;
};

Projected project(const glm::dvec4& p, int width, int height) {
    Projected v;
    const double iw = 1.0 / p.w;
    v.window = {(p.x * iw + 1.0) * 0.5 * width, (p.y * iw + 1.0) * 0.5 * height, (p.z * iw + 1.0) * 0.5};
    v.inv_w = iw;
    v.drawable = usable(v.window) && std::isfinite(iw);
    if (!v.drawable) return v;
    // Round half to even (the FPU's default mode), as llvmpipe's snapping does.
    v.fx = std::llrint(v.window.x * kSubpixelScale);
    v.fy = std::llrint(v.window.y * kSubpixelScale);
    return v;
}

bool inside_view_volume(const glm::dvec4& c) {
    for (PlaneFn p : kPlanes)
        if (!(p(c, 1.0) >= 0)) return false;
    return true;
}

// One screen triangle from three projected vertices and their barycentrics in
// the source triangle (3 x k values each), unless GL draws nothing of it.
void add_triangle(Setup& s, uint32_t source, const std::array<const Projected*, 3>& v,
                  const std::array<const double*, 3>& vars) {
    constexpr int k = Clipper::k;
    if (!v[0]->drawable || !v[1]->drawable || !v[2]->drawable) return;
    const int64_t area = (v[1]->fx - v[0]->fx) * (v[2]->fy - v[0]->fy) - (v[2]->fx - v[0]->fx) * (v[1]->fy - v[0]->fy);
    if (area == 0) return;  // zero area after snapping: GL draws nothing
    std::array<int, 3> order{0, 1, 2};
    if (area < 0) order = {0, 2, 1};  // both faces are drawn: orient every triangle the same way
    ScreenTriangle o{};
    o.source = source;
    o.var = uint32_t(s.vars.size());
    for (int c = 0; c < 3; ++c) {
        const Projected& pv = *v[order[c]];
        o.window[c] = pv.window;
        o.inv_w[c] = pv.inv_w;
        o.fx[c] = pv.fx;
        o.fy[c] = pv.fy;
        s.vars.insert(s.vars.end(), vars[order[c]], vars[order[c]] + k);
    }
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

// Every triangle of the input, given its vertices projected where they lie
// inside the view volume; the others are clipped here.
void set_up_triangles(const RasterInput& in, const std::vector<Projected>& projected, const std::vector<uint8_t>& inside,
                      Setup& s) {
    static constexpr double kCorner[3][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    Clipper clipper{1.0, {}, 0};
    clipper.next_id = in.clip.size();
    s.tris.clear();
    s.vars.clear();
    const size_t triangles = in.indices.size() / 3;
    s.tris.reserve(triangles);
    s.vars.reserve(triangles * 3 * Clipper::k);
    std::vector<ClipVertex> poly;
    std::vector<Projected> clipped;
    for (size_t t = 0; t < triangles; ++t) {
        const uint32_t* idx = &in.indices[3 * t];
        if (inside[idx[0]] && inside[idx[1]] && inside[idx[2]]) {
            add_triangle(s, uint32_t(t), {&projected[idx[0]], &projected[idx[1]], &projected[idx[2]]},
                         {kCorner[0], kCorner[1], kCorner[2]});
            continue;
        }
        poly.clear();
        clipper.arena.clear();
        for (int c = 0; c < 3; ++c) {
            poly.push_back({in.clip[idx[c]], uint32_t(clipper.arena.size()), idx[c]});
            clipper.arena.insert(clipper.arena.end(), kCorner[c], kCorner[c] + 3);
        }
        poly = clipper.clip(std::move(poly));
        clipped.clear();
        for (const ClipVertex& v : poly) clipped.push_back(project(v.clip, in.width, in.height));
        for (size_t f = 1; f + 1 < poly.size(); ++f)
            add_triangle(s, uint32_t(t), {&clipped[0], &clipped[f], &clipped[f + 1]},
                         {clipper.arena.data() + poly[0].var, clipper.arena.data() + poly[f].var,
                          clipper.arena.data() + poly[f + 1].var});
    }
}

// The set-up's arrays, kept per thread from case to case as the scan's are:
// a mesh of 6000 triangles sets up 1.5 MB, and a fresh page costs as much as
// scanning a few hundred fragments (about 12 µs on the project's VMs).
struct SetupScratch {
    std::vector<Projected> projected;
    std::vector<uint8_t> inside;
    Setup setup;
};

// Valid until the calling thread sets up again. The triangles are set up on
// one thread: split, their parts would need merging into a second copy, whose
// fresh pages cost more than the split saves.
const Setup& set_up(const RasterInput& in) {
    thread_local SetupScratch scratch;
    SetupScratch& w = scratch;  // the loop's threads reach it through this (by name, each would see its own)
    // Most triangles lie inside the view volume: their vertices are projected
    // once each, however many triangles share them.
    const size_t vertices = in.clip.size();
    w.projected.resize(vertices);
    w.inside.resize(vertices);
    parallel_for(vertices, 4096, [&](size_t, size_t begin, size_t end) {
        for (size_t v = begin; v < end; ++v) {
            w.inside[v] = inside_view_volume(in.clip[v]);
            if (w.inside[v]) w.projected[v] = project(in.clip[v], in.width, in.height);
        }
    });
    set_up_triangles(in, w.projected, w.inside, w.setup);
    return w.setup;
}

// Screen-space barycentrics of the pixel centre (unsnapped positions, as
// attribute interpolation uses), then the perspective-correct weights.
std::array<double, 3> perspective_weights(const ScreenTriangle& t, double px, double py) {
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


// Every fragment of one triangle that a rasteriser within the margin could
// produce, in scan order. The edge functions step exactly, in integers, as the
// snapped edges GL's fill rule is defined on.
// The first and last pixel centre within the margin of [lo, hi] (sub-pixel units) along one axis.
int first_centre(int64_t v, double margin) { return int(std::ceil((double(v) - margin - kHalfPixel) / kSubpixelScale)); }
int last_centre(int64_t v, double margin) { return int(std::floor((double(v) + margin - kHalfPixel) / kSubpixelScale)); }

// The rows a triangle's fragments may lie on, before clamping to the image.
std::pair<int, int> triangle_rows(const ScreenTriangle& t, double margin) {
    const auto [miny, maxy] = std::minmax({t.fy[0], t.fy[1], t.fy[2]});
    return {first_centre(miny, margin), last_centre(maxy, margin)};
}

void scan_triangle(const ScreenTriangle& t, uint32_t ti, int W, int row_begin, int row_end, double margin,
                   std::vector<Fragment>& frags) {
    const auto [minx, maxx] = std::minmax({t.fx[0], t.fx[1], t.fx[2]});
    const auto [rows_lo, rows_hi] = triangle_rows(t, margin);
    const int x0 = std::max(0, first_centre(minx, margin)), x1 = std::min(W - 1, last_centre(maxx, margin));
    const int y0 = std::max(row_begin, rows_lo), y1 = std::min(row_end - 1, rows_hi);
    if (x0 > x1 || y0 > y1) return;
    constexpr int64_t kStep = 1 << kSubpixelBits;
    std::array<int64_t, 3> dx{}, dy{};
    for (int e = 0; e < 3; ++e) {
        const int b = (e + 1) % 3;
        dx[e] = t.fx[b] - t.fx[e];
        dy[e] = t.fy[b] - t.fy[e];
    }
    // The margin as an edge-function value: the signed distance v / |edge| is
    // within the margin where |v| < margin |edge|.
    std::array<double, 3> reach{};
    for (int e = 0; e < 3; ++e) reach[e] = margin * t.edge_length[e];
    // Window depth, a plane over the pixel centres, in the screen-space
    // barycentrics perspective_weights uses (the area's reciprocal taken once).
    // Relative to vertex a: coplanar triangles then agree exactly on the depth
    // of a shared plane, so the 24-bit rounding keeps the draw order.
    const auto& a = t.window[0];
    const auto& b = t.window[1];
    const auto& c = t.window[2];
    const double area = (b.x - a.x) * (c.y - a.y) - (c.x - a.x) * (b.y - a.y);
    const double inv_area = area != 0.0 ? 1.0 / area : 0.0;
    const auto depth_at = [&](double px, double py) {
        if (area == 0.0) return a.z + (b.z - a.z) / 3.0 + (c.z - a.z) / 3.0;
        const double l1 = ((px - a.x) * (c.y - a.y) - (c.x - a.x) * (py - a.y)) * inv_area;
        const double l2 = ((b.x - a.x) * (py - a.y) - (px - a.x) * (b.y - a.y)) * inv_area;
        return a.z + l1 * (b.z - a.z) + l2 * (c.z - a.z);
    };
    const int64_t px0 = int64_t(x0) * kStep + kHalfPixel;
    const double width = double(x1 - x0) + 1.0;
    for (int y = y0; y <= y1; ++y) {
        const int64_t py = int64_t(y) * kStep + kHalfPixel;
        std::array<int64_t, 3> v;
        for (int e = 0; e < 3; ++e) v[e] = edge_value(t, e, px0, py);
        // The row's span where every edge may reach the sample: v_e falls by
        // dy_e per sub-pixel along x. Widened by a pixel against rounding; the
        // test below stays exact.
        int xa = x0, xb = x1;
        for (int e = 0; e < 3; ++e) {
            const double step = -double(dy[e]) * double(kStep);  // change of v_e per pixel
            const double need = -reach[e] - double(v[e]);        // what v_e must gain from x0
            if (step == 0.0) {
                if (need > 0.0) xb = x0 - 1;
            } else if (step > 0.0) {  // x - x0 >= need / step
                xa = std::max(xa, x0 + int(std::clamp(std::floor(need / step) - 1.0, -1.0, width)));
            } else {  // x - x0 <= need / step
                xb = std::min(xb, x0 + int(std::clamp(std::ceil(need / step) + 1.0, -1.0, width)));
            }
        }
        if (xa > xb) continue;
        for (int e = 0; e < 3; ++e) v[e] -= dy[e] * kStep * (xa - x0);
        for (int x = xa; x <= xb; ++x, v[0] -= dy[0] * kStep, v[1] -= dy[1] * kStep, v[2] -= dy[2] * kStep) {
            bool exact = true, robust = true, may = true;
            uint8_t near = 0;
            for (int e = 0; e < 3 && may; ++e) {
                exact = exact && (v[e] > 0 || (v[e] == 0 && t.top_left[e]));
                const double d = double(v[e]);
                may = d >= -reach[e];
                robust = robust && d >= reach[e];
                if (std::abs(d) < reach[e]) near |= uint8_t(1u << e);
            }
            if (!may) continue;
            const double depth = depth_at(x + 0.5, y + 0.5);
            // llround for the non-negative: the nearest integer, halves away from zero.
            const double scaled = std::clamp(depth, 0.0, 1.0) * 16777215.0;
            auto depth24 = uint32_t(scaled);
            if (scaled - double(depth24) >= 0.5) ++depth24;
            // Depth LESS against the cleared 1.0: a fragment at the far end (0xFFFFFF) is never drawn.
            if (depth24 >= 16777215u) continue;
            frags.push_back({depth, uint32_t(y * W + x), ti, depth24, exact, robust, near});
        }
    }
}

// Working memory of the rasteriser, kept per thread from case to case: a
// case's fragments run to megabytes, and allocating them afresh each time
// costs more than scanning them.
struct Scratch {
    std::vector<Fragment> frags;
    std::vector<uint32_t> end;    // per pixel: one past its last fragment in `order`
    std::vector<uint32_t> order;  // fragment indices grouped by pixel
    std::vector<const Fragment*> set, group;
    // A pixel's fragments with their depth beside them: the depth sort then
    // reads this array alone, not each fragment through its pointer (those
    // loads were about 12 % of the rasteriser's samples, docs/performance.md).
    std::vector<std::pair<uint32_t, const Fragment*>> keyed;
    std::vector<std::vector<uint32_t>> tiles;  // per tile of rows: the triangles reaching it, in draw order
};

// Rows [row_begin, row_end) from the fragments of those rows, in draw order:
// per pixel its candidates, appended to `candidates`, its coverage class and
// whether it has a winner or may stay background.
void resolve_rows(const Setup& s, int W, int row_begin, int row_end, Scratch& scratch, RasterResult& r,
                  std::vector<Candidate>& candidates) {
    constexpr int k = Clipper::k;
    const size_t band_first = size_t(row_begin) * size_t(W);
    const size_t band_pixels = size_t(row_end - row_begin) * size_t(W);
    std::vector<Fragment>& frags = scratch.frags;

    // Group by pixel (a counting sort: the fragments of a pixel keep their draw
    // order), then each group in depth-test order: nearest first, earlier draw first on ties.
    std::vector<uint32_t>& end = scratch.end;
    end.assign(band_pixels, 0);
    for (const Fragment& f : frags) ++end[f.pixel - band_first];
    for (size_t p = 1; p < band_pixels; ++p) end[p] += end[p - 1];
    std::vector<uint32_t>& order = scratch.order;
    order.resize(frags.size());
    for (size_t f = frags.size(); f-- > 0;) order[--end[frags[f].pixel - band_first]] = uint32_t(f);
    // `end` now holds each pixel's first index; one past the last is the next pixel's first.

    std::vector<const Fragment*>& set = scratch.set;
    std::vector<const Fragment*>& group = scratch.group;
    for (size_t q = 0; q < band_pixels; ++q) {
        const size_t p = band_first + q;
        r.first[p] = uint32_t(candidates.size());
        const uint32_t i = end[q], j = q + 1 < band_pixels ? end[q + 1] : uint32_t(frags.size());
        if (j == i) continue;
        group.clear();
        if (j - i == 1) {
            group.push_back(&frags[order[i]]);  // one fragment: nothing to sort
        } else {
            std::vector<std::pair<uint32_t, const Fragment*>>& keyed = scratch.keyed;
            keyed.clear();
            for (uint32_t f = i; f < j; ++f) keyed.emplace_back(frags[order[f]].depth24, &frags[order[f]]);
            // Insertion sort: a handful per pixel, and stable, as draw order breaks ties.
            for (size_t a = 1; a < keyed.size(); ++a)
                for (size_t b = a; b > 0 && keyed[b].first < keyed[b - 1].first; --b) std::swap(keyed[b], keyed[b - 1]);
            for (const auto& k : keyed) group.push_back(k.second);
        }
        // The sample goes to the nearest fragment that covers it (first in order).
        const Fragment* winner = nullptr;
        for (const Fragment* f : group)
            if (f->exact) {
                winner = f;
                break;
            }
        set.clear();
        if (winner) set.push_back(winner);
        bool covered = false;
        for (size_t f = 0; f < group.size() && !covered; ++f) {
            if (group[f] != winner) set.push_back(group[f]);
            covered = covers(s, set);
        }
        // Anything behind the point where the front surface certainly covers the sample is hidden.
        r.background_possible[p] = !covered || !winner;
        r.has_winner[p] = winner != nullptr;
        const int x = int(p % size_t(W)), y = int(p / size_t(W));
        for (const Fragment* f : set) {
            const ScreenTriangle& t = s.tris[f->tri];
            const auto w = perspective_weights(t, x + 0.5, y + 0.5);
            Candidate c{t.source, f->depth, {}};
            for (int v = 0; v < k; ++v)
                c.weights[v] = w[0] * s.vars[t.var + v] + w[1] * s.vars[t.var + k + v] + w[2] * s.vars[t.var + 2 * k + v];
            candidates.push_back(c);
        }
        r.coverage.pixels[p] = set.size() == 1 && !r.background_possible[p] ? Coverage::full : Coverage::partial;
    }
}

// Rows [row_begin, row_end) of the result, a tile of rows at a time (the
// candidates appended to `candidates` in pixel order, first[] relative to the
// band's first candidate). A pixel's candidates depend only on the fragments
// at that pixel, in draw order, so tiling changes nothing in the result.
//
// Tiles of RasterInput::tile_pixels: a tile's fragments (40 bytes each, one or
// two per pixel) then stay in the cache while they are grouped by pixel and
// depth-sorted. Scanned all at once, a 512² image's fragments run to 10 MB and
// every pixel's group missed the cache: a seventh of the rasteriser's time went
// to the insertion sort's loads alone (docs/performance.md).
void rasterise_rows(const Setup& s, int W, int row_begin, int row_end, double margin, size_t tile_pixels,
                    RasterResult& r, std::vector<Candidate>& candidates) {
    thread_local Scratch scratch;
    const int tile_rows = int(std::clamp<size_t>(tile_pixels / size_t(std::max(W, 1)), 1, size_t(std::max(row_end - row_begin, 1))));
    const auto tiles = size_t((row_end - row_begin + tile_rows - 1) / tile_rows);
    // Each triangle binned into the tiles its rows reach, in draw order.
    scratch.tiles.resize(std::max(tiles, scratch.tiles.size()));
    for (size_t i = 0; i < tiles; ++i) scratch.tiles[i].clear();
    for (uint32_t ti = 0; ti < s.tris.size(); ++ti) {
        const auto [lo, hi] = triangle_rows(s.tris[ti], margin);
        const int y0 = std::max(row_begin, lo), y1 = std::min(row_end - 1, hi);
        if (y0 > y1) continue;
        for (int tile = (y0 - row_begin) / tile_rows; tile <= (y1 - row_begin) / tile_rows; ++tile)
            scratch.tiles[size_t(tile)].push_back(ti);
    }
    for (size_t tile = 0; tile < tiles; ++tile) {
        const int y0 = row_begin + int(tile) * tile_rows, y1 = std::min(row_end, y0 + tile_rows);
        scratch.frags.clear();
        for (uint32_t ti : scratch.tiles[tile]) scan_triangle(s.tris[ti], ti, W, y0, y1, margin, scratch.frags);
        resolve_rows(s, W, y0, y1, scratch, r, candidates);
    }
}

}  // namespace

RasterResult rasterise(const RasterInput& in) {
    const Setup& s = set_up(in);
    const int W = in.width, H = in.height;
    const size_t pixels = size_t(W) * size_t(H);
    const double margin = in.coverage_margin * kSubpixelScale;  // in sub-pixel units

    RasterResult r;
    r.width = W;
    r.height = H;
    r.coverage = Image<Coverage>(W, H, Coverage::none);
    r.first.assign(pixels + 1, 0);
    r.has_winner.assign(pixels, 0);
    r.background_possible.assign(pixels, 1);

    // Bands of rows, each scanning every triangle that reaches it: a pixel's
    // candidates depend only on the fragments at that pixel.
    constexpr size_t kMinRows = 16;
    const size_t bands = parallel_chunks(size_t(H), kMinRows);
    // Kept from case to case, as the scratch is: the bands' candidates are copied out.
    // (The loop's threads reach it through this reference: by name, each would see its own.)
    thread_local std::vector<std::vector<Candidate>> kept_candidates;
    std::vector<std::vector<Candidate>>& band_candidates = kept_candidates;
    band_candidates.resize(std::max(bands, band_candidates.size()));
    for (size_t b = 0; b < bands; ++b) band_candidates[b].clear();
    parallel_for(size_t(H), kMinRows, [&](size_t band, size_t y0, size_t y1) {
        rasterise_rows(s, W, int(y0), int(y1), margin, in.tile_pixels, r, band_candidates[band]);
    });
    size_t total = 0;
    for (size_t b = 0; b < bands; ++b) total += band_candidates[b].size();
    r.candidates.reserve(total);
    for (size_t b = 0; b < bands; ++b) {
        // Band b is parallel_for's chunk b: rows [H b / bands, H (b + 1) / bands).
        const auto offset = uint32_t(r.candidates.size());
        const size_t first_row = size_t(H) * b / bands, end_row = size_t(H) * (b + 1) / bands;
        if (offset > 0)
            for (size_t p = first_row * size_t(W); p < end_row * size_t(W); ++p) r.first[p] += offset;
        r.candidates.insert(r.candidates.end(), band_candidates[b].begin(), band_candidates[b].end());
    }
    r.first[pixels] = uint32_t(r.candidates.size());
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
