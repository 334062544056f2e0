// libFuzzer: the OBJ loader (glint's index check, then tinyobjloader).
// Any input must end as a Mesh whose indices all name a vertex, or an InputError.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "mesh/obj_loader.hpp"
#include "util/error.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    const std::string text(reinterpret_cast<const char*>(data), size);
    try {
        const glint::Mesh mesh = glint::parse_obj(text, "fuzz.obj");
        for (uint32_t i : mesh.indices)
            if (i >= mesh.positions.size()) std::abort();  // an index past the vertices: the bug this guards
        if (!mesh.normals.empty() && mesh.normals.size() != mesh.positions.size()) std::abort();
        if (!mesh.uvs.empty() && mesh.uvs.size() != mesh.positions.size()) std::abort();
    } catch (const glint::InputError&) {
    }
    return 0;
}
