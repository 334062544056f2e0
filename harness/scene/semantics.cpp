#include "scene/semantics.hpp"

#include <algorithm>
#include <array>
#include <cctype>

#include <glm/gtc/type_ptr.hpp>
#include <glm/matrix.hpp>

namespace glint {
namespace {

Value of(const glm::dmat4& m) { return {GlslType::mat4, std::vector<double>(glm::value_ptr(m), glm::value_ptr(m) + 16)}; }
Value of(const glm::dmat3& m) { return {GlslType::mat3, std::vector<double>(glm::value_ptr(m), glm::value_ptr(m) + 9)}; }
Value of(const glm::dvec3& v) { return {GlslType::vec3, {v.x, v.y, v.z}}; }
Value of_float(double d) { return {GlslType::float_, {d}}; }
Value of_bool(bool b) { return {GlslType::bool_, {b ? 1.0 : 0.0}}; }
std::optional<Value> of_optional(const std::optional<double>& d) {
    if (!d) return std::nullopt;
    return of_float(*d);
}

glm::dmat3 upper3(const glm::dmat4& m) { return glm::dmat3(m); }

using S = Scene;
constexpr auto U = SemanticKind::uniform;
constexpr auto A = SemanticKind::attribute;

std::optional<Value> none(const S&) { return std::nullopt; }

// Sorted as ShaderLabWeb's dropdown sorts them, scene parameters after.
const std::array kSemantics{
    Semantic{"Camera Position", U, GlslType::vec3, [](const S& s) -> std::optional<Value> { return of(s.camera_position()); }},
    Semantic{"Camera Rotation", U, GlslType::mat3, [](const S& s) -> std::optional<Value> { return of(upper3(s.camera.camera_to_world())); }},
    Semantic{"Camera Target", U, GlslType::vec3, [](const S& s) -> std::optional<Value> { return of(s.camera.target); }},
    Semantic{"Canvas Height", U, GlslType::float_, [](const S& s) -> std::optional<Value> { return of_float(s.height); }},
    Semantic{"Canvas Width", U, GlslType::float_, [](const S& s) -> std::optional<Value> { return of_float(s.width); }},
    Semantic{"Far Clipping Plane", U, GlslType::float_, [](const S& s) -> std::optional<Value> { return of_float(s.camera.far_plane); }},
    Semantic{"Inverse Model Matrix", U, GlslType::mat4, [](const S& s) -> std::optional<Value> { return of(glm::inverse(s.model_matrix())); }},
    Semantic{"Inverse Projection Matrix", U, GlslType::mat4, [](const S& s) -> std::optional<Value> { return of(glm::inverse(s.projection_matrix())); }},
    Semantic{"Inverse View Matrix", U, GlslType::mat4, [](const S& s) -> std::optional<Value> { return of(s.camera.camera_to_world()); }},
    Semantic{"Model Matrix", U, GlslType::mat4, [](const S& s) -> std::optional<Value> { return of(s.model_matrix()); }},
    Semantic{"Model Position", U, GlslType::vec3, [](const S& s) -> std::optional<Value> { return of(s.model.position); }},
    Semantic{"Model Rotation Angle", U, GlslType::float_, [](const S& s) -> std::optional<Value> { return of_float(s.model.rotation_angle_deg); }},
    Semantic{"Model Rotation Axis", U, GlslType::vec3, [](const S& s) -> std::optional<Value> { return of(s.model.rotation_axis); }},
    Semantic{"Model Scale", U, GlslType::vec3, [](const S& s) -> std::optional<Value> { return of(s.model.scale); }},
    Semantic{"Model Transform", U, GlslType::mat3, [](const S& s) -> std::optional<Value> { return of(upper3(s.model_matrix())); }},
    Semantic{"Near Clipping Plane", U, GlslType::float_, [](const S& s) -> std::optional<Value> { return of_float(s.camera.near_plane); }},
    Semantic{"Normal Matrix", U, GlslType::mat3, [](const S& s) -> std::optional<Value> { return of(s.normal_matrix()); }},
    Semantic{"Orthographic FOV", U, GlslType::float_, [](const S& s) -> std::optional<Value> { return of_float(s.camera.orthographic_fov); }},
    Semantic{"Orthographic Projection?", U, GlslType::bool_, [](const S& s) -> std::optional<Value> { return of_bool(s.camera.projection == Projection::orthographic); }},
    Semantic{"Perspective FOV", U, GlslType::float_, [](const S& s) -> std::optional<Value> { return of_float(s.camera.perspective_fov_deg); }},
    Semantic{"Perspective Projection?", U, GlslType::bool_, [](const S& s) -> std::optional<Value> { return of_bool(s.camera.projection == Projection::perspective); }},
    Semantic{"Projection Matrix", U, GlslType::mat4, [](const S& s) -> std::optional<Value> { return of(s.projection_matrix()); }},
    // Time is pinned: a deterministic harness renders one frame at t = 0.
    Semantic{"Time in Milliseconds", U, GlslType::int_, [](const S&) -> std::optional<Value> { return Value{GlslType::int_, {0.0}}; }},
    Semantic{"View Matrix", U, GlslType::mat4, [](const S& s) -> std::optional<Value> { return of(s.view_matrix()); }},
    // Common outside ShaderLabWeb (LearnOpenGL, three.js).
    Semantic{"Model View Matrix", U, GlslType::mat4, [](const S& s) -> std::optional<Value> { return of(s.view_matrix() * s.model_matrix()); }},
    Semantic{"Model View Projection Matrix", U, GlslType::mat4, [](const S& s) -> std::optional<Value> { return of(s.projection_matrix() * s.view_matrix() * s.model_matrix()); }},
    Semantic{"View Normal Matrix", U, GlslType::mat3, [](const S& s) -> std::optional<Value> { return of(glm::transpose(glm::inverse(upper3(s.view_matrix() * s.model_matrix())))); }},
    // A headlight: a shader that puts its light at the camera. Binding it moves
    // each case's light there (a point light at the camera), for both paths.
    Semantic{"Headlight Position", U, GlslType::vec3, [](const S& s) -> std::optional<Value> { return of(s.camera_position()); }},
    // The scene's light and material.
    Semantic{"Light Position", U, GlslType::vec3, [](const S& s) -> std::optional<Value> {
        if (s.light.type != LightType::point) return std::nullopt;
        return of(s.light.position); }},
    Semantic{"Light Direction", U, GlslType::vec3, [](const S& s) -> std::optional<Value> {
        if (s.light.type != LightType::directional) return std::nullopt;
        return of(s.light.direction); }},
    Semantic{"Directional Light?", U, GlslType::bool_, [](const S& s) -> std::optional<Value> { return of_bool(s.light.type == LightType::directional); }},
    // The light-type switches' other spellings: true for a point light; an int 0 for a point light, 1 for a directional one.
    Semantic{"Point Light?", U, GlslType::bool_, [](const S& s) -> std::optional<Value> { return of_bool(s.light.type == LightType::point); }},
    Semantic{"Light Type", U, GlslType::int_, [](const S& s) -> std::optional<Value> {
        return Value{GlslType::int_, {s.light.type == LightType::directional ? 1.0 : 0.0}}; }},
    // One vec4 for either kind, as OpenGL's fixed pipeline had it: (p, 1) for
    // a point light, (d, 0) towards a directional one; with "Light Type" (or
    // the w itself) the shader tells them apart.
    Semantic{"Light Position or Direction", U, GlslType::vec4, [](const S& s) -> std::optional<Value> {
        if (s.light.type == LightType::point) return Value{GlslType::vec4, {s.light.position.x, s.light.position.y, s.light.position.z, 1.0}};
        return Value{GlslType::vec4, {s.light.direction.x, s.light.direction.y, s.light.direction.z, 0.0}}; }},
    // Each case's light in eye (view) space, for templates that light there:
    // V * (p, 1) for a point light, the upper 3x3 of V times the direction for a directional one.
    Semantic{"View Light Position", U, GlslType::vec3, [](const S& s) -> std::optional<Value> {
        if (s.light.type != LightType::point) return std::nullopt;
        return of(glm::dvec3(s.view_matrix() * glm::dvec4(s.light.position, 1.0))); }},
    Semantic{"View Light Direction", U, GlslType::vec3, [](const S& s) -> std::optional<Value> {
        if (s.light.type != LightType::directional) return std::nullopt;
        return of(upper3(s.view_matrix()) * s.light.direction); }},
    // Lambert's model is objectColor * 1 * <n,l>: a shader that writes the
    // handout's k_d, or a light colour, gets the model's own 1 and white.
    Semantic{"Light Color", U, GlslType::vec3, [](const S& s) -> std::optional<Value> {
        if (!s.light.color && s.task == Task::lambert) return of(glm::dvec3(1.0));
        if (!s.light.color) return std::nullopt;
        return of(*s.light.color); }},
    Semantic{"Object Color", U, GlslType::vec3, [](const S& s) -> std::optional<Value> { return of(s.material.object_color); }},
    Semantic{"Ambient", U, GlslType::float_, [](const S& s) { return of_optional(s.material.ka); }},
    Semantic{"Diffuse", U, GlslType::float_, [](const S& s) {
        return s.task == Task::lambert && !s.material.kd ? of_optional(std::optional<double>(1.0)) : of_optional(s.material.kd); }},
    Semantic{"Specular", U, GlslType::float_, [](const S& s) { return of_optional(s.material.ks); }},
    Semantic{"Shininess", U, GlslType::float_, [](const S& s) { return of_optional(s.material.shininess); }},
    // Vertex attributes.
    Semantic{"Vertex Position", A, GlslType::vec3, none, AttributeSemantic::position},
    Semantic{"Vertex Normal", A, GlslType::vec3, none, AttributeSemantic::normal},
    Semantic{"Vertex Texture Coordinates", A, GlslType::vec2, none, AttributeSemantic::texture_coordinates},
};

bool iequals(std::string_view a, std::string_view b) {
    return a.size() == b.size() && std::equal(a.begin(), a.end(), b.begin(), [](char x, char y) {
               return std::tolower(static_cast<unsigned char>(x)) == std::tolower(static_cast<unsigned char>(y));
           });
}

// vec3 semantics that have a vec4 form, and its w.
struct Vec4Form {
    std::string_view semantic;
    double w;
};
constexpr std::array kVec4Forms{
    Vec4Form{"Camera Position", 1.0}, Vec4Form{"Camera Target", 1.0},      Vec4Form{"Model Position", 1.0},
    Vec4Form{"Light Position", 1.0},  Vec4Form{"Headlight Position", 1.0}, Vec4Form{"Light Direction", 0.0},
    Vec4Form{"Model Rotation Axis", 0.0}, Vec4Form{"Light Color", 1.0},    Vec4Form{"Object Color", 1.0},
    Vec4Form{"View Light Position", 1.0}, Vec4Form{"View Light Direction", 0.0},
};

// mat4 semantics of affine transforms, whose upper 3x3 is a meaningful mat3
// (a projection's is not).
constexpr std::array<std::string_view, 5> kAffineMat4{"Model Matrix", "View Matrix", "Inverse View Matrix",
                                                      "Inverse Model Matrix", "Model View Matrix"};

// mat3 semantics with a mat4 form. A normal matrix's is the 4x4
// inverse-transpose of its matrix, as WebGL2 Fundamentals' u_worldInverseTranspose
// (its upper 3x3 is the mat3 form); a rotation's is the 4x4 with no translation.
struct Mat4Form {
    std::string_view semantic;
    glm::dmat4 (*matrix)(const S&);
};
const std::array kMat4Forms{
    Mat4Form{"Normal Matrix", [](const S& s) { return glm::transpose(glm::inverse(s.model_matrix())); }},
    Mat4Form{"View Normal Matrix", [](const S& s) { return glm::transpose(glm::inverse(s.view_matrix() * s.model_matrix())); }},
    Mat4Form{"Camera Rotation", [](const S& s) { return glm::dmat4(upper3(s.camera.camera_to_world())); }},
    Mat4Form{"Model Transform", [](const S& s) { return glm::dmat4(upper3(s.model_matrix())); }},
};

// The material's reflection coefficients, which courses also write as vec3
// colours (LearnOpenGL's material.ambient/diffuse/specular); other floats
// (a canvas size, a field of view) have no meaning as a colour.
bool grey_coefficient(const Semantic& semantic) {
    return semantic.name == "Ambient" || semantic.name == "Diffuse" || semantic.name == "Specular";
}

const Mat4Form* mat4_form(const Semantic& semantic) {
    for (const auto& f : kMat4Forms)
        if (f.semantic == semantic.name) return &f;
    return nullptr;
}

bool affine_mat4(const Semantic& semantic) {
    return std::find(kAffineMat4.begin(), kAffineMat4.end(), semantic.name) != kAffineMat4.end();
}

struct DefaultName {
    std::string_view variable;
    std::string_view semantic;
};

constexpr std::array kContract{
    DefaultName{"mMatrix", "Model Matrix"},
    DefaultName{"vMatrix", "View Matrix"},
    DefaultName{"pMatrix", "Projection Matrix"},
    DefaultName{"cameraPosition", "Camera Position"},
    DefaultName{"lightPosition", "Light Position"},
    DefaultName{"lightDirection", "Light Direction"},
    DefaultName{"directionalLight", "Directional Light?"},
    // Switches whose name says which value means directional (an int
    // `lightType` does not: 0 is a point light in one course, a directional one in another).
    DefaultName{"isDirectional", "Directional Light?"},
    DefaultName{"isDirectionalLight", "Directional Light?"},
    DefaultName{"uDirectional", "Directional Light?"},
    DefaultName{"u_directional", "Directional Light?"},
    DefaultName{"uIsDirectional", "Directional Light?"},
    DefaultName{"u_isDirectional", "Directional Light?"},
    DefaultName{"uDirectionalLight", "Directional Light?"},
    DefaultName{"u_directionalLight", "Directional Light?"},
    DefaultName{"lightColor", "Light Color"},
    DefaultName{"objectColor", "Object Color"},
    DefaultName{"ka", "Ambient"},
    DefaultName{"kd", "Diffuse"},
    DefaultName{"ks", "Specular"},
    DefaultName{"shininess", "Shininess"},
    DefaultName{"vertexPosition", "Vertex Position"},
    DefaultName{"vertexNormal", "Vertex Normal"},
    DefaultName{"vertexTextureCoordinates", "Vertex Texture Coordinates"},
};

// three.js's built-in uniforms and attributes (the ShaderMaterial prelude; a
// RawShaderMaterial declares them itself). Its normalMatrix is the VIEW normal matrix.
constexpr std::array kThreeJs{
    DefaultName{"modelMatrix", "Model Matrix"},
    DefaultName{"modelViewMatrix", "Model View Matrix"},
    DefaultName{"projectionMatrix", "Projection Matrix"},
    DefaultName{"viewMatrix", "View Matrix"},
    DefaultName{"normalMatrix", "View Normal Matrix"},
    DefaultName{"cameraPosition", "Camera Position"},
    DefaultName{"isOrthographic", "Orthographic Projection?"},
    DefaultName{"position", "Vertex Position"},
    DefaultName{"normal", "Vertex Normal"},
    DefaultName{"uv", "Vertex Texture Coordinates"},
};

}  // namespace

std::span<const Semantic> all_semantics() { return kSemantics; }

std::optional<double> vec4_w(const Semantic& semantic) {
    for (const auto& f : kVec4Forms)
        if (f.semantic == semantic.name) return f.w;
    return std::nullopt;
}

bool provides(const Semantic& semantic, GlslType type) {
    if (semantic.type == type) return true;
    if (semantic.kind != SemanticKind::uniform) return false;
    if (semantic.type == GlslType::vec3 && type == GlslType::vec4) return vec4_w(semantic).has_value();
    if (semantic.type == GlslType::mat4 && type == GlslType::mat3) return affine_mat4(semantic);
    if (semantic.type == GlslType::mat3 && type == GlslType::mat4) return mat4_form(semantic) != nullptr;
    // A material coefficient as a grey vec3 (`uniform vec3 material_specular` <- Specular: ks, ks, ks).
    if (semantic.type == GlslType::float_ && type == GlslType::vec3) return grey_coefficient(semantic);
    // A flag as an int or float 0/1 (`uniform int lightType`, `uniform float isDirectional`).
    if (semantic.type == GlslType::bool_) return type == GlslType::int_ || type == GlslType::float_;
    if (semantic.type == GlslType::int_) return type == GlslType::float_;
    return false;
}

std::optional<Value> evaluate_as(const Semantic& semantic, GlslType type, const Scene& scene) {
    std::optional<Value> v = semantic.evaluate(scene);
    if (!v || semantic.type == type) return v;
    if (semantic.type == GlslType::bool_ || semantic.type == GlslType::int_) {
        v->type = type;  // 0 or 1
        return v;
    }
    if (semantic.type == GlslType::float_ && type == GlslType::vec3) return Value{type, {v->data[0], v->data[0], v->data[0]}};
    if (type == GlslType::vec4) {
        v->type = GlslType::vec4;
        v->data.push_back(vec4_w(semantic).value_or(1.0));
        return v;
    }
    if (type == GlslType::mat3) {
        glm::dmat4 m;
        std::copy(v->data.begin(), v->data.end(), glm::value_ptr(m));
        return of(upper3(m));
    }
    if (const Mat4Form* f = mat4_form(semantic); f && type == GlslType::mat4) return of(f->matrix(scene));
    return std::nullopt;
}

LightRole light_role(const Semantic& semantic) {
    const std::string_view n = semantic.name;
    if (n == "Light Position" || n == "View Light Position") return LightRole::point;
    if (n == "Light Direction" || n == "View Light Direction") return LightRole::directional;
    // A vec4 whose w is the kind carries both: it is a switch as much as a vector.
    if (n == "Directional Light?" || n == "Point Light?" || n == "Light Type" || n == "Light Position or Direction")
        return LightRole::light_type;
    return LightRole::none;
}

const Semantic* find_semantic(std::string_view name) {
    for (const auto& s : kSemantics)
        if (iequals(s.name, name)) return &s;
    return nullptr;
}

const Semantic* default_semantic_for(std::string_view variable_name, Convention convention) {
    if (convention != Convention::shaderlab)
        for (const auto& d : kThreeJs)
            if (d.variable == variable_name) return find_semantic(d.semantic);
    for (const auto& d : kContract)
        if (d.variable == variable_name) return find_semantic(d.semantic);
    return nullptr;
}

}  // namespace glint
