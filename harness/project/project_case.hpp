#pragma once
// From a ShaderLabWeb project to what glint runs: the bindings that its
// uniforms' attachments and plain values give, and a case for the project's
// own scene (its camera, model and uniform values) against the task's model.
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "case/case_file.hpp"
#include "project/project_file.hpp"
#include "scene/binding.hpp"
#include "scene/param_overrides.hpp"

namespace glint {

struct ProjectBinding {
    BindOverrides binds;                             // the project's, the user's --bind on top
    std::map<std::string, std::string> from_project;  // what the project contributed: NAME -> spec
    std::vector<std::string> warnings;
};

// An attachment binds its uniform to the semantic of that name. A plain value
// is a constant, unless the uniform's name is one the contract binds by default
// (ka, lightPosition, ...): then each case's scene value wins, and the plain
// value only sets the project's own scene. A user's --bind NAME wins over both.
ProjectBinding bind_project(const Project& project, const BindOverrides& user);

struct ProjectCase {
    std::optional<CaseFile> c;
    std::string skipped;  // why there is none
};

struct ProjectMeshSources {
    std::filesystem::path assets;   // ShaderLabWeb's public/assets: teapot.obj, sphere.obj
    std::filesystem::path scratch;  // where an uploaded OBJ is written
};

// The project's scene as a case named "project/<stem>", 256x256. Its light and
// material come from the plain values of the uniforms bound to "Light Position",
// "Light Direction", "Directional Light?", "Light Color", "Object Color",
// "Ambient", "Diffuse", "Specular", "Shininess" (by name or by --bind) and from
// --param, which covers what the project lacks. Without all the task's model
// needs, or without --assets for ShaderLabWeb's OBJ meshes, the case is
// skipped with the reason. Throws InputError when --assets lacks the OBJ.
ProjectCase project_case(const Project& project, Task task, const BindOverrides& user, const ParamOverrides& params,
                         const ProjectMeshSources& meshes);

}  // namespace glint
