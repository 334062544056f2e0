#include "check/data_paths.hpp"

#include <cstdlib>

#include <fmt/format.h>

#include "util/error.hpp"

#ifndef GLINT_DATA_DIR
#define GLINT_DATA_DIR "."
#endif

namespace glint {

namespace fs = std::filesystem;

fs::path executable_path() {
    std::error_code ec;
    fs::path p = fs::read_symlink("/proc/self/exe", ec);
    return ec ? fs::path() : p;
}

fs::path default_data_root() {
    // Installed: <prefix>/bin/glint finds <prefix>/share/glint, wherever the
    // prefix was moved to (a staging directory, a .deb installed under /usr).
    const fs::path exe = executable_path();
    if (!exe.empty()) {
        const fs::path installed = exe.parent_path().parent_path() / "share" / "glint";
        std::error_code ec;
        if (fs::is_directory(installed / "cases", ec)) return installed;
    }
    return GLINT_DATA_DIR;
}

DataPaths resolve_paths(const std::string& root_flag, const std::string& meshes_flag) {
    DataPaths p;
    const char* root_env = std::getenv("GLINT_ROOT");
    p.root = !root_flag.empty() ? fs::path(root_flag) : (root_env && *root_env) ? fs::path(root_env) : default_data_root();
    const char* mesh_env = std::getenv("GLINT_MESHES");
    p.meshes = !meshes_flag.empty() ? meshes_flag : (mesh_env && *mesh_env) ? mesh_env : "";
    if (!fs::is_directory(p.cases()))
        throw InputError(fmt::format("{}: no cases/ here; point --root at a glint checkout or an installed share/glint",
                                     p.root.string()));
    if (!p.meshes.empty() && !fs::is_directory(p.meshes))
        throw InputError(fmt::format("--meshes {}: not a directory", p.meshes.string()));
    return p;
}

}  // namespace glint
