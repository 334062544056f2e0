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

namespace {

// A mistake's words for a student and the repair edits that undo it, likeliest first.
struct Words {
    const char* description;
    const char* advice;
    std::vector<RepairEdit> undone_by;
};

}  // namespace

std::vector<Formulation> mistake_catalogue(Task task) {
    using E = RepairEdit;
    std::vector<Formulation> out;
    const auto add = [&](const char* name, const Words& w, auto&& tweak) {
        Formulation f;
        f.name = name;
        f.description = w.description;
        f.advice = w.advice;
        f.undone_by = w.undone_by;
        tweak(f);
        out.push_back(f);
    };
    // Mistakes that leave a vector unnormalised give a different image under
    // max(dot, 0) than under the handout's clamp: both ways of writing it count.
    const auto add_both_clamps = [&](const char* name, const Words& w, auto&& tweak) {
        add(name, w, tweak);
        add(name, w, [&](Formulation& f) {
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
    const auto add_every_form = [&](const char* name, const Words& w, auto&& tweak) {
        add_both_clamps(name, w, tweak);
        if (!spec || half) return;
        add_both_clamps(name, w, [&](Formulation& f) {
            tweak(f);
            f.geometry.reflection = ReflectionAsWritten::builtin;
        });
    };
    if (!flat) {
        add("normal-object-space",
            {"the normal is used in object space: it is never transformed to world space",
             "multiply the normal by the normal matrix, the inverse transpose of the model matrix, before lighting with it",
             {E::inverse_transpose_normal, E::change_space}},
            [](Formulation& f) { f.geometry.normal_transform = NormalTransform::none; });
        add("normal-model-matrix",
            {"the normal is transformed by the model matrix, which bends it wherever the model is scaled unevenly",
             "transform the normal by the inverse transpose of the model matrix instead of the model matrix",
             {E::inverse_transpose_normal}},
            [](Formulation& f) { f.geometry.normal_transform = NormalTransform::model_matrix; });
        // Written in world space (inverse(M)) or in view space (inverse(V M)).
        const Words inverse{"the normal is transformed by the inverse of the model (or model-view) matrix without the transpose",
                            "transpose that inverse: transform the normal by transpose(inverse(matrix))",
                            {E::inverse_transpose_normal}};
        add("normal-inverse-not-transposed", inverse,
            [](Formulation& f) { f.geometry.normal_transform = NormalTransform::inverse_model; });
        add("normal-inverse-not-transposed", inverse,
            [](Formulation& f) { f.geometry.normal_transform = NormalTransform::inverse_model_view; });
        add_every_form("normal-not-renormalised",
                       {"the normal is not normalised again after it is transformed and interpolated, so its length varies",
                        "normalise the normal in the fragment shader, after interpolation, before any dot product with it",
                        {E::normalize_read}},
                       [](Formulation& f) { f.geometry.renormalise_normal = false; });
    }
    add("normal-view-space",
        flat ? Words{"the face normal comes from the derivatives of the view-space position while the light and view vectors are in world space",
                     "take the derivatives of the world-space position, or move the light and the camera to view space as well",
                     {E::swap_variable, E::change_space}}
             : spec ? Words{"the normal is transformed to view space while the light and view vectors stay in world space",
                            "transform the normal by the inverse transpose of the model matrix only, or move the light and the camera to view space as well",
                            {E::change_space, E::inverse_transpose_normal}}
             : Words{"the normal is transformed to view space while the light vector stays in world space",
                     "transform the normal by the inverse transpose of the model matrix only, or move the light to view space as well",
                     {E::change_space, E::inverse_transpose_normal}},
        [](Formulation& f) { f.geometry.normal_in_view_space = true; });
    if (per_fragment)
        add_every_form("normal-normalised-in-vertex-only",
                       {"the normal is normalised in the vertex shader but not again after interpolation, so it is shorter than 1 between vertices",
                        "normalise the interpolated normal again in the fragment shader",
                        {E::normalize_read}},
                       [](Formulation& f) {
                           f.geometry.normal_normalised_per_vertex = true;
                           f.geometry.renormalise_normal = false;
                       });
    add("light-not-in-view-space",
        {"the lighting is computed in view space, but the light's position or direction is still in world space",
         "multiply the light's position (or direction) by the view matrix too, or light everything in world space",
         {E::change_space}},
        [](Formulation& f) { f.geometry.light_left_in_world = true; });
    add("light-only-in-view-space",
        {"the light's position or direction is moved to view space while the normal and the surface position stay in world space",
         "use the light's position (or direction) as given, in world space, like the other vectors",
         {E::change_space}},
        [](Formulation& f) { f.geometry.light_in_view_space = true; });
    add("diffuse-two-sided",
        {"the diffuse cosine is taken as abs(dot(n, l)), which lights the side facing away from the light",
         "clamp the diffuse cosine with max(dot(n, l), 0.0) instead of taking its absolute value",
         {E::clamp_dot}},
        [](Formulation& f) { f.composition.diffuse_cosine = DiffuseCosine::absolute; });
    add("half-lambert",
        {"the diffuse cosine is wrapped as 0.5 * dot(n, l) + 0.5 (half-Lambert), which lights the side facing away from the light",
         "use max(dot(n, l), 0.0) as the diffuse cosine",
         {E::clamp_dot}},
        [](Formulation& f) { f.composition.diffuse_cosine = DiffuseCosine::half_lambert; });
    // Lambert has no view vector: the words name only the vectors the task has.
    add("position-object-space",
        {spec ? "the surface position used for the light and view vectors is the object-space vertex position, not transformed by the model matrix"
              : "the surface position used for the light vector is the object-space vertex position, not transformed by the model matrix",
         "multiply the vertex position by the model matrix and pass that world-space position to the lighting",
         {E::change_space}},
        [](Formulation& f) { f.geometry.position = PositionAsWritten::object; });
    if (!flat) {
        // gl_Position's xyz, or its xyz divided by w: either way projected, not world, coordinates.
        const Words clip{spec ? "the surface position used for the light and view vectors is the projected (clip-space or NDC) position, gl_Position"
                              : "the surface position used for the light vector is the projected (clip-space or NDC) position, gl_Position",
                         "pass the world-space position (model matrix times the vertex position) to the lighting, not the projected one",
                         {E::change_space, E::swap_variable}};
        add("position-clip-space", clip, [](Formulation& f) { f.geometry.position = PositionAsWritten::clip; });
        add("position-clip-space", clip, [](Formulation& f) { f.geometry.position = PositionAsWritten::ndc; });
    }
    add("light-reversed",
        {"the light vector points from the light to the surface instead of from the surface to the light",
         // lightDirection points towards the light (the handout's l): a directional light's l is itself, not its negation.
         "reverse the light vector so that it points from the surface to the light: lightPosition - position for a point light, "
         "lightDirection itself for a directional one (it already points towards the light)",
         // negate_vector first: it reverses every branch of the light vector at once (few places).
         {E::negate_vector, E::reverse_difference}},
        [](Formulation& f) { f.geometry.light_vector = LightAsWritten::reversed; });
    add_every_form("light-not-normalised",
                   {"the light vector is not normalised, so the diffuse term grows with the distance to the light",
                    "normalise the light vector before taking dot products with it",
                    {E::normalize_read}},
                   [](Formulation& f) { f.geometry.light_normalised = false; });
    add("light-position-as-direction",
        {"the light's position is used as a direction, as if the light were infinitely far away",
         "for a point light, take the light vector as normalize(lightPosition - position)",
         {E::change_space, E::add_factor, E::reverse_difference}},
        [](Formulation& f) { f.geometry.light_vector = LightAsWritten::position_as_direction; });
    add("light-direction-as-position",
        {"a directional light's direction is used as a position, so the light vector changes across the surface",
         "for a directional light, take the light vector as normalize(lightDirection), without subtracting the surface position",
         {E::change_space, E::remove_factor, E::swap_variable}},
        [](Formulation& f) { f.geometry.light_vector = LightAsWritten::direction_as_position; });
    add("gamma-applied",
        {"a gamma correction, pow(colour, 1.0 / 2.2), is applied to the output colour",
         "write the lit colour as it is, without the pow on the output",
         {E::drop_gamma_pow}},
        [](Formulation& f) { f.composition.gamma_applied = true; });
    if (spec) {
        add("view-reversed",
            {"the view vector points from the camera to the surface instead of from the surface to the camera",
             "reverse the view vector: normalize(cameraPosition - position)",
             {E::reverse_difference, E::negate_vector}},
            [](Formulation& f) { f.geometry.view_reversed = true; });
        add_both_clamps("view-not-normalised",
                        {"the view vector is not normalised, so the highlight changes with the distance to the camera",
                         "normalise the view vector before using it",
                         {E::normalize_read}},
                        [](Formulation& f) { f.geometry.view_normalised = false; });
        add("view-from-origin",
            {"the view vector assumes the camera is at the world origin: it is normalize(-position)",
             "use the camera position: v = normalize(cameraPosition - position)",
             {E::change_space, E::add_factor, E::swap_uniform}},
            [](Formulation& f) { f.geometry.camera = CameraAsWritten::world_origin; });
        // Written two ways: only the position moved to view space, or all the
        // lighting in view space but the camera.
        const Words mixed{"the view vector mixes spaces: a world-space camera position minus a view-space surface position",
                          "take both the camera and the surface position in the same space (in view space the camera is at the origin)",
                          {E::change_space}};
        add("view-mixed-spaces", mixed, [](Formulation& f) { f.geometry.view_mixed_spaces = true; });
        add("view-mixed-spaces", mixed, [](Formulation& f) { f.geometry.camera = CameraAsWritten::left_in_world; });
        add("diffuse-unclamped",
            {"the diffuse cosine dot(n, l) is not clamped, so it goes negative on the unlit side and darkens the ambient there",
             "clamp it: max(dot(n, l), 0.0)",
             {E::clamp_dot}},
            [](Formulation& f) { f.composition.diffuse_cosine = DiffuseCosine::unclamped; });
        add("ks-inside-pow",
            {"ks is inside the power: pow(ks * dot, shininess) instead of ks * pow(dot, shininess)",
             "multiply the result of pow by ks instead of its base",
             {E::remove_factor, E::add_factor}},
            [](Formulation& f) { f.composition.ks_inside_pow = true; });
        add("ks-omitted",
            {"the specular term is not multiplied by ks", "multiply the specular term by ks", {E::add_factor}},
            [](Formulation& f) { f.composition.ks_omitted = true; });
        add("kd-omitted",
            {"the diffuse term is not multiplied by kd", "multiply the diffuse term by kd", {E::add_factor}},
            [](Formulation& f) { f.composition.kd_omitted = true; });
        add("ambient-without-light-color",
            {"the ambient term is not multiplied by the light colour", "multiply the ambient term by lightColor",
             {E::add_factor}},
            [](Formulation& f) { f.composition.ambient_without_light_color = true; });
        add("light-color-twice",
            {"the light colour multiplies the ambient and diffuse terms twice",
             "multiply the ambient and diffuse terms by lightColor once",
             {E::remove_factor}},
            [](Formulation& f) { f.composition.light_color_twice = true; });
        add("specular-times-diffuse",
            {"the specular term is multiplied by the diffuse cosine dot(n, l), which dims the highlight",
             "drop the dot(n, l) factor from the specular term",
             {E::remove_factor}},
            [](Formulation& f) { f.composition.specular_times_diffuse = true; });
        if (!half) {
            add("reflect-wrong-sign",
                {"the reflection vector is reflect(l, n), which points into the surface",
                 "reflect the incoming direction: r = reflect(-l, n)",
                 {E::negate_reflect_incident}},
                [](Formulation& f) { f.geometry.reflection = ReflectionAsWritten::wrong_sign; });
            add("reflect-from-clamped-dot",
                {"the reflection vector is built from the clamped cosine, 2 * max(dot(n, l), 0.0) * n - l",
                 "build r from the unclamped cosine: r = 2.0 * dot(n, l) * n - l, or reflect(-l, n)",
                 {E::remove_factor, E::clamp_dot}},
                [](Formulation& f) { f.geometry.reflection = ReflectionAsWritten::from_clamped_dot; });
            add("reflect-swapped",
                {"the reflection vector swaps n and l: 2 * dot(n, l) * l - n reflects n about l",
                 "reflect l about n: r = 2.0 * dot(n, l) * n - l, or reflect(-l, n)",
                 {E::swap_reflect_arguments, E::swap_variable}},
                [](Formulation& f) { f.geometry.reflection = ReflectionAsWritten::swapped; });
            if (!flat)
                add_both_clamps("normal-normalised-in-reflect-only",
                                {"the normal is normalised only inside the reflection; the diffuse term gets it unnormalised",
                                 "normalise the normal once, before both the diffuse cosine and the reflection",
                                 {E::normalize_read}},
                                [](Formulation& f) {
                                    f.geometry.renormalise_normal = false;
                                    f.geometry.normal_normalised_in_reflect_only = true;
                                });
        } else {
            add_both_clamps("half-not-normalised",
                            {"the half vector l + v is not normalised", "normalise it: h = normalize(l + v)",
                             {E::normalize_read}},
                            [](Formulation& f) { f.geometry.half_not_normalised = true; });
            add("diffuse-from-half-vector",
                {"the diffuse cosine uses the half vector, dot(n, h), instead of the light vector",
                 "take the diffuse cosine as max(dot(n, l), 0.0); the half vector is for the specular term only",
                 {E::swap_variable}},
                [](Formulation& f) { f.geometry.diffuse_from_half = true; });
        }
        const Words translation{"the camera position is taken from the view matrix's translation column, which is not where the camera is",
                                "use the camera position uniform (or the inverse view matrix's translation)",
                                {E::change_space, E::swap_uniform, E::negate_vector}};
        add("camera-from-view-translation", translation,
            [](Formulation& f) { f.geometry.camera = CameraAsWritten::view_translation; });
        add("camera-from-view-translation", translation,
            [](Formulation& f) { f.geometry.camera = CameraAsWritten::view_translation_negated; });
        add("phong-blinn-swapped",
            half ? Words{"the highlight uses Phong's reflection vector, dot(r, v), instead of Blinn-Phong's half vector",
                         "use the half vector: pow(max(dot(n, h), 0.0), shininess) with h = normalize(l + v)",
                         {E::swap_variable}}
                 : Words{"the highlight uses Blinn-Phong's half vector, dot(n, h), instead of Phong's reflection vector",
                         "use the reflection vector: pow(max(dot(r, v), 0.0), shininess) with r = reflect(-l, n)",
                         {E::swap_variable}},
            [](Formulation& f) { f.geometry.phong_blinn_swapped = true; });
        add("ambient-without-object-color",
            {"the ambient term is not multiplied by the object colour", "multiply the ambient term by objectColor",
             {E::add_factor}},
            [](Formulation& f) { f.composition.ambient_without_object_color = true; });
        add("light-color-ignored",
            {"the light colour is not used: the colour is the same under a coloured light",
             "multiply the ambient and diffuse terms by lightColor * objectColor and the specular term by lightColor",
             {E::add_factor}},
            [](Formulation& f) { f.composition.light_color_ignored = true; });
        add("pow-negative-base",
            {"pow() gets a negative base: the specular cosine is not clamped before the power, which GLSL leaves undefined (NaN)",
             half ? "clamp the cosine before the power: pow(max(dot(n, h), 0.0), shininess)"
                  : "clamp the cosine before the power: pow(max(dot(r, v), 0.0), shininess)",
             {E::clamp_dot}},
            [](Formulation& f) { f.composition.unclamped_pow_base = true; });
    }
    if (task == Task::gouraud) {
        add("per-fragment",
            {"the lighting is computed in the fragment shader, per pixel, where Gouraud shading computes it per vertex",
             "compute the colour in the vertex shader and pass it to the fragment shader as a varying",
             {E::move_between_stages}},
            [](Formulation& f) { f.geometry.stage = EvaluationStage::per_fragment; });
        add("gouraud-colour-flat",
            {"the vertex colour is passed through a flat varying, so each triangle takes one vertex's colour",
             "drop the flat qualifier from the colour varying so it is interpolated",
             {E::drop_flat_qualifier}},
            [](Formulation& f) { f.geometry.colour_flat = true; });
        add("gouraud-specular-per-fragment",
            {"the specular term is computed in the fragment shader while the ambient and diffuse terms are computed per vertex",
             "compute the specular term in the vertex shader too and add it to the vertex colour",
             {E::move_between_stages}},
            [](Formulation& f) { f.geometry.specular_per_fragment = true; });
    }
    if (task == Task::phong || task == Task::blinn_phong || task == Task::lambert)
        add("per-vertex",
            {"the lighting is computed in the vertex shader and the colour interpolated (Gouraud shading), not per fragment",
             "pass the normal and the position to the fragment shader and compute the lighting there",
             {E::move_between_stages}},
            [](Formulation& f) { f.geometry.stage = EvaluationStage::per_vertex; });
    if (flat) {
        add("face-normal-flipped",
            {"the face normal points away from the viewer", "negate the face normal (or swap the cross product's arguments)",
             {E::negate_vector, E::swap_reflect_arguments}},
            [](Formulation& f) { f.geometry.face_side = FaceSide::flipped; });
        add("flat-vertex-normals",
            {"the interpolated vertex normal is used, so the shading is smooth instead of one colour per face",
             "use the face normal normalize(cross(dFdx(position), dFdy(position))) of the world-space position",
             {E::swap_variable}},
            [](Formulation& f) { f.geometry.face_normal = FaceNormal::interpolated; });
        add("flat-provoking-normal",
            {"a flat varying passes one vertex's normal, which is not the face's normal",
             "compute the face normal in the fragment shader as normalize(cross(dFdx(position), dFdy(position)))",
             {E::swap_variable, E::drop_flat_qualifier}},
            [](Formulation& f) { f.geometry.face_normal = FaceNormal::provoking_vertex; });
        add("face-normal-object-space",
            {"the face normal comes from the derivatives of the object-space position, so it is not in world space",
             "take the derivatives of the world-space position (model matrix times the vertex position)",
             {E::swap_variable, E::change_space}},
            [](Formulation& f) { f.geometry.face_normal_object_space = true; });
        add("face-normal-from-fragcoord",
            {"the face normal comes from the derivatives of gl_FragCoord, a window-space position, not the world-space one",
             "take the derivatives of the world-space position passed from the vertex shader",
             {E::swap_variable}},
            [](Formulation& f) { f.geometry.face_normal = FaceNormal::window_derivative; });
        // Both ways the vertex stage may pass the normal: normalised or not
        // (they differ under a non-uniform scale, where M^-T n is not unit).
        for (const bool normalised : {false, true})
            add("face-normal-from-normal-derivatives",
                {"the face normal comes from the derivatives of the interpolated normal, cross(dFdx(normal), dFdy(normal)), instead of the position's: it points the right way only where the surface curves like a sphere",
                 "take the derivatives of the world-space position instead: normalize(cross(dFdx(position), dFdy(position)))",
                 {E::swap_variable}},
                [normalised](Formulation& f) {
                    f.geometry.face_normal = FaceNormal::normal_derivative;
                    f.geometry.normal_normalised_per_vertex = normalised;
                });
        add("face-normal-not-normalised",
            {"the face normal cross(dFdx(p), dFdy(p)) is not normalised, and its length is tiny",
             "normalise it: normalize(cross(dFdx(p), dFdy(p)))",
             {E::normalize_read}},
            [](Formulation& f) { f.geometry.face_normal_unnormalised = true; });
    }
    return out;
}

}  // namespace glint
