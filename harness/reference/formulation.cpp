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

bool has_specular(Task t) { return t != Task::lambert; }
bool uses_half_vector(Task t) { return t == Task::blinn_phong || t == Task::flat; }

std::vector<Formulation> accepted_formulations(Task task) {
    std::vector<Formulation> out{Formulation{}};
    // Every accepted variant is a mistake glint can no longer detect: keep the set small.
    // Normalising the normal in the vertex stage as well as after interpolation is
    // as faithful to the smooth surface as the reference's way; it differs only
    // where the transformed normals' lengths vary (non-uniform scale).
    // The per-face task's normal may point outwards on a visible back face (as
    // the mesh's normals do: the handout fixes no orientation), and Gouraud's
    // vertex colour may be clamped before interpolation (fixed-function GL did,
    // and the handout's hints clamp).
    const bool interpolated_normal = evaluation_stage(task) == EvaluationStage::per_fragment;
    const bool specular = has_specular(task);
    const bool per_face = task == Task::flat, per_vertex = task == Task::gouraud;
    for (int per_vertex_normalised = 0; per_vertex_normalised < (interpolated_normal ? 2 : 1); ++per_vertex_normalised)
        for (int outward = 0; outward < (per_face ? 2 : 1); ++outward)
            for (int clamped = 0; clamped < (per_vertex ? 2 : 1); ++clamped)
                for (int times_object = 0; times_object < (specular ? 2 : 1); ++times_object)
                    for (int gate = 0; gate < (specular ? 2 : 1); ++gate)
                        for (int four = 0; four < (uses_half_vector(task) ? 2 : 1); ++four) {
                            if (!times_object && !gate && !four && !per_vertex_normalised && !outward && !clamped)
                                continue;  // the reference itself
                            Formulation f;
                            f.composition.specular_times_object_color = times_object;
                            f.composition.gate_specular_by_diffuse = gate;
                            f.composition.exponent_factor = four ? 4.0 : 1.0;
                            f.composition.colour_clamped = clamped;
                            f.geometry.normal_normalised_per_vertex = per_vertex_normalised;
                            f.geometry.face_side = outward ? FaceSide::outward : FaceSide::towards_viewer;
                            std::vector<std::string> parts;
                            if (times_object) parts.push_back("specular*objectColor");
                            if (gate) parts.push_back("specular gated by <n,l>>0");
                            if (four) parts.push_back("exponent 4s");
                            if (per_vertex_normalised) parts.push_back("normal normalised per vertex too");
                            if (outward) parts.push_back("face normal oriented outwards");
                            if (clamped) parts.push_back("vertex colour clamped");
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
    // Mistakes that leave a vector unnormalised give a different image under
    // max(dot, 0) than under the handout's clamp: both ways of writing it count.
    const auto add_both_clamps = [&](const char* name, const char* description, auto&& tweak) {
        add(name, description, tweak);
        add(name, description, [&](Formulation& f) {
            tweak(f);
            f.composition.dot_clamp = DotClamp::max0;
        });
    };
    const bool spec = has_specular(task);
    const bool flat = task == Task::flat;
    const bool half = uses_half_vector(task);
    const bool per_fragment = evaluation_stage(task) == EvaluationStage::per_fragment;
    // With a vector left unnormalised, Phong's r also depends on how it is
    // written: the handout's normalize(2<n,l>n - l), or GLSL's reflect(-l, n),
    // which students use most and which stays unnormalised.
    const auto add_every_form = [&](const char* name, const char* description, auto&& tweak) {
        add_both_clamps(name, description, tweak);
        if (!spec || half) return;
        add_both_clamps(name, description, [&](Formulation& f) {
            tweak(f);
            f.geometry.reflection = ReflectionAsWritten::builtin;
        });
    };
    if (!flat) {
        add("normal-object-space", "the normal is left in object space (no (M^-1)^T)",
            [](Formulation& f) { f.geometry.normal_transform = NormalTransform::none; });
        add("normal-model-matrix", "the normal is transformed by M instead of (M^-1)^T",
            [](Formulation& f) { f.geometry.normal_transform = NormalTransform::model_matrix; });
        add_every_form("normal-not-renormalised", "the normal is not renormalised after the transform / interpolation",
                       [](Formulation& f) { f.geometry.renormalise_normal = false; });
    }
    add("normal-view-space", flat ? "the face normal is in view space (derivatives of the view-space position) while l and v are in world space"
                                  : "the normal is in view space ((V M)^-T) while l and v are in world space",
        [](Formulation& f) { f.geometry.normal_in_view_space = true; });
    if (per_fragment)
        add_every_form("normal-normalised-in-vertex-only",
                       "the normal is normalised in the vertex shader but not again after interpolation", [](Formulation& f) {
                           f.geometry.normal_normalised_per_vertex = true;
                           f.geometry.renormalise_normal = false;
                       });
    add("light-not-in-view-space", "the shader lights in view space but leaves the light position or direction in world space",
        [](Formulation& f) { f.geometry.light_left_in_world = true; });
    add("diffuse-two-sided", "the diffuse cosine is taken as |<n,l>| (two-sided) instead of clamped",
        [](Formulation& f) { f.composition.diffuse_cosine = DiffuseCosine::absolute; });
    add("half-lambert", "the diffuse cosine is wrapped (0.5 <n,l> + 0.5, half-Lambert) instead of clamped",
        [](Formulation& f) { f.composition.diffuse_cosine = DiffuseCosine::half_lambert; });
    add("position-object-space", "the surface position is left in object space (no model matrix) for l and v",
        [](Formulation& f) { f.geometry.position_object_space = true; });
    add("light-reversed", "the light vector points from the light to the surface",
        [](Formulation& f) { f.geometry.light_vector = LightAsWritten::reversed; });
    add_every_form("light-not-normalised", "the light vector is not normalised",
                   [](Formulation& f) { f.geometry.light_normalised = false; });
    add("light-position-as-direction", "the light position is used as a direction (l = normalize(lightPosition))",
        [](Formulation& f) { f.geometry.light_vector = LightAsWritten::position_as_direction; });
    add("gamma-applied", "a gamma correction (pow(colour, 1/2.2)) is applied to the output",
        [](Formulation& f) { f.composition.gamma_applied = true; });
    if (spec) {
        add("view-reversed", "the view vector points from the camera to the surface",
            [](Formulation& f) { f.geometry.view_reversed = true; });
        add_both_clamps("view-not-normalised", "the view vector is not normalised",
                        [](Formulation& f) { f.geometry.view_normalised = false; });
        add("view-from-origin", "the view vector assumes the camera at the world origin (v = normalize(-p))",
            [](Formulation& f) { f.geometry.camera = CameraAsWritten::world_origin; });
        // Written two ways: only the position moved to view space, or all the
        // lighting in view space but the camera.
        add("view-mixed-spaces", "the view vector mixes spaces: the world camera minus the view-space position",
            [](Formulation& f) { f.geometry.view_mixed_spaces = true; });
        add("view-mixed-spaces", "the view vector mixes spaces: the world camera minus the view-space position",
            [](Formulation& f) { f.geometry.camera = CameraAsWritten::left_in_world; });
        add("diffuse-unclamped", "the diffuse cosine <n,l> is not clamped (the unlit side loses its ambient)",
            [](Formulation& f) { f.composition.diffuse_cosine = DiffuseCosine::unclamped; });
        add("ks-inside-pow", "ks is inside the power (pow(ks <r,v>, s) instead of ks pow(<r,v>, s))",
            [](Formulation& f) { f.composition.ks_inside_pow = true; });
        add("ks-omitted", "the specular term is not multiplied by ks", [](Formulation& f) { f.composition.ks_omitted = true; });
        add("kd-omitted", "the diffuse term is not multiplied by kd", [](Formulation& f) { f.composition.kd_omitted = true; });
        add("ambient-without-light-color", "the ambient term is not multiplied by the light colour",
            [](Formulation& f) { f.composition.ambient_without_light_color = true; });
        add("light-color-twice", "the light colour is applied twice to the ambient and diffuse terms",
            [](Formulation& f) { f.composition.light_color_twice = true; });
        if (!half) {
            add("reflect-wrong-sign", "the reflection uses reflect(l, n) instead of reflect(-l, n)",
                [](Formulation& f) { f.geometry.reflection = ReflectionAsWritten::wrong_sign; });
            add("reflect-from-clamped-dot", "the reflection is built from the clamped <n,l> (2 max(<n,l>,0) n - l)",
                [](Formulation& f) { f.geometry.reflection = ReflectionAsWritten::from_clamped_dot; });
            add("reflect-swapped", "the reflection swaps n and l (2 <n,l> l - n)",
                [](Formulation& f) { f.geometry.reflection = ReflectionAsWritten::swapped; });
            if (!flat)
                add_both_clamps("normal-normalised-in-reflect-only",
                                "the normal is normalised only inside the reflection; I_d gets it unnormalised",
                                [](Formulation& f) {
                                    f.geometry.renormalise_normal = false;
                                    f.geometry.normal_normalised_in_reflect_only = true;
                                });
        } else {
            add_both_clamps("half-not-normalised", "the half vector l + v is not normalised",
                            [](Formulation& f) { f.geometry.half_not_normalised = true; });
        }
        add("camera-from-view-translation", "the camera position is taken from the view matrix's translation column",
            [](Formulation& f) { f.geometry.camera = CameraAsWritten::view_translation; });
        add("camera-from-view-translation", "the camera position is taken from the view matrix's translation column",
            [](Formulation& f) { f.geometry.camera = CameraAsWritten::view_translation_negated; });
        add("phong-blinn-swapped", half ? "Phong's <r,v> is used instead of Blinn-Phong's <n,h>"
                                        : "Blinn-Phong's <n,h> is used instead of Phong's <r,v>",
            [](Formulation& f) { f.geometry.phong_blinn_swapped = true; });
        add("ambient-without-object-color", "the ambient term is not multiplied by the object colour",
            [](Formulation& f) { f.composition.ambient_without_object_color = true; });
        add("light-color-ignored", "the light colour is ignored", [](Formulation& f) { f.composition.light_color_ignored = true; });
        add("pow-negative-base", "pow() gets a negative base (unclamped dot product): NaN",
            [](Formulation& f) { f.composition.unclamped_pow_base = true; });
    }
    if (task == Task::gouraud) {
        add("per-fragment", "the model is evaluated per fragment, not per vertex (Gouraud)",
            [](Formulation& f) { f.geometry.stage = EvaluationStage::per_fragment; });
        add("gouraud-colour-flat", "the per-vertex colour is passed through a flat varying (the provoking vertex's colour)",
            [](Formulation& f) { f.geometry.colour_flat = true; });
    }
    if (task == Task::phong || task == Task::blinn_phong || task == Task::lambert)
        add("per-vertex", "the model is evaluated per vertex (Gouraud), not per fragment",
            [](Formulation& f) { f.geometry.stage = EvaluationStage::per_vertex; });
    if (flat) {
        add("face-normal-flipped", "the face normal points away from the viewer",
            [](Formulation& f) { f.geometry.face_side = FaceSide::flipped; });
        add("flat-vertex-normals", "the interpolated vertex normal is used instead of the derivative face normal",
            [](Formulation& f) { f.geometry.face_normal = FaceNormal::interpolated; });
        add("flat-provoking-normal", "the provoking vertex's normal (a flat varying) is used instead of the face normal",
            [](Formulation& f) { f.geometry.face_normal = FaceNormal::provoking_vertex; });
        add("face-normal-object-space", "the face normal comes from the derivatives of the object-space position",
            [](Formulation& f) { f.geometry.face_normal_object_space = true; });
        add("face-normal-not-normalised", "the face normal cross(dFdx(p), dFdy(p)) is not normalised",
            [](Formulation& f) { f.geometry.face_normal_unnormalised = true; });
    }
    return out;
}

}  // namespace glint
