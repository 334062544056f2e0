#include "project/project_case.hpp"

#include <cctype>
#include <fstream>

#include <fmt/format.h>

#include "scene/semantics.hpp"
#include "util/error.hpp"

namespace glint {
namespace {

namespace fs = std::filesystem;

// "weights[1]" -> "weights"; struct members keep their full name.
std::string base_name(const std::string& name) {
    if (name.empty() || name.back() != ']') return name;
    const auto bracket = name.rfind('[');
    return bracket == std::string::npos ? name : name.substr(0, bracket);
}

const std::string* user_spec(const BindOverrides& user, const std::string& name) {
    if (auto it = user.find(name); it != user.end()) return &it->second;
    if (auto it = user.find(base_name(name)); it != user.end()) return &it->second;
    return nullptr;
}

std::string value_text(const std::vector<double>& v) {
    std::string out;
    for (double d : v) out += fmt::format("{}{}", out.empty() ? "" : ",", d);
    return out;
}

std::string value_json(const std::vector<double>& v) { return "[" + value_text(v) + "]"; }

// The semantics that are scene parameters: a plain value of a uniform bound to
// one of these is the project's light or material, not something to warn about.
bool is_scene_parameter(std::string_view semantic) {
    for (std::string_view s : {"Light Position", "Light Direction", "Directional Light?", "Light Color", "Object Color",
                               "Ambient", "Diffuse", "Specular", "Shininess"})
        if (s == semantic) return true;
    return false;
}

// The semantic a uniform ends up bound to in the check: the user's --bind, else the contract's name.
const Semantic* bound_semantic(const ProjectUniform& u, const BindOverrides& user) {
    if (const std::string* spec = user_spec(user, u.name)) return find_semantic(*spec);
    return default_semantic_for(base_name(u.name));
}

}  // namespace

ProjectBinding bind_project(const Project& project, const BindOverrides& user) {
    ProjectBinding out;
    for (const ProjectUniform& u : project.uniforms) {
        if (user_spec(user, u.name)) continue;  // the user's --bind wins
        if (!u.attachment.empty()) {
            const Semantic* s = find_semantic(u.attachment);
            if (s && s->kind == SemanticKind::uniform) {
                out.binds[u.name] = std::string(s->name);
                out.from_project[u.name] = std::string(s->name);
            } else {
                out.warnings.push_back(fmt::format("{}: uniform {} is attached to \"{}\", which glint does not provide "
                                                   "(it renders the Model pass alone); it is not set",
                                                   project.file, u.name, u.attachment));
            }
            continue;
        }
        if (u.texture) {
            out.warnings.push_back(fmt::format("{}: uniform {} holds an uploaded image, which glint does not load",
                                               project.file, u.name));
            continue;
        }
        if (!u.value) continue;
        if (const Semantic* s = default_semantic_for(base_name(u.name))) {
            // The contract binds this name: each case's scene value wins.
            if (!is_scene_parameter(s->name))
                out.warnings.push_back(fmt::format("{}: uniform {} has a plain value, not an attachment; glint binds it "
                                                   "to \"{}\" as the contract does (attach it in ShaderLabWeb)",
                                                   project.file, u.name, s->name));
            continue;
        }
        out.binds[u.name] = value_text(*u.value);
        out.from_project[u.name] = out.binds[u.name];
    }
    for (const auto& [name, spec] : user) out.binds[name] = spec;
    return out;
}

namespace {

struct Found {
    std::optional<glm::dvec3> light_position, light_direction, light_color, object_color;
    std::optional<bool> directional;
    std::optional<double> ka, kd, ks, shininess;
};

std::string sanitise(const std::string& name) {
    std::string out;
    for (char c : fs::path(name).filename().string())
        out += std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '-' || c == '_' ? c : '_';
    if (out.empty() || out == "." || out == "..") out = "upload";
    if (fs::path(out).extension() != ".obj") out += ".obj";
    return out;
}

}  // namespace

ProjectCase project_case(const Project& project, Task task, const BindOverrides& user, const ParamOverrides& params,
                         const ProjectMeshSources& meshes) {
    ProjectCase out;
    const std::string name = "project/" + project.stem;

    // The mesh.
    CaseFile c;
    c.path = project.file;
    c.name = name;
    c.task = task;
    c.description = fmt::format("the project's own scene: camera, model and uniform values of {}", project.file);
    const std::string& mesh = project.mesh.name;
    if (project.mesh.uploaded) {
        if (project.mesh.content.empty()) {
            out.skipped = fmt::format("the uploaded mesh {} is empty", mesh);
            return out;
        }
        const fs::path file = meshes.scratch / sanitise(mesh);
        std::ofstream f(file, std::ios::binary);
        f << project.mesh.content;
        if (!f) throw InputError(fmt::format("{}: cannot write the uploaded mesh to {}", project.file, file.string()));
        c.mesh.kind = MeshKind::obj;
        c.mesh.file = fs::absolute(file).string();
    } else if (mesh == "cube") {
        c.mesh.kind = MeshKind::cube;
    } else if (mesh == "quad") {
        c.mesh.kind = MeshKind::plane;  // ShaderLabWeb's Plane: xy in [-1,1], normal +z, as glint's plane
    } else if (mesh == "teapot" || mesh == "sphere") {
        if (meshes.assets.empty()) {
            out.skipped = fmt::format("the project's mesh is ShaderLabWeb's {}.obj: say where ShaderLabWeb's "
                                      "public/assets is with --assets DIR", mesh);
            return out;
        }
        const fs::path file = meshes.assets / (mesh + ".obj");
        if (!fs::exists(file))
            throw InputError(fmt::format("{}: not found (the project's mesh {}, from --assets {})", file.string(), mesh,
                                         meshes.assets.string()));
        c.mesh.kind = MeshKind::obj;
        c.mesh.file = fs::absolute(file).string();
    } else {
        out.skipped = fmt::format("the project's mesh \"{}\" is none glint draws (teapot, sphere, cube, quad or an "
                                  "uploaded OBJ)", mesh);
        return out;
    }

    // Light and material from the uniforms' plain values.
    Found found;
    std::vector<std::string> problems;
    for (const ProjectUniform& u : project.uniforms) {
        if (!u.value || !u.attachment.empty()) continue;
        const Semantic* s = bound_semantic(u, user);
        if (!s || !is_scene_parameter(s->name)) continue;
        std::vector<double> v = *u.value;
        const size_t want = s->type == GlslType::vec3 ? 3 : 1;
        // A vec4 uniform for a vec3 quantity (a position with w = 1, a colour with alpha): its xyz.
        if (want == 3 && v.size() == 4 && vec4_w(*s)) v.resize(3);
        if (v.size() != want) {
            problems.push_back(fmt::format("uniform {} = {} does not fit \"{}\" ({})", u.name, value_json(v), s->name,
                                           glsl_type_name(s->type)));
            continue;
        }
        const auto set3 = [&](std::optional<glm::dvec3>& slot) {
            const glm::dvec3 x{v[0], v[1], v[2]};
            if (slot && *slot != x)
                problems.push_back(fmt::format("two uniforms give \"{}\" different values", s->name));
            slot = x;
        };
        const auto set1 = [&](std::optional<double>& slot) {
            if (slot && *slot != v[0]) problems.push_back(fmt::format("two uniforms give \"{}\" different values", s->name));
            slot = v[0];
        };
        const std::string_view sn = s->name;
        if (sn == "Light Position") set3(found.light_position);
        else if (sn == "Light Direction") set3(found.light_direction);
        else if (sn == "Light Color") set3(found.light_color);
        else if (sn == "Object Color") set3(found.object_color);
        else if (sn == "Directional Light?") found.directional = v[0] != 0.0;
        else if (sn == "Ambient") set1(found.ka);
        else if (sn == "Diffuse") set1(found.kd);
        else if (sn == "Specular") set1(found.ks);
        else if (sn == "Shininess") set1(found.shininess);
    }

    Scene& scene = c.scene;
    scene.name = name;
    scene.task = task;
    scene.camera = project.camera;
    scene.model = project.model;
    scene.width = 256;
    scene.height = 256;

    std::vector<std::string> missing;
    if (params.moves_light()) {
        // --param sets the light; apply_param_overrides puts it in.
    } else if (found.directional.value_or(!found.light_position && found.light_direction)) {
        if (!found.light_direction) missing.push_back("lightDirection (directionalLight is true)");
        scene.light.type = LightType::directional;
        scene.light.direction = found.light_direction.value_or(glm::dvec3(0.0));
        if (scene.light.direction == glm::dvec3(0.0) && found.light_direction)
            problems.push_back("the light direction is zero");
    } else {
        if (!found.light_position) missing.push_back("lightPosition");
        scene.light.type = LightType::point;
        scene.light.position = found.light_position.value_or(glm::dvec3(0.0));
    }
    if (found.object_color) scene.material.object_color = *found.object_color;
    else if (!params.object_color) missing.push_back("objectColor");
    const auto need3 = [&](Param p, const std::optional<glm::dvec3>& v, const std::optional<glm::dvec3>& param,
                           std::optional<glm::dvec3>& slot, const char* uniform) {
        if (!task_uses(task, p)) return;
        if (v) slot = v;
        else if (param) slot = param;
        else missing.push_back(uniform);
    };
    const auto need1 = [&](Param p, const std::optional<double>& v, const std::optional<double>& param,
                           std::optional<double>& slot, const char* uniform) {
        if (!task_uses(task, p)) return;
        if (v) slot = v;
        else if (param) slot = param;
        else missing.push_back(uniform);
    };
    need3(Param::light_color, found.light_color, params.light_color, scene.light.color, "lightColor");
    need1(Param::ka, found.ka, params.ka, scene.material.ka, "ka");
    need1(Param::kd, found.kd, params.kd, scene.material.kd, "kd");
    need1(Param::ks, found.ks, params.ks, scene.material.ks, "ks");
    need1(Param::shininess, found.shininess, params.shininess, scene.material.shininess, "shininess");

    if (!problems.empty()) {
        std::string why;
        for (const auto& p : problems) why += (why.empty() ? "" : "; ") + p;
        out.skipped = "the project's uniforms do not give its scene: " + why;
        return out;
    }
    if (!missing.empty()) {
        std::string list;
        for (const auto& m : missing) list += (list.empty() ? "" : ", ") + m;
        out.skipped = fmt::format("the project gives no value for the model's {}: name its uniforms as the contract "
                                  "does, bind them with --bind NAME=SEMANTIC, or give --param", list);
        return out;
    }

    const Camera& cam = scene.camera;
    const glm::dvec3 d = cam.position - cam.target;
    if (!(cam.near_plane > 0.0) || !(cam.far_plane > cam.near_plane)) {
        out.skipped = fmt::format("the project's camera needs 0 < nearClipping < farClipping (near {}, far {})",
                                  cam.near_plane, cam.far_plane);
        return out;
    }
    if (d == glm::dvec3(0.0) || (d.x == 0.0 && d.z == 0.0)) {
        out.skipped = "the project's camera looks along the up vector (0,1,0) or at its own position: its view matrix "
                      "is undefined";
        return out;
    }
    out.c = std::move(c);
    return out;
}

}  // namespace glint
