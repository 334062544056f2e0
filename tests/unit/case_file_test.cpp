// case/case_file.hpp: parsing TOML case files, defaults, and FILE:LINE errors.
#include "case/case_file.hpp"

#include <string>

#include <gtest/gtest.h>

#include "test_support.hpp"
#include "util/error.hpp"

namespace glint {
namespace {

using test::near3;

// Parses `text` as root/<name> and returns the InputError's message, or "" if none was thrown.
std::string parse_error(const std::string& name, const std::string& text) {
    test::ScratchDir dir;
    const auto path = dir.write(name, text);
    try {
        parse_case_file(path, dir.path());
    } catch (const InputError& e) {
        return e.what();
    }
    return "";
}

// The message must start with "FILE:LINE:" for this file and line.
void expect_error_at(const std::string& text, int line, const std::string& needle) {
    test::ScratchDir dir;
    const auto path = dir.write("bad.toml", text);
    try {
        parse_case_file(path, dir.path());
        FAIL() << "expected InputError";
    } catch (const InputError& e) {
        const std::string what = e.what();
        const std::string prefix = path.string() + ":" + std::to_string(line) + ":";
        EXPECT_EQ(what.rfind(prefix, 0), 0u) << "expected prefix " << prefix << ", got: " << what;
        EXPECT_NE(what.find(needle), std::string::npos) << what;
    }
}

const char* const kLambert = R"(task = "lambert"
description = "unit-test case"

[mesh]
type = "sphere"
segments = 20
rings = 10

[model]
position = [0.5, -1.0, 2.0]
rotation_axis = [0.0, 1.0, 0.0]
rotation_angle = 30
scale = 2

[camera]
position = [1.0, 2.0, 6.0]
target = [0.0, 0.5, 0.0]
near = 0.5
far = 20.0
fov = 60

[light]
type = "point"
position = [3.0, 4.0, 5.0]

[material]
object_color = [1.0, 0.6, 0.2]

[image]
width = 64
height = 32

[tolerance]
lsb = 2.5
max_failing_pixels = 7
coverage_margin = 0.125
)";

TEST(CaseFileTest, ValidLambertCase) {
    test::ScratchDir dir;
    const auto path = dir.write("lambert/unit.toml", kLambert);
    const CaseFile c = parse_case_file(path, dir.path());
    EXPECT_EQ(c.name, "lambert/unit");
    EXPECT_EQ(c.description, "unit-test case");
    EXPECT_EQ(c.task, Task::lambert);
    EXPECT_EQ(c.scene.task, Task::lambert);
    EXPECT_EQ(c.mesh.kind, MeshKind::sphere);
    EXPECT_EQ(c.mesh.segments, 20);
    EXPECT_EQ(c.mesh.rings, 10);
    EXPECT_TRUE(near3(c.scene.model.position, {0.5, -1.0, 2.0}));
    EXPECT_TRUE(near3(c.scene.model.rotation_axis, {0.0, 1.0, 0.0}));
    EXPECT_EQ(c.scene.model.rotation_angle_deg, 30.0);
    EXPECT_TRUE(near3(c.scene.model.scale, {2.0, 2.0, 2.0}));  // a scalar scale fills all three
    EXPECT_TRUE(near3(c.scene.camera.position, {1.0, 2.0, 6.0}));
    EXPECT_TRUE(near3(c.scene.camera.target, {0.0, 0.5, 0.0}));
    EXPECT_EQ(c.scene.camera.near_plane, 0.5);
    EXPECT_EQ(c.scene.camera.far_plane, 20.0);
    EXPECT_EQ(c.scene.camera.projection, Projection::perspective);
    EXPECT_EQ(c.scene.camera.perspective_fov_deg, 60.0);
    EXPECT_EQ(c.scene.light.type, LightType::point);
    EXPECT_TRUE(near3(c.scene.light.position, {3.0, 4.0, 5.0}));
    EXPECT_TRUE(near3(c.scene.material.object_color, {1.0, 0.6, 0.2}));
    EXPECT_EQ(c.scene.width, 64);
    EXPECT_EQ(c.scene.height, 32);
    EXPECT_EQ(c.tolerance.lsb, 2.5);
    EXPECT_EQ(c.tolerance.max_failing_pixels, 7);
    EXPECT_EQ(c.tolerance.coverage_margin, 0.125);
}

TEST(CaseFileTest, LambertHasNoPhongParameters) {
    test::ScratchDir dir;
    const CaseFile c = parse_case_file(dir.write("l.toml", kLambert), dir.path());
    EXPECT_FALSE(c.scene.material.ka);
    EXPECT_FALSE(c.scene.material.kd);
    EXPECT_FALSE(c.scene.material.ks);
    EXPECT_FALSE(c.scene.material.shininess);
    EXPECT_FALSE(c.scene.light.color);
}

TEST(CaseFileTest, FileOutsideRootIsNamedByItsStem) {
    test::ScratchDir root, elsewhere;
    const CaseFile c = parse_case_file(elsewhere.write("lonely.toml", kLambert), root.path());
    EXPECT_EQ(c.name, "lonely");
}

TEST(CaseFileTest, PhongDefaults) {
    test::ScratchDir dir;
    const auto path = dir.write("p.toml", "task = \"phong\"\n"
                                          "[light]\n"
                                          "type = \"directional\"\n"
                                          "direction = [0.0, 0.0, 2.0]\n"
                                          "[material]\n"
                                          "ks = 0.25\n");
    const CaseFile c = parse_case_file(path, dir.path());
    EXPECT_EQ(c.task, Task::phong);
    ASSERT_TRUE(c.scene.material.ka);
    EXPECT_EQ(*c.scene.material.ka, 0.1);
    ASSERT_TRUE(c.scene.material.ks);
    EXPECT_EQ(*c.scene.material.ks, 0.25);  // the file's value, not the default
    EXPECT_TRUE(c.scene.material.kd);
    EXPECT_TRUE(c.scene.material.shininess);
    ASSERT_TRUE(c.scene.light.color);
    EXPECT_TRUE(near3(*c.scene.light.color, {1.0, 1.0, 1.0}));
    EXPECT_EQ(c.scene.light.type, LightType::directional);
    EXPECT_TRUE(near3(c.scene.light.direction, {0.0, 0.0, 2.0}));  // stored as written
}

TEST(CaseFileTest, TomlSyntaxError) {
    expect_error_at("task = \"lambert\"\n"
                    "[light]\n"
                    "type = \"point\n"  // line 3: a basic string cannot span lines
                    "position = [1.0, 2.0, 3.0]\n",
                    3, "");
}

TEST(CaseFileTest, UnknownKeyInCamera) {
    expect_error_at("task = \"lambert\"\n"
                    "[camera]\n"
                    "fov = 45\n"
                    "postion = [0.0, 0.0, 4.0]\n"  // line 4
                    "[light]\n"
                    "position = [1.0, 2.0, 3.0]\n",
                    4, "camera.postion");
}

TEST(CaseFileTest, WrongType) {
    expect_error_at("task = \"lambert\"\n"
                    "[light]\n"
                    "position = [1.0, 2.0, 3.0]\n"
                    "[camera]\n"
                    "fov = \"wide\"\n",  // line 5
                    5, "camera.fov");
}

// fuzz_case_file found it: toml++ turns a float far beyond int64 into an
// integer without a range check (undefined behaviour, caught by UBSan).
TEST(CaseFileTest, AHugeFloatWhereAnIntegerGoesIsAnErrorNotAConversion) {
    expect_error_at("task = \"lambert\"\n"
                    "[light]\n"
                    "position = [1.0, 2.0, 3.0]\n"
                    "[mesh]\n"
                    "rings = 233333333333333333333333333333333333333333333333333333333333333334.0\n",  // line 5
                    5, "mesh.rings must be an integer");
}

TEST(CaseFileTest, ParameterTheTaskDoesNotUse) {
    expect_error_at("task = \"lambert\"\n"
                    "[light]\n"
                    "position = [1.0, 2.0, 3.0]\n"
                    "[material]\n"
                    "object_color = [1.0, 1.0, 1.0]\n"
                    "ks = 0.5\n",  // line 6
                    6, "material.ks");
}

TEST(CaseFileTest, LightColourForLambertIsRejected) {
    expect_error_at("task = \"lambert\"\n"
                    "[light]\n"
                    "position = [1.0, 2.0, 3.0]\n"
                    "color = [1.0, 1.0, 1.0]\n",  // line 4
                    4, "light.color");
}

TEST(CaseFileTest, UnknownTask) {
    expect_error_at("description = \"x\"\n"
                    "task = \"toon\"\n"  // line 2
                    "[light]\n"
                    "position = [1.0, 2.0, 3.0]\n",
                    2, "toon");
}

TEST(CaseFileTest, MissingLight) {
    const std::string what = parse_error("nolight.toml", "task = \"lambert\"\n"
                                                         "[material]\n"
                                                         "object_color = [1.0, 1.0, 1.0]\n");
    ASSERT_FALSE(what.empty()) << "a case without [light] must be rejected";
    // FILE:LINE: with some line number, then the message.
    const auto file_end = what.find("nolight.toml:");
    ASSERT_NE(file_end, std::string::npos) << what;
    const auto line_start = file_end + std::string("nolight.toml:").size();
    const auto line_end = what.find(':', line_start);
    ASSERT_NE(line_end, std::string::npos) << what;
    const std::string line = what.substr(line_start, line_end - line_start);
    EXPECT_FALSE(line.empty()) << what;
    EXPECT_EQ(line.find_first_not_of("0123456789"), std::string::npos) << what;
    EXPECT_NE(what.find("[light]"), std::string::npos) << what;
}

TEST(CaseFileTest, NonFiniteNumbersAreRejected) {
    expect_error_at("task = \"lambert\"\n"
                    "[light]\n"
                    "position = [1.0, inf, 3.0]\n",  // line 3
                    3, "light.position");
    expect_error_at("task = \"lambert\"\n"
                    "[light]\n"
                    "position = [1.0, 2.0, 3.0]\n"
                    "[camera]\n"
                    "fov = nan\n",  // line 5
                    5, "camera.fov");
}

// A scalar model.scale must be finite like every other number in a case file.
TEST(CaseFileTest, NonFiniteScalarScaleIsRejected) {
    expect_error_at("task = \"lambert\"\n"
                    "[light]\n"
                    "position = [1.0, 2.0, 3.0]\n"
                    "[model]\n"
                    "scale = inf\n",  // line 5
                    5, "model.scale");
}

TEST(CaseFileTest, PointLightWithoutPosition) {
    EXPECT_NE(parse_error("x.toml", "task = \"lambert\"\n[light]\ntype = \"point\"\n").find("light.position"),
              std::string::npos);
}

}  // namespace
}  // namespace glint
