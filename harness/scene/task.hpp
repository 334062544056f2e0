#pragma once
// The five lighting tasks of the handout and the scene parameters each one needs.
// A scene carries only the parameters its task lists here: everything else is
// neither created, uploaded, evaluated nor reported.
#include <optional>
#include <span>
#include <string>
#include <string_view>

namespace glint {

enum class Task { lambert, gouraud, phong, blinn_phong, flat };

// Optional material and light parameters, named as in the handout.
enum class Param { light_color, ka, kd, ks, shininess };

struct TaskInfo {
    Task task;
    std::string_view name;         // as written in case files and on the command line
    std::string_view description;
    std::span<const Param> params;  // optional parameters this task's model reads
};

const TaskInfo& task_info(Task task);
std::optional<Task> parse_task(std::string_view name);
std::span<const TaskInfo> all_tasks();
bool task_uses(Task task, Param param);
std::string_view param_name(Param param);  // the case-file key: "ka", "light.color", ...

}  // namespace glint
