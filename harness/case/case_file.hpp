#pragma once
// Case files (TOML): one scene, the task it checks and its tolerance. A case
// states only what its scene needs; documented defaults (docs/case-format.md)
// fill the rest, and parameters the task's model does not read are rejected.
#include <filesystem>
#include <string_view>
#include <optional>
#include <string>
#include <vector>

#include "case/tolerance.hpp"
#include "mesh/mesh_spec.hpp"
#include "scene/scene.hpp"

namespace glint {

struct CaseFile {
    std::filesystem::path path;
    std::string name;          // "lambert/sphere-point": path below cases/ without .toml
    std::string description;
    Task task = Task::lambert;
    MeshSpec mesh;
    Scene scene;               // everything but the mesh geometry, which needs the mesh directory
    Tolerance tolerance;
};

// Throws InputError "FILE:LINE: message" on a malformed file. `cases_root`
// names the case; a file outside it is named by its stem.
CaseFile parse_case_file(const std::filesystem::path& path, const std::filesystem::path& cases_root);

// The same from the file's text (`path` names it and anchors ./relative meshes).
CaseFile parse_case_text(std::string_view text, const std::filesystem::path& path,
                         const std::filesystem::path& cases_root);

// Every *.toml below `dir`, sorted, parsed; named relative to `cases_root`
// (by default `dir` itself).
std::vector<CaseFile> load_cases(const std::filesystem::path& dir, const std::filesystem::path& cases_root = {});

}  // namespace glint
