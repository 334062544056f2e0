#include "case/case_file.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <set>

#include <fmt/format.h>
#include <toml++/toml.h>

#include "util/error.hpp"
#include "util/input_limits.hpp"

namespace glint {
namespace {

namespace fs = std::filesystem;

// Reads one table, remembering which keys were consumed so that a typo
// ("postion") is reported instead of silently falling back to a default.
class Reader {
public:
    Reader(const toml::table& table, std::string file, std::string prefix)
        : table_(table), file_(std::move(file)), prefix_(std::move(prefix)) {}

    [[noreturn]] void fail(const toml::node* node, const std::string& message) const {
        throw InputError(fmt::format("{}: {}", where(node), message));
    }
    // FILE:LINE of a node (of the table when null), for messages raised later.
    std::string where(const toml::node* node) const {
        const auto line = node ? node->source().begin.line : table_.source().begin.line;
        return fmt::format("{}:{}", file_, line);
    }
    std::string key_name(std::string_view key) const { return prefix_.empty() ? std::string(key) : prefix_ + "." + std::string(key); }

    const toml::node* get(std::string_view key) {
        seen_.insert(std::string(key));
        return table_.get(key);
    }
    bool has(std::string_view key) const { return table_.contains(key); }

    std::optional<double> number(std::string_view key) {
        const toml::node* n = get(key);
        if (!n) return std::nullopt;
        if (auto v = n->value<double>()) {
            if (!std::isfinite(*v)) fail(n, fmt::format("{} must be a finite number", key_name(key)));
            return *v;
        }
        fail(n, fmt::format("{} must be a number", key_name(key)));
    }
    std::optional<int> integer(std::string_view key, int min, int max) {
        const toml::node* n = get(key);
        if (!n) return std::nullopt;
        // Ask for the integer only of an integer node: toml++ converts a float
        // node (rings = 2.3e65) to int64 without a range check, which is undefined.
        if (!n->is_integer()) fail(n, fmt::format("{} must be an integer", key_name(key)));
        auto v = n->value<int64_t>();
        if (!v) fail(n, fmt::format("{} must be an integer", key_name(key)));
        if (*v < min || *v > max) fail(n, fmt::format("{} = {} is out of range [{}, {}]", key_name(key), *v, min, max));
        return int(*v);
    }
    std::optional<std::string> string(std::string_view key) {
        const toml::node* n = get(key);
        if (!n) return std::nullopt;
        if (auto v = n->value<std::string>(); v && n->is_string()) return *v;
        fail(n, fmt::format("{} must be a string", key_name(key)));
    }
    // A vec3 is [x, y, z]; `allow_scalar` also accepts one number for all three (model scale).
    std::optional<glm::dvec3> vec3(std::string_view key, bool allow_scalar = false) {
        const toml::node* n = get(key);
        if (!n) return std::nullopt;
        if (allow_scalar && n->is_number()) {
            const double v = *n->value<double>();
            if (!std::isfinite(v)) fail(n, fmt::format("{} must be a finite number", key_name(key)));
            return glm::dvec3(v);
        }
        const toml::array* a = n->as_array();
        if (!a || a->size() != 3) fail(n, fmt::format("{} must be an array of three numbers", key_name(key)));
        glm::dvec3 out;
        for (int i = 0; i < 3; ++i) {
            auto v = (*a)[size_t(i)].value<double>();
            if (!v || !std::isfinite(*v)) fail(n, fmt::format("{} must be an array of three finite numbers", key_name(key)));
            out[i] = *v;
        }
        return out;
    }
    void reject_unknown() const {
        for (const auto& [k, v] : table_) {
            if (!seen_.count(std::string(k.str())))
                fail(&v, fmt::format("unknown key {}", key_name(k.str())));
        }
    }

private:
    const toml::table& table_;
    std::string file_;
    std::string prefix_;
    std::set<std::string> seen_;
};

const toml::table* sub_table(Reader& top, const toml::table& root, std::string_view key) {
    const toml::node* n = top.get(key);
    if (!n) return nullptr;
    const toml::table* t = n->as_table();
    if (!t) top.fail(n, fmt::format("{} must be a table ([{}])", key, key));
    (void)root;
    return t;
}

void parse_mesh(Reader& r, MeshSpec& m, const fs::path& case_dir) {
    const std::string type = r.string("type").value_or("sphere");
    if (type == "sphere") m.kind = MeshKind::sphere;
    else if (type == "cube") m.kind = MeshKind::cube;
    else if (type == "plane") m.kind = MeshKind::plane;
    else if (type == "torus") m.kind = MeshKind::torus;
    else if (type == "obj") m.kind = MeshKind::obj;
    else r.fail(r.get("type"), fmt::format("mesh.type \"{}\" is not one of sphere, cube, plane, torus, obj", type));
    if (m.kind == MeshKind::sphere || m.kind == MeshKind::torus) m.segments = r.integer("segments", 3, 4096).value_or(m.segments);
    if (m.kind == MeshKind::sphere) m.rings = r.integer("rings", 2, 4096).value_or(m.rings);
    if (m.kind == MeshKind::torus) {
        m.sides = r.integer("sides", 3, 4096).value_or(m.sides);
        m.major_radius = r.number("major_radius").value_or(m.major_radius);
        m.minor_radius = r.number("minor_radius").value_or(m.minor_radius);
    }
    if (m.kind == MeshKind::cube || m.kind == MeshKind::plane) m.subdivisions = r.integer("subdivisions", 1, 1024).value_or(1);
    if (m.kind == MeshKind::obj) {
        auto file = r.string("file");
        if (!file) r.fail(nullptr, "an obj mesh needs mesh.file (a file name looked up in --meshes DIR, or ./relative)");
        // "./x.obj" and "../x.obj" are files glint ships, relative to the case file.
        m.bundled = file->rfind("./", 0) == 0 || file->rfind("../", 0) == 0;
        m.file = m.bundled ? (case_dir / *file).lexically_normal().string() : *file;
        m.declared_at = r.where(r.get("file"));
    }
}

void parse_camera(Reader& r, Camera& c) {
    c.position = r.vec3("position").value_or(c.position);
    c.target = r.vec3("target").value_or(c.target);
    c.near_plane = r.number("near").value_or(c.near_plane);
    c.far_plane = r.number("far").value_or(c.far_plane);
    const std::string projection = r.string("projection").value_or("perspective");
    if (projection == "perspective") c.projection = Projection::perspective;
    else if (projection == "orthographic") c.projection = Projection::orthographic;
    else r.fail(r.get("projection"), fmt::format("camera.projection \"{}\" is not perspective or orthographic", projection));
    if (c.projection == Projection::perspective) c.perspective_fov_deg = r.number("fov").value_or(c.perspective_fov_deg);
    else c.orthographic_fov = r.number("height").value_or(c.orthographic_fov);
    if (!(c.near_plane > 0.0) || !(c.far_plane > c.near_plane))
        r.fail(nullptr, fmt::format("camera needs 0 < near < far (near = {}, far = {})", c.near_plane, c.far_plane));
    const glm::dvec3 d = c.position - c.target;
    if (d == glm::dvec3(0.0) || (d.x == 0.0 && d.z == 0.0))
        r.fail(nullptr, "camera.position - camera.target must not be zero or parallel to the up vector (0,1,0)");
}

void parse_light(Reader& r, Light& l, Task task) {
    const std::string type = r.string("type").value_or("point");
    if (type == "point") {
        l.type = LightType::point;
        auto p = r.vec3("position");
        if (!p) r.fail(nullptr, "a point light needs light.position");
        l.position = *p;
    } else if (type == "directional") {
        l.type = LightType::directional;
        auto d = r.vec3("direction");
        if (!d) r.fail(nullptr, "a directional light needs light.direction (the vector towards the light)");
        if (*d == glm::dvec3(0.0)) r.fail(r.get("direction"), "light.direction must not be zero");
        l.direction = *d;
    } else {
        r.fail(r.get("type"), fmt::format("light.type \"{}\" is not point or directional", type));
    }
    if (task_uses(task, Param::light_color)) l.color = r.vec3("color").value_or(glm::dvec3(1.0));
}

void parse_material(Reader& r, Material& m, Task task) {
    m.object_color = r.vec3("object_color").value_or(m.object_color);
    struct Optional { Param param; std::string_view key; std::optional<double>& slot; double fallback; };
    Optional params[] = {{Param::ka, "ka", m.ka, 0.1}, {Param::kd, "kd", m.kd, 0.9},
                         {Param::ks, "ks", m.ks, 0.5}, {Param::shininess, "shininess", m.shininess, 32.0}};
    for (auto& p : params)
        if (task_uses(task, p.param)) p.slot = r.number(p.key).value_or(p.fallback);
}

// Parameters the task's model never reads are an error, not silently ignored:
// a case that sets ks for Lambert does not test what its author thinks.
void reject_unused(Reader& r, const toml::table* t, std::string_view table, Task task,
                   std::initializer_list<std::pair<std::string_view, Param>> keys) {
    if (!t) return;
    for (auto [key, param] : keys)
        if (t->contains(key) && !task_uses(task, param))
            r.fail(t->get(key), fmt::format("{}.{}: task {} does not use it", table, key, task_info(task).name));
}

}  // namespace

CaseFile parse_case_file(const fs::path& path, const fs::path& cases_root) {
    return parse_case_text(read_capped_file(path, kMaxCaseBytes, "case file"), path, cases_root);
}

CaseFile parse_case_text(std::string_view text, const fs::path& path, const fs::path& cases_root) {
    const std::string file = path.string();
    toml::table root;
    try {
        root = toml::parse(text, file);
    } catch (const toml::parse_error& e) {
        throw InputError(fmt::format("{}:{}: {}", file, e.source().begin.line, e.description()));
    }
    CaseFile c;
    c.path = path;
    std::error_code ec;
    fs::path rel = fs::relative(path, cases_root, ec);
    c.name = (!ec && !rel.empty() && *rel.begin() != "..") ? rel.replace_extension().generic_string()
                                                            : path.stem().string();
    Reader top(root, file, "");
    const auto task_name = top.string("task");
    if (!task_name) top.fail(nullptr, "missing key task (one of lambert, gouraud, phong, blinn-phong, flat)");
    const auto task = parse_task(*task_name);
    if (!task) top.fail(top.get("task"), fmt::format("unknown task \"{}\"", *task_name));
    c.task = *task;
    c.scene.task = *task;
    c.scene.name = c.name;
    c.description = top.string("description").value_or("");

    const toml::table* light = sub_table(top, root, "light");
    const toml::table* material = sub_table(top, root, "material");
    if (light) reject_unused(top, light, "light", c.task, {{"color", Param::light_color}});
    if (material)
        reject_unused(top, material, "material", c.task,
                      {{"ka", Param::ka}, {"kd", Param::kd}, {"ks", Param::ks}, {"shininess", Param::shininess}});

    if (const toml::table* t = sub_table(top, root, "mesh")) {
        Reader r(*t, file, "mesh");
        parse_mesh(r, c.mesh, path.parent_path());
        r.reject_unknown();
    }
    if (const toml::table* t = sub_table(top, root, "model")) {
        Reader r(*t, file, "model");
        c.scene.model.position = r.vec3("position").value_or(c.scene.model.position);
        c.scene.model.rotation_axis = r.vec3("rotation_axis").value_or(c.scene.model.rotation_axis);
        c.scene.model.rotation_angle_deg = r.number("rotation_angle").value_or(0.0);
        c.scene.model.scale = r.vec3("scale", true).value_or(c.scene.model.scale);
        r.reject_unknown();
    }
    if (const toml::table* t = sub_table(top, root, "camera")) {
        Reader r(*t, file, "camera");
        parse_camera(r, c.scene.camera);
        r.reject_unknown();
    }
    if (!light) top.fail(nullptr, "missing table [light]");
    {
        Reader r(*light, file, "light");
        parse_light(r, c.scene.light, c.task);
        r.reject_unknown();
    }
    {
        static const toml::table empty;
        Reader r(material ? *material : empty, file, "material");
        parse_material(r, c.scene.material, c.task);
        r.reject_unknown();
    }
    if (const toml::table* t = sub_table(top, root, "image")) {
        Reader r(*t, file, "image");
        c.scene.width = r.integer("width", 1, 4096).value_or(c.scene.width);
        c.scene.height = r.integer("height", 1, 4096).value_or(c.scene.height);
        r.reject_unknown();
    }
    if (const toml::table* t = sub_table(top, root, "tolerance")) {
        Reader r(*t, file, "tolerance");
        c.tolerance.lsb = r.number("lsb").value_or(c.tolerance.lsb);
        c.tolerance.max_failing_pixels = r.integer("max_failing_pixels", 0, 1 << 24).value_or(0);
        c.tolerance.coverage_margin = r.number("coverage_margin").value_or(c.tolerance.coverage_margin);
        if (c.tolerance.lsb < 0.0 || c.tolerance.coverage_margin < 0.0 || c.tolerance.coverage_margin > 0.5)
            r.fail(nullptr, "tolerance.lsb must be >= 0 and tolerance.coverage_margin in [0, 0.5]");
        r.reject_unknown();
    }
    top.reject_unknown();
    return c;
}

std::vector<CaseFile> load_cases(const fs::path& dir, const fs::path& cases_root) {
    if (!fs::is_directory(dir)) throw InputError(fmt::format("{}: not a directory of case files", dir.string()));
    std::vector<fs::path> files;
    for (const auto& e : fs::recursive_directory_iterator(dir))
        if (e.is_regular_file() && e.path().extension() == ".toml") files.push_back(e.path());
    std::sort(files.begin(), files.end());
    std::vector<CaseFile> out;
    for (const auto& f : files) out.push_back(parse_case_file(f, cases_root.empty() ? dir : cases_root));
    return out;
}

}  // namespace glint
