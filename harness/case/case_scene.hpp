#pragma once
// case -> scene: the single place a CaseFile becomes a Scene with its mesh built.
#include <filesystem>

#include "case/case_file.hpp"
#include "scene/scene.hpp"

namespace glint {

Scene build_scene(const CaseFile& c, const std::filesystem::path& mesh_dir);

}  // namespace glint
