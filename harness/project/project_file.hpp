#pragma once
// ShaderLabWeb's saved projects: the state its "Download .json" writes
// (shaderlab.json) or "Download .zip" packs (shaderlab.zip holding state.json),
// in the current format ({camera, model, passes, output}) or the legacy one
// ({editor:{base,R2T}, uniforms:{base,R2T}, camera, model}, which ShaderLabWeb
// migrates to passes.Model.base on load). glint reads the Model/base pass: its
// shaders, its uniforms' attachments and plain values, the camera and the model.
// Facts: /work/shared/research/shaderlabweb.md §3-§7; docs/projects.md.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "scene/scene.hpp"
#include "shader/shader_source.hpp"

namespace glint {

// One uniform as GL sets it: a struct member or an array element is its own
// entry, named as GL names it ("light.color", "weights[1]", "lights[0].position").
struct ProjectUniform {
    std::string name;
    std::string where;       // its JSON path, for messages
    std::string attachment;  // ShaderLabWeb's "attach to" name; empty: none
    // A plain value, as stored (always an array; booleans as 0/1), when not attached.
    std::optional<std::vector<double>> value;
    bool texture = false;    // a sampler's uploaded image, which glint does not load
};

struct ProjectMesh {
    std::string name;     // "teapot", "sphere", "cube", "quad", ... or an uploaded file's name
    bool uploaded = false;
    std::string content;  // an uploaded OBJ's full text
};

struct Project {
    std::string file;   // as the user named it: shaderlab.json, shaderlab.zip
    std::string stem;   // "shaderlab"
    bool legacy = false;
    std::string pass = "base";  // the Model pass checked
    ShaderPair shaders;  // named "<file>:Model/base.vert" / ".frag", so diagnostics point into the project
    std::vector<ProjectUniform> uniforms;
    Camera camera;
    ModelTransform model;
    ProjectMesh mesh;
    std::vector<std::string> warnings;  // what glint reads but does not reproduce
};

// A .json file or a .zip archive holding state.json (told apart by content).
// Throws InputError: unreadable file, malformed JSON (FILE:LINE:COLUMN), no
// Model pass, a value of the wrong kind (naming its JSON path).
Project load_project(const std::filesystem::path& file);

// A .json or .zip file's bytes, told apart by content; `file` names it.
Project project_from_bytes(const std::string& bytes, const std::string& file);

// The state's JSON text; `file` names it in messages and shader names.
Project parse_project(const std::string& json_text, const std::string& file);

}  // namespace glint
