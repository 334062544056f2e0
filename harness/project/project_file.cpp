#include "project/project_file.hpp"

#include <algorithm>
#include <cctype>
#include <fstream>
#include <sstream>

#include <fmt/format.h>
#include <nlohmann/json.hpp>
#include <zip.h>

#include "project/json_guard.hpp"
#include "util/error.hpp"
#include "util/input_limits.hpp"

namespace glint {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

// Messages name the file and the JSON path of what is wrong.
struct Where {
    const std::string& file;
    [[noreturn]] void fail(const std::string& path, const std::string& message) const {
        throw InputError(fmt::format("{}: {}: {}", file, path, message));
    }
};

std::string join(const std::string& path, const char* key) { return path.empty() ? key : path + "." + key; }

std::optional<double> as_number(const json& v) {
    if (v.is_number()) return v.get<double>();
    if (v.is_boolean()) return v.get<bool>() ? 1.0 : 0.0;
    // ShaderLabWeb's inputs hold text; a state edited by hand may keep it.
    if (v.is_string()) {
        const std::string s = v.get<std::string>();
        try {
            size_t used = 0;
            const double d = std::stod(s, &used);
            if (used == s.size()) return d;
        } catch (const std::exception&) {
        }
    }
    return std::nullopt;
}

double number_at(const Where& w, const json& obj, const std::string& path, const char* key, double fallback) {
    if (!obj.contains(key) || obj[key].is_null()) return fallback;
    const json& v = obj[key];
    // A scalar is stored as [x] by the uniform controls; accept that here too.
    if (v.is_array() && v.size() == 1)
        if (auto d = as_number(v[0])) return *d;
    if (auto d = as_number(v)) return *d;
    w.fail(join(path, key), fmt::format("expected a number, got {}", v.dump()));
}

glm::dvec3 vec3_at(const Where& w, const json& obj, const std::string& path, const char* key, glm::dvec3 fallback) {
    if (!obj.contains(key) || obj[key].is_null()) return fallback;
    const json& v = obj[key];
    if (v.is_array() && v.size() == 3) {
        glm::dvec3 out;
        bool ok = true;
        for (int i = 0; i < 3; ++i) {
            auto d = as_number(v[size_t(i)]);
            ok = ok && d.has_value();
            if (d) out[i] = *d;
        }
        if (ok) return out;
    }
    w.fail(join(path, key), fmt::format("expected an array of three numbers, got {}", v.dump()));
}

std::string string_at(const Where& w, const json& obj, const std::string& path, const char* key, std::string fallback) {
    if (!obj.contains(key) || obj[key].is_null()) return fallback;
    if (!obj[key].is_string()) w.fail(join(path, key), fmt::format("expected a string, got {}", obj[key].dump()));
    return obj[key].get<std::string>();
}

const json* object_at(const Where& w, const json& obj, const std::string& path, const char* key) {
    if (!obj.contains(key) || obj[key].is_null()) return nullptr;
    if (!obj[key].is_object()) w.fail(join(path, key), fmt::format("expected an object, got {}", obj[key].dump()));
    return &obj[key];
}

// ShaderLabWeb's own renames: the legacy pass names, and "Camera Matrix".
std::string migrate_attachment(std::string a, bool legacy) {
    if (legacy) {
        if (a == "Base Pass color") return "Model/base Pass color";
        if (a == "Base Pass depth") return "Model/base Pass depth";
        if (a == "R2T Pass color") return "Quad/R2T Pass color";
        if (a == "R2T Pass depth") return "Quad/R2T Pass depth";
    }
    if (a == "Camera Matrix") return "Inverse View Matrix";
    return a;
}

bool is_index(const std::string& s) {
    return !s.empty() && std::all_of(s.begin(), s.end(), [](char c) { return std::isdigit(static_cast<unsigned char>(c)); });
}

// One uniform's state: {attachment} or {value}; a struct or an array nests one
// state per field or element under "value" ({"value":{"color":{"value":[1,1,1]}}}).
void collect_uniform(const Where& w, const json& state, const std::string& name, const std::string& path,
                     bool legacy, std::vector<ProjectUniform>& out) {
    if (!state.is_object())
        w.fail(path, fmt::format("expected a uniform's state {{\"attachment\": ...}} or {{\"value\": ...}}, got {}", state.dump()));
    ProjectUniform u{name, path, "", std::nullopt, false};
    if (state.contains("attachment") && !state["attachment"].is_null()) {
        if (!state["attachment"].is_string())
            w.fail(path + ".attachment", fmt::format("expected a string, got {}", state["attachment"].dump()));
        u.attachment = migrate_attachment(state["attachment"].get<std::string>(), legacy);
    }
    if (!u.attachment.empty()) {
        out.push_back(std::move(u));
        return;
    }
    if (!state.contains("value") || state["value"].is_null()) {
        out.push_back(std::move(u));  // neither: ShaderLabWeb keeps its default
        return;
    }
    const json& v = state["value"];
    const std::string vpath = path + ".value";
    if (v.is_object()) {
        const bool collection = !v.empty() && std::all_of(v.begin(), v.end(), [](const json& f) { return f.is_object(); });
        if (!collection) {  // {"TEXTURE_2D": "data:image/png;base64,..."} or cube faces
            u.texture = true;
            out.push_back(std::move(u));
            return;
        }
        for (const auto& [key, field] : v.items()) {
            const std::string child = is_index(key) ? fmt::format("{}[{}]", name, key) : fmt::format("{}.{}", name, key);
            collect_uniform(w, field, child, vpath + "." + key, legacy, out);
        }
        return;
    }
    std::vector<double> numbers;
    if (v.is_array()) {
        for (const auto& e : v) {
            auto d = as_number(e);
            if (!d) w.fail(vpath, fmt::format("expected numbers or booleans, got {}", v.dump()));
            numbers.push_back(*d);
        }
    } else if (auto d = as_number(v)) {
        numbers.push_back(*d);
    } else {
        w.fail(vpath, fmt::format("expected an array of numbers, got {}", v.dump()));
    }
    u.value = std::move(numbers);
    out.push_back(std::move(u));
}

std::string shader_source(const Where& w, const json& shaders, const std::string& path, const char* stage) {
    if (!shaders.contains(stage)) w.fail(path + "." + stage, "missing (the pass's shader)");
    const json& s = shaders[stage];
    if (s.is_string()) return s.get<std::string>();
    if (s.is_object() && s.contains("source") && s["source"].is_string()) return s["source"].get<std::string>();
    w.fail(path + "." + stage + ".source", "missing or not a string (the shader's GLSL source)");
}

void parse_camera(const Where& w, const json& c, Camera& cam) {
    const std::string p = "camera";
    // Missing keys take the fallbacks of ShaderLabWeb's camera inputs (Controls/Camera/index.js).
    cam.position = vec3_at(w, c, p, "position", {0.0, 0.0, 40.0});
    cam.target = vec3_at(w, c, p, "target", glm::dvec3(0.0));
    cam.near_plane = number_at(w, c, p, "nearClipping", 0.001);
    cam.far_plane = number_at(w, c, p, "farClipping", 10000.0);
    const std::string projection = string_at(w, c, p, "projection", "Perspective");
    if (projection == "Perspective") cam.projection = Projection::perspective;
    else if (projection == "Orthographic") cam.projection = Projection::orthographic;
    else w.fail(p + ".projection", fmt::format("\"{}\" is not Perspective or Orthographic", projection));
    cam.perspective_fov_deg = number_at(w, c, p, "perspectiveFov", 45.0);
    cam.orthographic_fov = number_at(w, c, p, "orthographicFov", 30.0);
}

void parse_model(const Where& w, const json& m, Project& project) {
    const std::string p = "model";
    // Fallbacks as ShaderLabWeb's updateModelMatrix and mesh loader use them.
    project.model.position = vec3_at(w, m, p, "position", glm::dvec3(0.0));
    project.model.rotation_axis = vec3_at(w, m, p, "rotationAxis", {0.0, 0.0, 1.0});
    project.model.rotation_angle_deg = number_at(w, m, p, "rotationAngle", 0.0);
    project.model.scale = vec3_at(w, m, p, "scale", glm::dvec3(1.0));
    if (m.contains("mesh") && m["mesh"].is_object()) {
        const json& mesh = m["mesh"];
        project.mesh.uploaded = true;
        project.mesh.name = string_at(w, mesh, p + ".mesh", "name", "upload.obj");
        project.mesh.content = string_at(w, mesh, p + ".mesh", "content", "");
    } else {
        project.mesh.name = string_at(w, m, p, "mesh", "teapot");
        if (project.mesh.name.empty()) project.mesh.name = "teapot";
    }
    // Render state glint does not vary: it always renders as ShaderLabWeb's defaults.
    const std::string depth = string_at(w, m, p, "depthTest", "LESS");
    if (depth != "LESS")
        project.warnings.push_back(fmt::format("model.depthTest is \"{}\"; glint always renders with depth test LESS", depth));
    const std::string culling = string_at(w, m, p, "faceCulling", "");
    if (!culling.empty())
        project.warnings.push_back(fmt::format("model.faceCulling is \"{}\"; glint always renders without culling", culling));
    if (m.contains("showWireframe") && m["showWireframe"] == true)
        project.warnings.push_back("model.showWireframe is on; glint renders the shaded model without the wireframe overlay");
}

}  // namespace

namespace {

Project parse_state(const std::string& text, const std::string& file, const std::string& json_name) {
    const json j = parse_guarded_json(text, json_name);
    const Where w{json_name};
    if (!j.is_object()) w.fail("(top level)", "a ShaderLabWeb state is a JSON object {camera, model, passes, output}");

    Project project;
    project.file = file;
    project.stem = fs::path(file).stem().string();

    const json* shaders = nullptr;
    const json* uniforms = nullptr;
    std::string pass_path;
    if (j.contains("passes")) {
        const json* passes = object_at(w, j, "", "passes");
        const json* model = passes ? object_at(w, *passes, "passes", "Model") : nullptr;
        if (!model || model->empty()) w.fail("passes.Model", "missing: the project has no Model pass");
        if (model->contains("base")) {
            project.pass = "base";
        } else if (model->size() == 1) {
            project.pass = model->begin().key();
        } else {
            w.fail("passes.Model", "has no pass \"base\" and more than one other; glint checks one Model pass");
        }
        if (model->size() > 1) {
            std::string names;
            for (const auto& [k, v] : model->items()) names += (names.empty() ? "" : ", ") + k;
            project.warnings.push_back(fmt::format("the project has Model passes {}; glint checks Model/{} only", names, project.pass));
        }
        pass_path = "passes.Model." + project.pass;
        const json* pass = object_at(w, *model, "passes.Model", project.pass.c_str());
        shaders = object_at(w, *pass, pass_path, "shaders");
        if (!shaders) w.fail(pass_path + ".shaders", "missing (the pass's vertex and fragment shaders)");
        pass_path += ".shaders";
        uniforms = object_at(w, *pass, "passes.Model." + project.pass, "uniforms");
    } else if (j.contains("editor")) {
        // Legacy: ShaderLabWeb moves editor.base and uniforms.base to passes.Model.base.
        project.legacy = true;
        const json* editor = object_at(w, j, "", "editor");
        shaders = editor ? object_at(w, *editor, "editor", "base") : nullptr;
        if (!shaders) w.fail("editor.base", "missing: the legacy project has no base pass");
        pass_path = "editor.base";
        if (const json* all = object_at(w, j, "", "uniforms")) uniforms = object_at(w, *all, "uniforms", "base");
    } else {
        w.fail("(top level)", "neither passes.Model (a ShaderLabWeb state) nor editor.base (its legacy format)");
    }

    const std::string shader_name = fmt::format("{}:Model/{}", file, project.pass);
    project.shaders.vertex = {shader_name + ".vert", shader_source(w, *shaders, pass_path, "vertex")};
    project.shaders.fragment = {shader_name + ".frag", shader_source(w, *shaders, pass_path, "fragment")};

    if (uniforms) {
        const std::string upath = project.legacy ? "uniforms.base" : "passes.Model." + project.pass + ".uniforms";
        if (const json* values = object_at(w, *uniforms, upath, "value"))
            for (const auto& [name, state] : values->items())
                collect_uniform(w, state, name, upath + ".value." + name, project.legacy, project.uniforms);
    }

    static const json empty = json::object();
    const json* camera = object_at(w, j, "", "camera");
    parse_camera(w, camera ? *camera : empty, project.camera);
    const json* model = object_at(w, j, "", "model");
    parse_model(w, model ? *model : empty, project);
    return project;
}

// The archive is read from memory (its bytes are already capped): no second
// open of the file, and the fuzz target takes the same path.
std::string read_zip_state(const std::string& bytes, const fs::path& path) {
    zip_error_t ze;
    zip_error_init(&ze);
    zip_source_t* source = zip_source_buffer_create(bytes.data(), bytes.size(), 0, &ze);
    zip_t* archive = source ? zip_open_from_source(source, ZIP_RDONLY, &ze) : nullptr;
    if (!archive) {
        if (source) zip_source_free(source);
        const std::string message = zip_error_strerror(&ze);
        zip_error_fini(&ze);
        throw InputError(fmt::format("{}: not a readable zip archive: {}", path.string(), message));
    }
    zip_error_fini(&ze);
    struct Closer {
        zip_t* a;
        ~Closer() { zip_discard(a); }
    } closer{archive};

    zip_int64_t index = zip_name_locate(archive, "state.json", 0);
    if (index < 0) {
        // ShaderLabWeb packs exactly state.json; take a lone .json under another name too.
        std::vector<zip_int64_t> json_entries;
        std::string names;
        const zip_int64_t n = zip_get_num_entries(archive, 0);
        for (zip_int64_t i = 0; i < n; ++i) {
            const char* raw = zip_get_name(archive, zip_uint64_t(i), 0);
            const std::string name = raw ? raw : "";
            // A message lists a few entries, not a hostile archive's 100,000.
            if (size_t(i) < kMaxListedZipEntries) names += (names.empty() ? "" : ", ") + name.substr(0, 200);
            if (name.size() > 5 && name.compare(name.size() - 5, 5, ".json") == 0) json_entries.push_back(i);
        }
        if (n > zip_int64_t(kMaxListedZipEntries)) names += fmt::format(" and {} more", n - zip_int64_t(kMaxListedZipEntries));
        if (json_entries.size() != 1)
            throw InputError(fmt::format("{}: no state.json in the archive (it holds: {})", path.string(),
                                         names.empty() ? "nothing" : names));
        index = json_entries[0];
    }
    zip_stat_t st;
    zip_stat_init(&st);
    if (zip_stat_index(archive, zip_uint64_t(index), 0, &st) != 0 || !(st.valid & ZIP_STAT_SIZE))
        throw InputError(fmt::format("{}: cannot read state.json: {}", path.string(), zip_strerror(archive)));
    if (st.size > kMaxProjectBytes)
        throw InputError(fmt::format("{}: state.json is {} bytes; glint reads at most {} MiB", path.string(), st.size,
                                     kMaxProjectBytes / kMiB));
    zip_file_t* f = zip_fopen_index(archive, zip_uint64_t(index), 0);
    if (!f) throw InputError(fmt::format("{}: cannot open state.json: {}", path.string(), zip_strerror(archive)));
    std::string text(size_t(st.size), '\0');
    const zip_int64_t got = text.empty() ? 0 : zip_fread(f, text.data(), st.size);
    zip_fclose(f);
    if (got < 0 || zip_uint64_t(got) != st.size)
        throw InputError(fmt::format("{}: cannot read state.json (corrupt archive?)", path.string()));
    return text;
}

// nlohmann can still throw past parsing (dump() of a string that is not UTF-8
// in a message); whatever it throws about the project is about the input.
Project parse_state_checked(const std::string& text, const std::string& file, const std::string& json_name) {
    try {
        return parse_state(text, file, json_name);
    } catch (const nlohmann::json::exception& e) {
        throw InputError(fmt::format("{}: {}", json_name, e.what()));
    }
}

}  // namespace

Project parse_project(const std::string& json_text, const std::string& file) {
    return parse_state_checked(json_text, file, file);
}

Project project_from_bytes(const std::string& bytes, const std::string& file) {
    // A zip starts with a local file header (or, empty, the end-of-directory record).
    if (bytes.rfind("PK\x03\x04", 0) == 0 || bytes.rfind("PK\x05\x06", 0) == 0)
        return parse_state_checked(read_zip_state(bytes, file), file, file + ":state.json");
    return parse_state_checked(bytes, file, file);
}

Project load_project(const fs::path& path) {
    // A zip's entries are capped one by one; the archive itself as generously.
    return project_from_bytes(read_capped_file(path, 2 * kMaxProjectBytes, "project file"), path.string());
}

}  // namespace glint
