// The diagnosis from shader facts (diagnose/shader_fact_diagnosis.cpp) over
// every correct shader glint has: the bundled reference shaders and each
// task's valid corpus, bound as their args.txt binds them. A fact that fires
// on any of them would name a mistake in a shader that has none, the moment
// something else made it fail. The buggy corpus shaders written for the facts
// must get theirs.
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "diagnose/shader_fact_diagnosis.hpp"
#include "shader/convention.hpp"
#include "shader/glslang_validator.hpp"

namespace glint {
namespace {

namespace fs = std::filesystem;

struct Checked {
    bool ok = false;
    bool analysed = false;
    std::optional<Diagnosis> diagnosis;
};

// As `glint check` prepares the pair: args.txt's --bind and --convention, the
// convention's prelude, glslang, the binding.
// NOLINTNEXTLINE(bugprone-easily-swappable-parameters): vertex, fragment, args, the order of every glint check
Checked check_pair(const fs::path& vert, const fs::path& frag, const fs::path& args) {
    std::vector<std::string> binds;
    Convention convention = Convention::shaderlab;
    if (fs::exists(args)) {
        std::ifstream in(args);
        std::vector<std::string> lines;
        for (std::string l; std::getline(in, l);) lines.push_back(l);
        for (size_t i = 0; i + 1 < lines.size(); ++i) {
            if (lines[i] == "--bind") binds.push_back(lines[i + 1]);
            if (lines[i] == "--convention") convention = parse_convention(lines[i + 1]).value_or(convention);
        }
    }
    const ShaderPair compiled =
        apply_convention(convention, {read_shader_file(vert.string()), read_shader_file(frag.string())});
    const ValidationResult r = validate_with_glslang(compiled);
    Checked c;
    c.ok = r.ok;
    if (!r.ok) return c;
    c.analysed = r.facts.analysed;
    const BindOverrides overrides = parse_bind_flags(binds);
    const Binding binding = resolve_binding(r.reflection, overrides, convention);
    c.diagnosis = shader_fact_diagnosis(r.facts, light_uniforms(r.facts, binding, overrides, convention), vert.string());
    return c;
}

TEST(FactDiagnosis, NoCorrectShaderGetsOne) {
    const fs::path root = GLINT_SOURCE_DIR;
    int pairs = 0, analysed = 0;
    for (const auto& e : fs::directory_iterator(root / "shaders")) {
        if (e.path().extension() != ".vert") continue;
        const Checked c = check_pair(e.path(), fs::path(e.path()).replace_extension(".frag"), "");
        EXPECT_TRUE(c.ok) << e.path();
        EXPECT_TRUE(c.analysed) << e.path();
        EXPECT_FALSE(c.diagnosis) << e.path() << ": " << (c.diagnosis ? c.diagnosis->description : "");
        ++pairs;
        analysed += c.analysed;
    }
    for (const auto& task : fs::directory_iterator(root / "tests/corpus")) {
        if (!fs::exists(task.path() / "valid")) continue;
        for (const auto& e : fs::directory_iterator(task.path() / "valid")) {
            const Checked c = check_pair(e.path() / "shader.vert", e.path() / "shader.frag", e.path() / "args.txt");
            EXPECT_TRUE(c.ok) << e.path();
            EXPECT_FALSE(c.diagnosis) << e.path() << ": " << (c.diagnosis ? c.diagnosis->description : "");
            ++pairs;
            analysed += c.analysed;
        }
    }
    std::cout << "fact diagnosis: " << pairs << " correct pairs, " << analysed << " analysed, 0 diagnosed\n";
    EXPECT_GT(pairs, 100);
    EXPECT_GT(analysed, pairs * 9 / 10);  // the walk follows nearly all of them, not "unknown" for all
}

TEST(FactDiagnosis, TheFactsCorpusShadersGetTheirs) {
    const fs::path corpus = fs::path(GLINT_SOURCE_DIR) / "tests/corpus";
    const std::pair<const char*, const char*> expected[] = {
        {"phong/buggy/varying-normal-never-written", "varying-never-written"},
        {"gouraud/buggy/varying-colour-shadowed-by-local", "varying-never-written"},
        {"lambert/buggy/output-ignores-light", "output-ignores-light"},
    };
    for (const auto& [dir, name] : expected) {
        const fs::path d = corpus / dir;
        const Checked c = check_pair(d / "shader.vert", d / "shader.frag", d / "args.txt");
        ASSERT_TRUE(c.diagnosis) << dir;
        EXPECT_EQ(c.diagnosis->name, name) << dir;
    }
    const fs::path phong = corpus / "phong/buggy/varying-normal-never-written";
    const Checked c = check_pair(phong / "shader.vert", phong / "shader.frag", "");
    EXPECT_EQ(c.diagnosis->description,
              "`fragmentNormalWorld` is never written in the vertex shader (shader.vert: declared at line 12), so the "
              "fragment shader reads an undefined value");
    EXPECT_EQ(c.diagnosis->advice, "assign it in main() of the vertex shader");
}

TEST(FactDiagnosis, AHeadlightOrAHardCodedLightGivesNoLightFact) {
    // The colour depends on no light uniform, but the light is the camera or a constant.
    const std::string vert = "#version 300 es\nin vec3 vertexPosition;\nin vec3 vertexNormal;\nuniform mat4 mvp;\n"
                             "out vec3 n;\nvoid main() { n = vertexNormal; gl_Position = mvp * vec4(vertexPosition, 1.0); }\n";
    const std::string frag = "#version 300 es\nprecision highp float;\nin vec3 n;\nuniform vec3 objectColor;\n"
                             "uniform vec3 lightPosition;\nout vec4 c;\n"
                             "void main() { c = vec4(objectColor * max(dot(normalize(n), vec3(0.0, 0.0, 1.0)), 0.0), 1.0); }\n";
    const ValidationResult r = validate_with_glslang({{"v", vert}, {"f", frag}});
    ASSERT_TRUE(r.ok);
    const BindOverrides none;
    const Binding binding = resolve_binding(r.reflection, {{"mvp", "Model View Projection Matrix"}});
    const LightUniforms light = light_uniforms(r.facts, binding, none, Convention::shaderlab);
    EXPECT_EQ(light.placement, std::vector<std::string>{"lightPosition"});  // declared, inactive, bound by its name
    ASSERT_TRUE(shader_fact_diagnosis(r.facts, light, "v"));
    EXPECT_EQ(shader_fact_diagnosis(r.facts, light, "v")->name, "output-ignores-light");
    // No light uniform declared at all: a hard-coded light, about which nothing is certain.
    EXPECT_FALSE(shader_fact_diagnosis(r.facts, LightUniforms{}, "v"));
    // --bind lightPosition=Headlight Position: the light is the camera's.
    const BindOverrides headlight{{"lightPosition", "Headlight Position"}};
    EXPECT_TRUE(light_uniforms(r.facts, binding, headlight, Convention::shaderlab).placement.empty());
}

}  // namespace
}  // namespace glint
