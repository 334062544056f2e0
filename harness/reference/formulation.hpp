#pragma once
// A formulation is one way of writing a task's model in a shader: the
// handout's reference, one of the few variants the handout allows, or one of
// the known mistakes. The CPU reference evaluates any of them with the same
// code, so variants and mistakes are data, not copies of the model.
//
// A formulation has two halves. Its geometry says how the shader arrives at
// the vectors and the two cosines the lighting equation needs (where n, l, v
// come from, which stage evaluates them); its composition says how the terms
// I_a, I_d, I_s are weighted and combined into a colour. Formulations with the
// same geometry share one evaluation of it (reference/shading_samples.hpp), so
// a variant that only recombines the terms costs a pow per pixel, not a re-shade.
#include <optional>
#include <string>
#include <vector>

#include "scene/task.hpp"
#include "shader/repair_edit.hpp"

namespace glint {

enum class EvaluationStage { per_vertex, per_fragment, per_face };
EvaluationStage evaluation_stage(Task task);

// How the vertex stage transforms the normal. inverse(M) and inverse(V M)
// are the inverse-transpose with the transpose forgotten: the first in a
// shader lighting in world space, the second in one lighting in view space.
enum class NormalTransform { inverse_transpose, model_matrix, none, inverse_model, inverse_model_view };

// Where the flat task's face normal comes from.
enum class FaceNormal {
    derivative,        // cross(dFdx(p), dFdy(p)): the reference
    interpolated,      // the smooth vertex normal, as Phong would use it
    provoking_vertex,  // the last vertex's normal through a `flat` varying
    window_derivative, // cross(dFdx(gl_FragCoord.xyz), dFdy(...)): the window-space plane's normal, used as a world one
    normal_derivative, // cross(dFdx(vNormal), dFdy(vNormal)): the derivatives of the interpolated vertex normal
};

// Which way the flat task's face normal points; one of these, as a shader
// orients it once.
enum class FaceSide {
    towards_viewer,  // the side the viewer sees: the reference
    outward,         // accepted: like the mesh's normals, also on a visible back face
    flipped,         // away from the viewer
};

// How a shader forms l from the light uniform L: one expression of these.
enum class LightAsWritten {
    to_light,               // L - p for a point light, L for a directional one: the reference
    reversed,               // p - L (or -L): from the light to the surface
    position_as_direction,  // L for a point light too: l = normalize(lightPosition)
    direction_as_position,  // L - p for a directional light too: its direction taken as a point
};

// Which position a shader measures l and v from, when not the world position.
enum class PositionAsWritten {
    world,   // the reference
    object,  // the object-space vertex position (no model matrix)
    clip,    // gl_Position's xyz (P V M p), passed on as the position
    ndc,     // gl_Position.xyz / gl_Position.w, per vertex
};

// How a shader writes Phong's reflection vector r: one expression of these.
enum class ReflectionAsWritten {
    handout,           // normalize(2 <n,l> n - l): the reference
    builtin,           // reflect(-l, n): the same, but unnormalised when n or l is
    wrong_sign,        // reflect(l, n) instead of reflect(-l, n)
    from_clamped_dot,  // normalize(2 max(<n,l>, 0) n - l)
    swapped,           // normalize(2 <n,l> l - n): n reflected about l
};

// How a shader keeps a cosine in range: the handout's clamp(x, 0, 1), or
// max(x, 0). They agree for unit vectors; they differ once a mistake leaves a
// vector unnormalised (an unnormalised normal brightens under max).
enum class DotClamp { clamp01, max0 };

// Where the shader's camera position comes from.
enum class CameraAsWritten {
    position,                 // the camera position: the reference
    world_origin,             // v = normalize(-p): the camera assumed at the origin
    view_translation,         // vMatrix[3].xyz taken as the camera position
    view_translation_negated, // -vMatrix[3].xyz (right only for an unrotated camera)
    left_in_world,            // lighting in view space, the camera position not transformed to it
};

// How I_d's cosine is written: the handout clamps it; students also leave it
// unclamped (the unlit side eats the ambient), take its absolute value
// ("two-sided"), or wrap it (Valve's half-Lambert, 0.5 <n,l> + 0.5).
enum class DiffuseCosine { clamped, unclamped, absolute, half_lambert };

struct Geometry {
    std::optional<EvaluationStage> stage;  // per-vertex for per-fragment, or the reverse
    // --- the normal ---
    NormalTransform normal_transform = NormalTransform::inverse_transpose;
    bool renormalise_normal = true;            // after the transform (per-vertex) or the interpolation
    bool normal_normalised_per_vertex = false; // per-fragment tasks: normalised before interpolation too
    bool normal_normalised_in_reflect_only = false;  // I_d gets the unnormalised normal, reflect() a normalised one
    FaceNormal face_normal = FaceNormal::derivative;
    FaceSide face_side = FaceSide::towards_viewer;
    // --- the surface point, the light and the camera ---
    PositionAsWritten position = PositionAsWritten::world;
    LightAsWritten light_vector = LightAsWritten::to_light;
    bool light_normalised = true;
    bool light_left_in_world = false;          // lighting in view space, the light not transformed to it
    bool light_in_view_space = false;          // lighting in world space, the light alone transformed by V
    bool normal_in_view_space = false;         // the normal (or face normal) in view space, l and v in world space
    bool face_normal_object_space = false;     // flat: the derivatives of the object-space position
    bool face_normal_unnormalised = false;     // flat: cross(dFdx(p), dFdy(p)) as it is, about a pixel's footprint long
    bool view_reversed = false;
    bool view_normalised = true;
    CameraAsWritten camera = CameraAsWritten::position;
    bool view_mixed_spaces = false;            // the world camera minus the view-space position
    // --- the specular vector ---
    bool phong_blinn_swapped = false;
    ReflectionAsWritten reflection = ReflectionAsWritten::handout;
    bool half_not_normalised = false;          // h = l + v
    bool diffuse_from_half = false;            // I_d's cosine is <n,h>, not <n,l>
    // --- interpolation ---
    bool colour_flat = false;                  // per-vertex colour through a `flat` varying (the provoking vertex's)
    bool specular_per_fragment = false;        // per-vertex task: I_a + I_d per vertex, I_s per fragment

    bool operator==(const Geometry&) const = default;
};

struct Composition {
    // --- choices the handout leaves open (accepted variants) ---
    bool specular_times_object_color = false;  // "I_s is sometimes only multiplied with the light color"
    double exponent_factor = 1.0;              // Blinn-Phong's s' = 4s heuristic
    bool gate_specular_by_diffuse = false;     // no highlight where <n,l> <= 0
    bool colour_clamped = false;               // Gouraud: the vertex colour clamped to [0,1] before interpolation
    // --- known mistakes ---
    DotClamp dot_clamp = DotClamp::clamp01;
    DiffuseCosine diffuse_cosine = DiffuseCosine::clamped;
    bool unclamped_pow_base = false;           // pow(<r,v>, s) with a negative base: NaN
    bool ks_inside_pow = false;                // pow(ks <r,v>, s)
    bool specular_times_diffuse = false;       // I_s multiplied by the clamped <n,l>
    bool ambient_without_object_color = false;
    bool ambient_without_light_color = false;
    bool light_color_twice = false;            // (I_a + I_d) objectColor lightColor^2
    bool light_color_ignored = false;
    bool kd_omitted = false;                   // a coefficient left out (taken as 1)
    bool ks_omitted = false;
    bool gamma_applied = false;                // pow(colour, 1/2.2) on the output

    bool operator==(const Composition&) const = default;
};

struct Formulation {
    std::string name = "reference";  // kebab-case, what `diagnosis.mistake` says; never shown to a student
    // A mistake's words for a student, both sentences: what is wrong ("the
    // normal is not normalised again after interpolation") and the change to
    // make in the code ("normalise the interpolated normal in the fragment
    // shader before using it"). Two mistakes that draw the same image share a
    // sentence joined by "or".
    std::string description;
    std::string advice;
    // The repair edits that undo the mistake, likeliest first: the repair
    // search tries them before any other.
    std::vector<RepairEdit> undone_by;
    Geometry geometry;
    Composition composition;

    EvaluationStage stage_for(Task task) const { return geometry.stage.value_or(evaluation_stage(task)); }
};

// The reference first, then every accepted variant of the task (all
// combinations of the handout's open choices that apply to it).
std::vector<Formulation> accepted_formulations(Task task);

// Known mistakes that can occur in this task, each on top of the reference.
// A mistake whose image depends on how the shader clamps a cosine appears
// once per clamp, under one name.
std::vector<Formulation> mistake_catalogue(Task task);

bool has_specular(Task task);
bool uses_half_vector(Task task);

}  // namespace glint
