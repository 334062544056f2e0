#include "case/case_scene.hpp"

#include "mesh/mesh_spec.hpp"

namespace glint {

Scene build_scene(const CaseFile& c, const std::filesystem::path& mesh_dir) {
    Scene scene = c.scene;
    scene.mesh = build_mesh(c.mesh, mesh_dir);
    return scene;
}

}  // namespace glint
