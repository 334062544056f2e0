#include "scene/param_overrides.hpp"

#include <array>
#include <charconv>
#include <cmath>
#include <limits>
#include <set>
#include <string_view>

#include <fmt/format.h>

#include "util/error.hpp"
#include "util/printable.hpp"

namespace glint {
namespace {

enum class Key { ka, kd, ks, shininess, object_color, light_color, light_position, light_direction };

struct KeyInfo {
    Key key;
    std::string_view name;   // as in docs/case-format.md
    std::string_view alias;  // the short form, or empty
    int arity;
    std::optional<Param> param;  // the task must use it; nullopt: every task does
};

constexpr std::array kKeys{
    KeyInfo{Key::ka, "material.ka", "ka", 1, Param::ka},
    KeyInfo{Key::kd, "material.kd", "kd", 1, Param::kd},
    KeyInfo{Key::ks, "material.ks", "ks", 1, Param::ks},
    KeyInfo{Key::shininess, "material.shininess", "shininess", 1, Param::shininess},
    KeyInfo{Key::object_color, "material.object_color", "object_color", 3, std::nullopt},
    KeyInfo{Key::light_color, "light.color", "", 3, Param::light_color},
    KeyInfo{Key::light_position, "light.position", "", 3, std::nullopt},
    KeyInfo{Key::light_direction, "light.direction", "", 3, std::nullopt},
};

std::string key_list() {
    std::string out;
    for (const auto& k : kKeys)
        out += fmt::format("{}{}{}", out.empty() ? "" : ", ", k.name, k.alias.empty() ? "" : fmt::format(" ({})", k.alias));
    return out;
}

std::string_view trim(std::string_view s) {
    while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
    while (!s.empty() && (s.back() == ' ' || s.back() == '\t')) s.remove_suffix(1);
    return s;
}

// Comma-separated numbers, each finite as the fp32 GL gives the shader (the
// reference works in fp64, so 1e308 would be a different scene on each side
// and the FAIL blamed on the shader). `bad` gets the offset of a number that
// is out of range (npos when the text is simply not numbers).
std::optional<std::vector<double>> parse_numbers(std::string_view text, size_t& bad) {
    bad = std::string_view::npos;
    std::vector<double> out;
    size_t start = 0;
    while (start <= text.size()) {
        size_t end = text.find(',', start);
        if (end == std::string_view::npos) end = text.size();
        const std::string_view item = trim(text.substr(start, end - start));
        double d = 0.0;
        auto [ptr, ec] = std::from_chars(item.data(), item.data() + item.size(), d);
        const bool whole = !item.empty() && ptr == item.data() + item.size();
        if (whole && (ec == std::errc::result_out_of_range ||
                      (ec == std::errc() && !(std::fabs(d) <= double(std::numeric_limits<float>::max()))))) {
            bad = size_t(item.data() - text.data());
            return std::nullopt;
        }
        if (!whole || ec != std::errc()) return std::nullopt;
        out.push_back(d);
        start = end + 1;
    }
    return out;
}

std::string format_vec(const glm::dvec3& v) { return fmt::format("({:g}, {:g}, {:g})", v.x, v.y, v.z); }

}  // namespace

bool ParamOverrides::empty() const {
    return !ka && !kd && !ks && !shininess && !object_color && !light_color && !light_position && !light_direction &&
           !light_at_camera;
}

std::string ParamOverrides::describe() const {
    std::string out;
    const auto add = [&](std::string_view key, const std::string& value) {
        out += fmt::format("{}{}={}", out.empty() ? "" : ", ", key, value);
    };
    if (ka) add("ka", fmt::format("{:g}", *ka));
    if (kd) add("kd", fmt::format("{:g}", *kd));
    if (ks) add("ks", fmt::format("{:g}", *ks));
    if (shininess) add("shininess", fmt::format("{:g}", *shininess));
    if (object_color) add("object_color", format_vec(*object_color));
    if (light_color) add("light.color", format_vec(*light_color));
    if (light_position) add("light.position", format_vec(*light_position));
    if (light_at_camera) add("light.position", "camera");
    if (light_direction) add("light.direction", format_vec(*light_direction));
    return out;
}

ParamOverrides parse_param_flags(const std::vector<std::string>& flags, Task task) {
    ParamOverrides out;
    std::set<Key> seen;
    for (const auto& flag : flags) {
        const auto eq = flag.find('=');
        if (eq == std::string::npos || eq == 0)
            throw InputError(fmt::format("--param {}: expected KEY=VALUE, KEY one of {}", flag, key_list()));
        const std::string_view name = trim(std::string_view(flag).substr(0, eq));
        const std::string_view text = std::string_view(flag).substr(eq + 1);
        const KeyInfo* info = nullptr;
        for (const auto& k : kKeys)
            if (name == k.name || (!k.alias.empty() && name == k.alias)) info = &k;
        if (!info) throw InputError(fmt::format("--param {}: unknown key {}; keys: {}", flag, name, key_list()));
        if (info->param && !task_uses(task, *info->param))
            throw InputError(fmt::format("--param {}: task {} does not use {}", flag, task_info(task).name, info->name));
        if (!seen.insert(info->key).second)
            throw InputError(fmt::format("--param {}: {} is given twice", flag, info->name));
        if (info->key == Key::light_position && trim(text) == "camera") {
            out.light_at_camera = true;
            continue;
        }
        size_t bad = std::string_view::npos;
        const auto numbers = parse_numbers(text, bad);
        if (bad != std::string_view::npos)
            throw InputError(fmt::format("--param {}: {} takes finite numbers within a 32-bit float's range (at most "
                                         "3.4e38), as GL gives them to the shader\n    {}\n    {}^",
                                         flag, info->name, printable(flag),
                                         std::string(printable_columns(flag, eq + 1 + bad), ' ')));
        if (!numbers || int(numbers->size()) != info->arity)
            throw InputError(fmt::format("--param {}: {} takes {}", flag, info->name,
                                         info->arity == 1                     ? "one finite number"
                                         : info->key == Key::light_position ? "three finite numbers, X,Y,Z, or camera"
                                                                            : "three finite numbers, X,Y,Z"));
        const auto& n = *numbers;
        switch (info->key) {
            case Key::ka: out.ka = n[0]; break;
            case Key::kd: out.kd = n[0]; break;
            case Key::ks: out.ks = n[0]; break;
            case Key::shininess: out.shininess = n[0]; break;
            case Key::object_color: out.object_color = glm::dvec3(n[0], n[1], n[2]); break;
            case Key::light_color: out.light_color = glm::dvec3(n[0], n[1], n[2]); break;
            case Key::light_position: out.light_position = glm::dvec3(n[0], n[1], n[2]); break;
            case Key::light_direction:
                out.light_direction = glm::dvec3(n[0], n[1], n[2]);
                if (*out.light_direction == glm::dvec3(0.0))
                    throw InputError(fmt::format("--param {}: light.direction must not be zero", flag));
                break;
        }
    }
    if ((out.light_position || out.light_at_camera) && out.light_direction)
        throw InputError("--param light.position and light.direction: a scene has one light, give one of them");
    return out;
}

void apply_param_overrides(const ParamOverrides& p, Scene& scene) {
    if (p.ka) scene.material.ka = p.ka;
    if (p.kd) scene.material.kd = p.kd;
    if (p.ks) scene.material.ks = p.ks;
    if (p.shininess) scene.material.shininess = p.shininess;
    if (p.object_color) scene.material.object_color = *p.object_color;
    if (p.light_color) scene.light.color = p.light_color;
    if (p.light_position) {
        scene.light.type = LightType::point;
        scene.light.position = *p.light_position;
        scene.light.direction = glm::dvec3(0.0);
    }
    if (p.light_direction) {
        scene.light.type = LightType::directional;
        scene.light.direction = *p.light_direction;
        scene.light.position = glm::dvec3(0.0);
    }
    if (p.light_at_camera) move_light_to_camera(scene);
}

void move_light_to_camera(Scene& scene) {
    scene.light.type = LightType::point;
    scene.light.position = scene.camera.position;
    scene.light.direction = glm::dvec3(0.0);
}

}  // namespace glint
