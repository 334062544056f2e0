#include "scene/task.hpp"

#include <array>

namespace glint {
namespace {

constexpr std::array<Param, 0> kLambertParams{};
constexpr std::array kPhongParams{Param::light_color, Param::ka, Param::kd, Param::ks, Param::shininess};

constexpr std::array<TaskInfo, 5> kTasks{{
    {Task::lambert, "lambert", "Task 1: per-fragment Lambertian diffuse, colour = objectColor * <n,l>", kLambertParams},
    {Task::gouraud, "gouraud", "Task 2: Phong model evaluated per vertex, colour interpolated", kPhongParams},
    {Task::phong, "phong", "Task 3: Phong model evaluated per fragment", kPhongParams},
    {Task::blinn_phong, "blinn-phong", "Task 4: Blinn-Phong model (half vector) per fragment", kPhongParams},
    {Task::flat, "flat", "Task 5: Blinn-Phong with the face normal from dFdx/dFdy", kPhongParams},
}};

}  // namespace

const TaskInfo& task_info(Task task) { return kTasks[static_cast<size_t>(task)]; }

std::optional<Task> parse_task(std::string_view name) {
    for (const auto& info : kTasks)
        if (info.name == name) return info.task;
    if (name == "blinn_phong" || name == "blinnphong") return Task::blinn_phong;
    return std::nullopt;
}

std::span<const TaskInfo> all_tasks() { return kTasks; }

bool task_uses(Task task, Param param) {
    for (Param p : task_info(task).params)
        if (p == param) return true;
    return false;
}

std::string_view param_name(Param param) {
    switch (param) {
        case Param::light_color: return "light.color";
        case Param::ka: return "material.ka";
        case Param::kd: return "material.kd";
        case Param::ks: return "material.ks";
        case Param::shininess: return "material.shininess";
    }
    return "?";
}

}  // namespace glint
