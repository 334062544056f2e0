#include "sweep/knob.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>

#include <fmt/format.h>

#include "util/error.hpp"

namespace glint {
namespace {

constexpr size_t kMaxPoints = 1000;
constexpr const char* kKnobList = "tessellation, size, shininess, scale";

struct KnobInfo {
    Knob knob;
    std::string_view name;
    std::vector<std::string_view> aliases;
    bool integer;
    double min, max;  // inclusive
};

const std::vector<KnobInfo>& knobs() {
    static const std::vector<KnobInfo> k{
        {Knob::tessellation, "tessellation", {"segments", "subdivisions"}, true, 1, 4096},
        {Knob::image_size, "size", {"image-size", "image_size"}, true, 1, 4096},
        {Knob::shininess, "shininess", {}, false, 1e-6, 1e6},
        {Knob::scale, "scale", {}, false, 1e-6, 1e6},
    };
    return k;
}

const KnobInfo& info(Knob knob) {
    for (const auto& k : knobs())
        if (k.knob == knob) return k;
    return knobs().front();
}

std::string_view trim(std::string_view s) {
    while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
    while (!s.empty() && (s.back() == ' ' || s.back() == '\t')) s.remove_suffix(1);
    return s;
}

double parse_number(std::string_view text, std::string_view what) {
    const std::string_view t = trim(text);
    double v = 0.0;
    const auto [end, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
    if (t.empty() || ec != std::errc() || end != t.data() + t.size() || !std::isfinite(v))
        throw InputError(fmt::format("--vary: {} \"{}\" is not a number", what, text));
    return v;
}

std::vector<std::string_view> split(std::string_view s, char sep) {
    std::vector<std::string_view> out;
    for (size_t start = 0;;) {
        const size_t at = s.find(sep, start);
        out.push_back(s.substr(start, at == std::string_view::npos ? std::string_view::npos : at - start));
        if (at == std::string_view::npos) return out;
        start = at + 1;
    }
}

void check_range(const KnobInfo& k, double v) {
    if (v < k.min || v > k.max)
        throw InputError(fmt::format("--vary {}: {} is out of range ({}..{})", k.name, v, k.min, k.max));
}

std::vector<double> progression(const KnobInfo& k, std::string_view spec) {
    const auto parts = split(spec, ':');
    if (parts.size() != 3)
        throw InputError(fmt::format("--vary {}={}: a progression is FROM:TO:xFACTOR", k.name, spec));
    const double from = parse_number(parts[0], "FROM");
    const double to = parse_number(parts[1], "TO");
    std::string_view factor_text = trim(parts[2]);
    if (factor_text.empty() || (factor_text.front() != 'x' && factor_text.front() != '*'))
        throw InputError(fmt::format("--vary {}={}: the step must be a factor, written xFACTOR (e.g. x2)", k.name, spec));
    factor_text.remove_prefix(1);
    const double factor = parse_number(factor_text, "FACTOR");
    check_range(k, from);
    check_range(k, to);
    if (from > to) throw InputError(fmt::format("--vary {}={}: FROM is larger than TO", k.name, spec));
    if (!(factor > 1.0)) throw InputError(fmt::format("--vary {}={}: FACTOR must be larger than 1", k.name, spec));
    std::vector<double> out;
    for (int i = 0;; ++i) {
        double v = from * std::pow(factor, i);
        if (v > to * (1.0 + 1e-9)) break;
        if (k.integer) v = std::round(v);
        if (out.empty() || v != out.back()) out.push_back(v);
        if (out.size() > kMaxPoints)
            throw InputError(fmt::format("--vary {}={}: more than {} points", k.name, spec, kMaxPoints));
    }
    return out;
}

std::vector<double> list(const KnobInfo& k, std::string_view spec) {
    std::vector<double> out;
    for (std::string_view item : split(spec, ',')) {
        const double v = parse_number(item, "value");
        check_range(k, v);
        if (k.integer && v != std::floor(v))
            throw InputError(fmt::format("--vary {}: {} is not a whole number", k.name, trim(item)));
        if (std::find(out.begin(), out.end(), v) != out.end())
            throw InputError(fmt::format("--vary {}: {} is given twice", k.name, trim(item)));
        out.push_back(v);
    }
    if (out.size() > kMaxPoints) throw InputError(fmt::format("--vary {}: more than {} points", k.name, kMaxPoints));
    std::sort(out.begin(), out.end());
    return out;
}

}  // namespace

std::string_view knob_name(Knob knob) { return info(knob).name; }
bool knob_is_integer(Knob knob) { return info(knob).integer; }

KnobSweep parse_vary(std::string_view spec) {
    const size_t eq = spec.find('=');
    if (eq == std::string_view::npos)
        throw InputError(fmt::format("--vary {}: expected KNOB=V1,V2,... or KNOB=FROM:TO:xFACTOR (knobs: {})", spec, kKnobList));
    const std::string_view name = trim(spec.substr(0, eq));
    const std::string_view values = trim(spec.substr(eq + 1));
    const KnobInfo* k = nullptr;
    for (const auto& candidate : knobs())
        if (candidate.name == name || std::find(candidate.aliases.begin(), candidate.aliases.end(), name) != candidate.aliases.end())
            k = &candidate;
    if (!k) throw InputError(fmt::format("--vary {}: unknown knob \"{}\" (knobs: {})", spec, name, kKnobList));
    if (values.empty()) throw InputError(fmt::format("--vary {}: no values", spec));
    KnobSweep out;
    out.knob = k->knob;
    out.values = values.find(':') != std::string_view::npos ? progression(*k, values) : list(*k, values);
    return out;
}

CaseFile apply_knob(const CaseFile& base, Knob knob, double value) {
    CaseFile c = base;
    const int n = int(std::lround(value));
    switch (knob) {
        case Knob::tessellation:
            switch (c.mesh.kind) {
                case MeshKind::sphere:
                    if (n < 4) throw InputError(fmt::format("--vary tessellation: a sphere needs at least 4 segments, not {}", n));
                    c.mesh.segments = n;
                    c.mesh.rings = n / 2;
                    break;
                case MeshKind::torus:
                    if (n < 6) throw InputError(fmt::format("--vary tessellation: a torus needs at least 6 segments, not {}", n));
                    c.mesh.segments = n;
                    c.mesh.sides = n / 2;
                    break;
                case MeshKind::cube:
                case MeshKind::plane:
                    if (n > 1024) throw InputError(fmt::format("--vary tessellation: at most 1024 subdivisions, not {}", n));
                    c.mesh.subdivisions = n;
                    break;
                case MeshKind::obj:
                    throw InputError(fmt::format("--vary tessellation: case {} uses the OBJ mesh {}, which has a fixed tessellation",
                                                 c.name, c.mesh.file));
            }
            break;
        case Knob::image_size:
            c.scene.width = c.scene.height = n;
            break;
        case Knob::shininess:
            if (!c.scene.material.shininess)
                throw InputError(fmt::format("--vary shininess: case {} (task {}) has no shininess", c.name, task_info(c.task).name));
            c.scene.material.shininess = value;
            break;
        case Knob::scale:
            c.scene.model.scale = glm::dvec3(value);
            break;
    }
    return c;
}

}  // namespace glint
