#include "cli/paths.hpp"

#include <cstdlib>

#include <fmt/format.h>

#include "util/error.hpp"

#ifndef GLINT_DATA_DIR
#define GLINT_DATA_DIR "."
#endif

namespace glint {

DataPaths resolve_paths(const std::string& root_flag, const std::string& meshes_flag) {
    DataPaths p;
    const char* root_env = std::getenv("GLINT_ROOT");
    p.root = !root_flag.empty() ? root_flag : (root_env && *root_env) ? root_env : GLINT_DATA_DIR;
    const char* mesh_env = std::getenv("GLINT_MESHES");
    p.meshes = !meshes_flag.empty() ? meshes_flag : (mesh_env && *mesh_env) ? mesh_env : "";
    if (!std::filesystem::is_directory(p.cases()))
        throw InputError(fmt::format("{}: no cases/ here; point --root at a glint checkout", p.root.string()));
    if (!p.meshes.empty() && !std::filesystem::is_directory(p.meshes))
        throw InputError(fmt::format("--meshes {}: not a directory", p.meshes.string()));
    return p;
}

}  // namespace glint
