#pragma once
// A formulation is one way of writing a task's model in a shader: the
// handout's reference, one of the few variants the handout allows, or one of
// the known mistakes. The CPU reference evaluates any of them with the same
// code, so variants and mistakes are data, not copies of the model.
#include <optional>
#include <string>
#include <vector>

#include "scene/task.hpp"

namespace glint {

enum class EvaluationStage { per_vertex, per_fragment, per_face };
EvaluationStage evaluation_stage(Task task);

enum class NormalTransform { inverse_transpose, model_matrix, none };

struct Formulation {
    std::string name = "reference";
    std::string description;   // for reports: "specular times objectColor", "normal left in object space"

    // --- choices the handout leaves open (accepted variants) ---
    bool specular_times_object_color = false;  // "I_s is sometimes only multiplied with the light color"
    double exponent_factor = 1.0;              // Blinn-Phong's s' = 4s heuristic
    bool gate_specular_by_diffuse = false;     // no highlight where <n,l> <= 0
    bool normal_normalised_per_vertex = false; // per-fragment tasks: normalised before interpolation too

    // --- known mistakes ---
    NormalTransform normal_transform = NormalTransform::inverse_transpose;
    bool renormalise_normal = true;
    bool light_reversed = false;
    bool light_normalised = true;
    bool view_reversed = false;
    bool view_normalised = true;
    bool reflect_wrong_sign = false;            // reflect(l, n) instead of reflect(-l, n)
    bool camera_from_view_translation = false;  // vMatrix[3].xyz taken as the camera position
    std::optional<EvaluationStage> stage;       // per-vertex for per-fragment, or the reverse
    bool phong_blinn_swapped = false;
    bool face_normal_flipped = false;
    bool ambient_without_object_color = false;
    bool light_color_ignored = false;
    bool unclamped_pow_base = false;            // pow(<r,v>, s) with a negative base: NaN

    EvaluationStage stage_for(Task task) const { return stage.value_or(evaluation_stage(task)); }
};

// The reference first, then every accepted variant of the task (all
// combinations of the handout's open choices that apply to it).
std::vector<Formulation> accepted_formulations(Task task);

// Known mistakes that can occur in this task, each on top of the reference.
std::vector<Formulation> mistake_catalogue(Task task);

}  // namespace glint
