#pragma once
// Where glint finds its bundled data: --root, else $GLINT_ROOT, else beside the
// executable as installed (<prefix>/bin/glint -> <prefix>/share/glint), else
// the source tree it was built from. OBJ meshes: --meshes, else $GLINT_MESHES.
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

// The data root used when neither --root nor $GLINT_ROOT is given: the
// installed share/glint beside this executable when it has cases/, else the
// source tree compiled in.
std::filesystem::path default_data_root();

// This executable's path (/proc/self/exe resolved), empty if unknown.
std::filesystem::path executable_path();

}  // namespace glint
