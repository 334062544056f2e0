#include "reference/formulation.hpp"

#include <fmt/format.h>

namespace glint {

EvaluationStage evaluation_stage(Task task) {
    switch (task) {
        case Task::gouraud: return EvaluationStage::per_vertex;
        case Task::flat: return EvaluationStage::per_face;
        default: return EvaluationStage::per_fragment;
    }
}

namespace {

bool has_specular(Task t) { return t != Task::lambert; }
bool uses_half_vector(Task t) { return t == Task::blinn_phong || t == Task::flat; }

}  // namespace

std::vector<Formulation> accepted_formulations(Task task) {
    std::vector<Formulation> out{Formulation{}};
    // Every accepted variant is a mistake glint can no longer detect: keep the set small.
    // Normalising the normal in the vertex stage as well as after interpolation is
    // as faithful to the smooth surface as the reference's way; it differs only
    // where the transformed normals' lengths vary (non-uniform scale).
    const bool interpolated_normal = evaluation_stage(task) == EvaluationStage::per_fragment;
    const bool specular = has_specular(task);
    for (int times_object = 0; times_object < (specular ? 2 : 1); ++times_object)
        for (int gate = 0; gate < (specular ? 2 : 1); ++gate)
            for (int four = 0; four < (uses_half_vector(task) ? 2 : 1); ++four)
                for (int per_vertex_normalised = 0; per_vertex_normalised < (interpolated_normal ? 2 : 1);
                     ++per_vertex_normalised) {
                    if (!times_object && !gate && !four && !per_vertex_normalised) continue;  // the reference itself
                    Formulation f;
                    f.specular_times_object_color = times_object;
                    f.gate_specular_by_diffuse = gate;
                    f.exponent_factor = four ? 4.0 : 1.0;
                    f.normal_normalised_per_vertex = per_vertex_normalised;
                    std::vector<std::string> parts;
                    if (times_object) parts.push_back("specular*objectColor");
                    if (gate) parts.push_back("specular gated by <n,l>>0");
                    if (four) parts.push_back("exponent 4s");
                    if (per_vertex_normalised) parts.push_back("normal normalised per vertex too");
                    f.name = fmt::format("{}", fmt::join(parts, ", "));
                    f.description = f.name;
                    out.push_back(f);
                }
    return out;
}

std::vector<Formulation> mistake_catalogue(Task task) {
    std::vector<Formulation> out;
    const auto add = [&](const char* name, const char* description, auto&& tweak) {
        Formulation f;
        f.name = name;
        f.description = description;
        tweak(f);
        out.push_back(f);
    };
    const bool spec = has_specular(task);
    const bool flat = task == Task::flat;
    if (!flat) {
        add("normal-object-space", "the normal is left in object space (no (M^-1)^T)",
            [](Formulation& f) { f.normal_transform = NormalTransform::none; });
        add("normal-model-matrix", "the normal is transformed by M instead of (M^-1)^T",
            [](Formulation& f) { f.normal_transform = NormalTransform::model_matrix; });
        add("normal-not-renormalised", "the normal is not renormalised after the transform / interpolation",
            [](Formulation& f) { f.renormalise_normal = false; });
    }
    add("light-reversed", "the light vector points from the light to the surface", [](Formulation& f) { f.light_reversed = true; });
    add("light-not-normalised", "the light vector is not normalised", [](Formulation& f) { f.light_normalised = false; });
    if (spec) {
        add("view-reversed", "the view vector points from the camera to the surface", [](Formulation& f) { f.view_reversed = true; });
        add("view-not-normalised", "the view vector is not normalised", [](Formulation& f) { f.view_normalised = false; });
        if (!uses_half_vector(task))
            add("reflect-wrong-sign", "the reflection uses reflect(l, n) instead of reflect(-l, n)",
                [](Formulation& f) { f.reflect_wrong_sign = true; });
        add("camera-from-view-translation", "the camera position is taken from the view matrix's translation column",
            [](Formulation& f) { f.camera_from_view_translation = true; });
        add("phong-blinn-swapped", uses_half_vector(task) ? "Phong's <r,v> is used instead of Blinn-Phong's <n,h>"
                                                           : "Blinn-Phong's <n,h> is used instead of Phong's <r,v>",
            [](Formulation& f) { f.phong_blinn_swapped = true; });
        add("ambient-without-object-color", "the ambient term is not multiplied by the object colour",
            [](Formulation& f) { f.ambient_without_object_color = true; });
        add("light-color-ignored", "the light colour is ignored", [](Formulation& f) { f.light_color_ignored = true; });
        add("pow-negative-base", "pow() gets a negative base (unclamped dot product): NaN",
            [](Formulation& f) { f.unclamped_pow_base = true; });
    }
    if (task == Task::gouraud)
        add("per-fragment", "the model is evaluated per fragment, not per vertex (Gouraud)",
            [](Formulation& f) { f.stage = EvaluationStage::per_fragment; });
    if (task == Task::phong || task == Task::blinn_phong || task == Task::lambert)
        add("per-vertex", "the model is evaluated per vertex (Gouraud), not per fragment",
            [](Formulation& f) { f.stage = EvaluationStage::per_vertex; });
    if (flat) add("face-normal-flipped", "the face normal points away from the viewer", [](Formulation& f) { f.face_normal_flipped = true; });
    return out;
}

}  // namespace glint
