// ShaderLabWeb projects without GL: parsing both formats, uniform nesting,
// the bindings a project gives, its own case, and --param.
#include <gtest/gtest.h>

#include "project/project_case.hpp"
#include "project/project_file.hpp"
#include "scene/param_overrides.hpp"
#include "util/error.hpp"

namespace glint {
namespace {

const char* kCurrent = R"({
  "camera": {"position": [1, 2, 3], "target": [0, 0.5, 0], "nearClipping": 0.5, "farClipping": 50,
             "projection": "Orthographic", "perspectiveFov": 45, "orthographicFov": 4},
  "model": {"mesh": "cube", "position": [0, -1, 0], "rotationAxis": [1, 0, 0], "rotationAngle": -90,
            "scale": [2, 2, 2], "depthTest": "LESS", "faceCulling": ""},
  "passes": {
    "Model": {"base": {
      "shaders": {"vertex": {"source": "void main() {}\n"}, "fragment": {"source": "precision highp float;\n"}},
      "uniforms": {"value": {
        "mMatrix": {"attachment": "Model Matrix"},
        "camera": {"attachment": "Camera Matrix"},
        "ka": {"value": [0.25]},
        "lightPosition": {"value": [4, 5, 6]},
        "useBlinn": {"value": [true]},
        "tint": {"value": [1, 0.5, 0]},
        "tex": {"value": {"TEXTURE_2D": "data:image/png;base64,AAAA"}},
        "light": {"value": {"color": {"value": [1, 1, 1]}, "position": {"attachment": "Camera Position"}}},
        "weights": {"value": {"0": {"value": [0.5]}, "1": {"value": [2]}}},
        "lights": {"value": {"0": {"value": {"color": {"value": [0, 1, 0]}}}}},
        "prev": {"attachment": "Model/base Pass color"}
      }}}},
    "Quad": {"R2T": {"shaders": {}, "uniforms": {"value": {}}}}
  },
  "output": {"image": "Quad/R2T Pass color"}
})";

const ProjectUniform* find(const Project& p, const std::string& name) {
    for (const auto& u : p.uniforms)
        if (u.name == name) return &u;
    return nullptr;
}

TEST(ProjectFile, CurrentFormat) {
    const Project p = parse_project(kCurrent, "dir/my.json");
    EXPECT_FALSE(p.legacy);
    EXPECT_EQ(p.stem, "my");
    EXPECT_EQ(p.shaders.vertex.name, "dir/my.json:Model/base.vert");
    EXPECT_EQ(p.shaders.fragment.name, "dir/my.json:Model/base.frag");
    EXPECT_EQ(p.shaders.fragment.text, "precision highp float;\n");
    EXPECT_EQ(p.camera.position, glm::dvec3(1, 2, 3));
    EXPECT_EQ(p.camera.target, glm::dvec3(0, 0.5, 0));
    EXPECT_EQ(p.camera.near_plane, 0.5);
    EXPECT_EQ(p.camera.far_plane, 50.0);
    EXPECT_EQ(p.camera.projection, Projection::orthographic);
    EXPECT_EQ(p.camera.orthographic_fov, 4.0);
    EXPECT_EQ(p.model.position, glm::dvec3(0, -1, 0));
    EXPECT_EQ(p.model.rotation_axis, glm::dvec3(1, 0, 0));
    EXPECT_EQ(p.model.rotation_angle_deg, -90.0);
    EXPECT_EQ(p.model.scale, glm::dvec3(2.0));
    EXPECT_EQ(p.mesh.name, "cube");
    EXPECT_FALSE(p.mesh.uploaded);
    EXPECT_TRUE(p.warnings.empty());
}

TEST(ProjectFile, UniformStates) {
    const Project p = parse_project(kCurrent, "my.json");
    ASSERT_NE(find(p, "mMatrix"), nullptr);
    EXPECT_EQ(find(p, "mMatrix")->attachment, "Model Matrix");
    EXPECT_EQ(find(p, "camera")->attachment, "Inverse View Matrix");  // ShaderLabWeb's rename
    EXPECT_EQ(*find(p, "ka")->value, std::vector<double>{0.25});
    EXPECT_EQ(*find(p, "useBlinn")->value, std::vector<double>{1.0});
    EXPECT_EQ(*find(p, "tint")->value, (std::vector<double>{1, 0.5, 0}));
    EXPECT_TRUE(find(p, "tex")->texture);
    // Structs and arrays: one entry per member or element, named as GL names them.
    EXPECT_EQ(*find(p, "light.color")->value, (std::vector<double>{1, 1, 1}));
    EXPECT_EQ(find(p, "light.position")->attachment, "Camera Position");
    EXPECT_EQ(*find(p, "weights[0]")->value, std::vector<double>{0.5});
    EXPECT_EQ(*find(p, "weights[1]")->value, std::vector<double>{2});
    EXPECT_EQ(*find(p, "lights[0].color")->value, (std::vector<double>{0, 1, 0}));
    EXPECT_EQ(find(p, "light"), nullptr);
}

TEST(ProjectFile, LegacyFormat) {
    const Project p = parse_project(R"({
      "editor": {"base": {"vertex": {"source": "V"}, "fragment": {"source": "F"}},
                 "R2T": {"vertex": {"source": ""}, "fragment": {"source": ""}}},
      "uniforms": {"base": {"value": {"mMatrix": {"attachment": "Model Matrix"},
                                      "prev": {"attachment": "Base Pass color"}}},
                   "R2T": {"value": {"textureRendered": {"attachment": "Base Pass color"}}}},
      "camera": {"position": [0, 0, 10]},
      "model": {"mesh": "teapot"}})",
                                    "old.json");
    EXPECT_TRUE(p.legacy);
    EXPECT_EQ(p.shaders.vertex.text, "V");
    EXPECT_EQ(p.shaders.fragment.text, "F");
    EXPECT_EQ(find(p, "prev")->attachment, "Model/base Pass color");
    EXPECT_EQ(p.camera.position, glm::dvec3(0, 0, 10));
    // ShaderLabWeb's input fallbacks for what the state leaves out.
    EXPECT_EQ(p.camera.near_plane, 0.001);
    EXPECT_EQ(p.camera.far_plane, 10000.0);
    EXPECT_EQ(p.model.rotation_axis, glm::dvec3(0, 0, 1));
    EXPECT_EQ(p.mesh.name, "teapot");
}

TEST(ProjectFile, UploadedMeshAndRenderStateWarnings) {
    const Project p = parse_project(R"({"passes": {"Model": {"base": {"shaders": {"vertex": "V", "fragment": "F"}}}},
      "model": {"mesh": {"name": "bunny.obj", "content": "v 0 0 0\n"}, "faceCulling": "BACK", "depthTest": "ALWAYS"}})",
                                    "p.json");
    EXPECT_TRUE(p.mesh.uploaded);
    EXPECT_EQ(p.mesh.name, "bunny.obj");
    EXPECT_EQ(p.mesh.content, "v 0 0 0\n");
    EXPECT_EQ(p.warnings.size(), 2u);
}

void expect_input_error(const std::string& json, const std::string& fragment) {
    try {
        parse_project(json, "bad.json");
        FAIL() << "no error for " << json;
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
    }
}

TEST(ProjectFile, Errors) {
    expect_input_error("{\"camera\": [1, 2,\n 3", "bad.json:2:");
    expect_input_error("[]", "a ShaderLabWeb state is a JSON object");
    expect_input_error("{}", "neither passes.Model");
    expect_input_error(R"({"passes": {"Quad": {}}})", "passes.Model: missing");
    expect_input_error(R"({"passes": {"Model": {"base": {"shaders": {"vertex": {"source": "V"}}}}}})",
                       "passes.Model.base.shaders.fragment: missing");
    expect_input_error(R"({"passes": {"Model": {"base": {"shaders": {"vertex": "V", "fragment": "F"}}}},
                           "camera": {"position": [1, 2]}})",
                       "camera.position: expected an array of three numbers");
    expect_input_error(R"({"passes": {"Model": {"base": {"shaders": {"vertex": "V", "fragment": "F"}}}},
                           "camera": {"projection": "Fisheye"}})",
                       "\"Fisheye\" is not Perspective or Orthographic");
    expect_input_error(R"({"passes": {"Model": {"base": {"shaders": {"vertex": "V", "fragment": "F"},
                           "uniforms": {"value": {"ka": {"value": ["high"]}}}}}}})",
                       "passes.Model.base.uniforms.value.ka.value: expected numbers");
}

TEST(ProjectBinding, AttachmentsConstantsAndContractNames) {
    const Project p = parse_project(kCurrent, "my.json");
    const ProjectBinding b = bind_project(p, {{"tint", "Object Color"}});
    EXPECT_EQ(b.binds.at("mMatrix"), "Model Matrix");
    EXPECT_EQ(b.binds.at("camera"), "Inverse View Matrix");
    EXPECT_EQ(b.binds.at("light.position"), "Camera Position");
    // Plain values of names outside the contract are constants.
    EXPECT_EQ(b.binds.at("useBlinn"), "1");
    EXPECT_EQ(b.binds.at("light.color"), "1,1,1");
    EXPECT_EQ(b.binds.at("weights[1]"), "2");
    // The contract's names take each case's scene value; the user's --bind wins.
    EXPECT_EQ(b.binds.count("ka"), 0u);
    EXPECT_EQ(b.binds.count("lightPosition"), 0u);
    EXPECT_EQ(b.binds.at("tint"), "Object Color");
    EXPECT_EQ(b.from_project.count("tint"), 0u);
    // The pass texture and the uploaded image cannot be provided.
    ASSERT_EQ(b.warnings.size(), 2u);
    const std::string all = b.warnings[0] + "\n" + b.warnings[1];
    EXPECT_NE(all.find("uniform tex holds an uploaded image"), std::string::npos) << all;
    EXPECT_NE(all.find("uniform prev is attached to \"Model/base Pass color\""), std::string::npos) << all;
}

const char* kScene = R"({"passes": {"Model": {"base": {"shaders": {"vertex": "V", "fragment": "F"},
  "uniforms": {"value": {"lightPosition": {"value": [1, 2, 3]}, "lightDirection": {"value": [0, 0, 1]},
                         "directionalLight": {"value": [false]}, "objectColor": {"value": [0.5, 0.5, 1]},
                         "lightColor": {"value": [1, 1, 0.5]}, "ka": {"value": [0.2]}, "kd": {"value": [0.7]},
                         "ks": {"value": [0.4]}, "myShininess": {"value": [12]}}}}}},
  "camera": {"position": [0, 1, 5]}, "model": {"mesh": "quad"}})";

TEST(ProjectCase, SceneFromTheUniforms) {
    const Project p = parse_project(kScene, "scene.json");
    const ProjectCase lambert = project_case(p, Task::lambert, {}, {}, {});
    ASSERT_TRUE(lambert.c) << lambert.skipped;
    EXPECT_EQ(lambert.c->name, "project/scene");
    EXPECT_EQ(lambert.c->mesh.kind, MeshKind::plane);
    EXPECT_EQ(lambert.c->scene.width, 256);
    EXPECT_EQ(lambert.c->scene.light.type, LightType::point);
    EXPECT_EQ(lambert.c->scene.light.position, glm::dvec3(1, 2, 3));
    EXPECT_EQ(lambert.c->scene.material.object_color, glm::dvec3(0.5, 0.5, 1));
    EXPECT_FALSE(lambert.c->scene.light.color);
    EXPECT_EQ(lambert.c->scene.camera.position, glm::dvec3(0, 1, 5));

    // myShininess is no contract name: the Phong model lacks its exponent ...
    const ProjectCase phong = project_case(p, Task::phong, {}, {}, {});
    EXPECT_FALSE(phong.c);
    EXPECT_NE(phong.skipped.find("shininess"), std::string::npos) << phong.skipped;
    // ... unless --bind says what it is, or --param gives it.
    const ProjectCase bound = project_case(p, Task::phong, {{"myShininess", "Shininess"}}, {}, {});
    ASSERT_TRUE(bound.c) << bound.skipped;
    EXPECT_EQ(*bound.c->scene.material.shininess, 12.0);
    EXPECT_EQ(*bound.c->scene.light.color, glm::dvec3(1, 1, 0.5));
    EXPECT_EQ(*bound.c->scene.material.ka, 0.2);
    const ProjectCase param = project_case(p, Task::phong, {}, parse_param_flags({"shininess=5"}, Task::phong), {});
    ASSERT_TRUE(param.c) << param.skipped;
    EXPECT_EQ(*param.c->scene.material.shininess, 5.0);
}

TEST(ProjectCase, MeshesNeedAssets) {
    Project p = parse_project(kScene, "scene.json");
    p.mesh.name = "teapot";
    const ProjectCase c = project_case(p, Task::lambert, {}, {}, {});
    EXPECT_FALSE(c.c);
    EXPECT_NE(c.skipped.find("--assets"), std::string::npos);
    p.mesh.name = "origin";
    EXPECT_FALSE(project_case(p, Task::lambert, {}, {}, {}).c);
    p.mesh.name = "teapot";
    EXPECT_THROW(project_case(p, Task::lambert, {}, {}, {"/nonexistent-assets", ""}), InputError);
}

TEST(ParamOverrides, ParsesAndApplies) {
    const ParamOverrides p =
        parse_param_flags({"ka=0.1", "material.shininess=32", "light.direction=-1, 1, 1", "object_color=1,0.5,0"},
                          Task::phong);
    EXPECT_EQ(*p.ka, 0.1);
    EXPECT_EQ(*p.shininess, 32.0);
    EXPECT_EQ(*p.light_direction, glm::dvec3(-1, 1, 1));
    Scene s;
    s.task = Task::phong;
    s.light.type = LightType::point;
    s.light.position = {1, 2, 3};
    s.material.ka = 0.5;
    apply_param_overrides(p, s);
    EXPECT_EQ(s.light.type, LightType::directional);
    EXPECT_EQ(s.light.direction, glm::dvec3(-1, 1, 1));
    EXPECT_EQ(*s.material.ka, 0.1);
    EXPECT_EQ(s.material.object_color, glm::dvec3(1, 0.5, 0));
    EXPECT_FALSE(s.material.kd);
}

TEST(ParamOverrides, Rejects) {
    EXPECT_THROW(parse_param_flags({"shine=3"}, Task::phong), InputError);
    EXPECT_THROW(parse_param_flags({"ka"}, Task::phong), InputError);
    EXPECT_THROW(parse_param_flags({"ka=0.1,0.2"}, Task::phong), InputError);
    EXPECT_THROW(parse_param_flags({"light.color=1"}, Task::phong), InputError);
    EXPECT_THROW(parse_param_flags({"light.position=1,2,x"}, Task::phong), InputError);
    EXPECT_THROW(parse_param_flags({"light.direction=0,0,0"}, Task::phong), InputError);
    EXPECT_THROW(parse_param_flags({"ka=0.1", "material.ka=0.2"}, Task::phong), InputError);
    EXPECT_THROW(parse_param_flags({"light.position=1,2,3", "light.direction=0,0,1"}, Task::phong), InputError);
    EXPECT_THROW(parse_param_flags({"ks=0.5"}, Task::lambert), InputError);
    EXPECT_THROW(parse_param_flags({"light.color=1,1,1"}, Task::lambert), InputError);
    EXPECT_NO_THROW(parse_param_flags({"object_color=1,1,1", "light.position=0,0,5"}, Task::lambert));
}

}  // namespace
}  // namespace glint
