// libFuzzer: --bind NAME=SPEC as a user or a ShaderLabWeb project gives it
// (projects carry their uniforms' attachments and values), bound to a uniform
// of every GLSL type glint reflects and evaluated against a scene. Input: the
// first byte picks the uniform's type and array size, the rest is SPEC.
//
// Beyond "no crash, no sanitizer report", it checks what the issue asked for:
// an error message holds no control byte but \n and \t (a NUL would cut it
// before its caret, an ESC would reach the terminal), and a binding that
// resolves never hands GL a value it cannot hold (NaN, infinity, an int out of
// range), which would be blamed on the shader.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "scene/binding.hpp"
#include "scene/scene.hpp"
#include "util/error.hpp"
#include "util/printable.hpp"

namespace {

using namespace glint;

void require_printable(const char* what) {
    const std::string_view s(what);
    for (const char ch : s) {
        const auto c = static_cast<unsigned char>(ch);
        if ((c < 0x20 && c != '\n' && c != '\t') || c == 0x7F) {
            std::fprintf(stderr, "an error message with a raw control byte 0x%02x: %s\n", c, what);
            std::abort();
        }
    }
}

Scene scene_for(Task task, bool directional) {
    Scene s;
    s.task = task;
    s.light.type = directional ? LightType::directional : LightType::point;
    if (directional) s.light.direction = {0.3, 1.0, 0.5};
    else s.light.position = {1.0, 2.0, 3.0};
    s.light.color = glm::dvec3(0.5, 1.0, 1.0);
    s.material.object_color = {0.2, 0.4, 0.8};
    s.material.ka = 0.1;
    s.material.kd = 0.7;
    if (task != Task::lambert) {
        s.material.ks = 0.3;
        s.material.shininess = 16.0;
    }
    s.camera.position = {0.0, 1.0, 5.0};
    return s;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    if (size < 1) return 0;
    const int types = int(GlslType::unknown);
    const auto type = GlslType(data[0] % types);
    const int array_size = (data[0] / types) % 3 + 1;  // a single uniform, or an array of 2 or 3
    const std::string spec(reinterpret_cast<const char*>(data + 1), size - 1);

    try {
        (void)BindExpression::parse(spec, "--bind u=" + spec);
    } catch (const InputError& e) {
        require_printable(e.what());
    }
    try {
        const BindOverrides flags = parse_bind_flags({"u=" + spec});
        Reflection r;
        r.uniforms.push_back({array_size > 1 ? "u[0]" : "u", type, 0, array_size});
        const Binding b = resolve_binding(r, flags);
        for (const Task task : {Task::lambert, Task::phong})
            for (const bool directional : {false, true}) {
                try {
                    for (const auto& v : evaluate_uniforms(b, scene_for(task, directional)))
                        if (const auto bad = unrepresentable_component(v.value)) {
                            std::fprintf(stderr, "uniform %s handed to GL unrepresentable: %s\n", v.name.c_str(),
                                         bad->why.c_str());
                            std::abort();
                        }
                } catch (const InputError& e) {
                    require_printable(e.what());
                }
            }
    } catch (const InputError& e) {
        require_printable(e.what());
    }
    return 0;
}
