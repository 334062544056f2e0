#pragma once
// Where glint finds its bundled data: --root, else $GLINT_ROOT, else the source
// tree it was built from. OBJ meshes: --meshes, else $GLINT_MESHES.
#include <filesystem>
#include <string>

namespace glint {

struct DataPaths {
    std::filesystem::path root;
    std::filesystem::path meshes;

    std::filesystem::path cases() const { return root / "cases"; }
    std::filesystem::path shaders() const { return root / "shaders"; }
    std::filesystem::path references() const { return root / "references"; }
};

DataPaths resolve_paths(const std::string& root_flag, const std::string& meshes_flag);

}  // namespace glint
