// Hostile inputs to the parsers the parent process runs: every one ends as an
// InputError that names the file (and line), within bounded time and memory.
#include <climits>
#include <string>

#include <gtest/gtest.h>
#include <zip.h>

#include "../unit/test_support.hpp"
#include "mesh/obj_loader.hpp"
#include "project/json_guard.hpp"
#include "project/project_file.hpp"
#include "shader/shader_source.hpp"
#include "util/error.hpp"
#include "util/input_limits.hpp"
#include "input_error_of.hpp"

namespace glint {
namespace {

using test::input_error_of;

constexpr const char* kTriangle = "v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 1\n";

TEST(ObjIndices, OnePastTheEndIsAnErrorNamingTheLine) {
    // The ShaderLabWeb upload from the issue: three vertices, a face naming a fourth.
    const std::string m = input_error_of([] { parse_obj(std::string(kTriangle) + "f 1//1 2//1 4//1\n", "up.obj"); });
    EXPECT_NE(m.find("up.obj:5: face vertex index 4 is out of range: the file has 3 vertices"), std::string::npos) << m;
}

TEST(ObjIndices, FarZeroNegativeAndMalformedIndicesAreErrors) {
    const std::string base(kTriangle);
    EXPECT_NE(input_error_of([&] { parse_obj(base + "f 1 2 3000000\n", "a.obj"); }).find("a.obj:5: face vertex index 3000000 is out of range"), std::string::npos);
    EXPECT_NE(input_error_of([&] { parse_obj(base + "f 1 2 99999999999\n", "a.obj"); }).find("a.obj:5:"), std::string::npos);
    EXPECT_NE(input_error_of([&] { parse_obj(base + "f 0 1 2\n", "a.obj"); }).find("a.obj:5: face vertex index 0"), std::string::npos);
    EXPECT_NE(input_error_of([&] { parse_obj(base + "f -1 -2 -4\n", "a.obj"); }).find("index -4 is out of range: the file has 3 vertices before this line"), std::string::npos);
    EXPECT_NE(input_error_of([&] { parse_obj(base + "f 1x 2 3\n", "a.obj"); }).find("a.obj:5: malformed face vertex \"1x\""), std::string::npos);
    EXPECT_NE(input_error_of([&] { parse_obj(base + "f 1//2 2//1 3//1\n", "a.obj"); }).find("face normal index 2 is out of range"), std::string::npos);
    EXPECT_NE(input_error_of([&] { parse_obj(base + "f 1/1/1/1 2 3\n", "a.obj"); }).find("more than three indices"), std::string::npos);
    EXPECT_NE(input_error_of([&] { parse_obj(base + "f 1 2\n", "a.obj"); }).find("a.obj:5: a face needs at least three vertices"), std::string::npos);
    EXPECT_NE(input_error_of([&] { parse_obj("v 1e39 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n", "a.obj"); }).find("a.obj:1: vertex value 1e39 is not a finite float"), std::string::npos);
    EXPECT_NE(input_error_of([&] { parse_obj(base + std::string("f 1 2 3\0\n", 9), "a.obj"); }).find("a.obj:5: a NUL byte"), std::string::npos);
}

TEST(ObjIndices, RelativeAndForwardIndicesStillLoad) {
    // Negative indices count back from the line; a positive one may name a later vertex (tinyobjloader resolves them at the end).
    const Mesh a = parse_obj("v 0 0 0\nv 1 0 0\nv 0 1 0\nf -3 -2 -1\n", "rel.obj");
    EXPECT_EQ(a.indices.size(), 3u);
    const Mesh b = parse_obj("v 0 0 0\r\nv 1 0 0\r\nf 1 2 3\r\nv 0 1 0\r\n", "fwd.obj");
    EXPECT_EQ(b.positions.size(), 3u);
    for (uint32_t i : b.indices) EXPECT_LT(i, b.positions.size());
}

TEST(ProjectJson, UnterminatedFiftyKilobyteStringIsAShortInputError) {
    // It overflowed the stack of std::regex over nlohmann's error text.
    const std::string text = "{\"camera\": \"" + std::string(50000, 'a');
    const std::string m = input_error_of([&] { parse_project(text, "big.json"); });
    EXPECT_EQ(m.rfind("big.json:1:", 0), 0u) << m.substr(0, 300);
    EXPECT_LT(m.size(), 600u);
}

TEST(ProjectJson, NumberOverflowIsAnInputErrorWithItsLine) {
    const std::string m = input_error_of([] { parse_project("{\n  \"camera\": {\"nearClipping\": 1e400}}", "n.json"); });
    EXPECT_NE(m.find("n.json:2:30: number overflow parsing '1e400'"), std::string::npos) << m;
}

TEST(ProjectJson, DeepNestingIsRejectedBeforeAnyValueIsBuilt) {
    // 250 MiB of "[" grew to 19 GB; 1 MiB of it must fail at the 65th bracket.
    const std::string m = input_error_of([] { parse_guarded_json(std::string(size_t(1) << 20, '['), "deep.json"); });
    EXPECT_NE(m.find("deep.json:1:65: JSON nested more than 64 levels deep"), std::string::npos) << m;
    // Brackets inside strings do not count.
    EXPECT_NO_THROW(parse_guarded_json("{\"a\": \"" + std::string(1000, '[') + "\\\"[\"}", "s.json"));
}

TEST(ProjectJson, OversizedTextIsRejected) {
    const std::string m = input_error_of([] { parse_guarded_json(std::string(kMaxProjectBytes + 1, ' '), "huge.json"); });
    EXPECT_NE(m.find("huge.json: 33554433 bytes of JSON; glint reads at most 32 MiB"), std::string::npos) << m;
}

TEST(ProjectJson, TextThatIsNotUtf8IsAnInputError) {
    const std::string text = "{\"passes\": {\"Model\": {\"base\": {\"shaders\": \"\xff\xfe\"}}}}";
    const std::string m = input_error_of([&] { parse_project(text, "utf.json"); });
    EXPECT_EQ(m.rfind("utf.json:1:", 0), 0u) << m;
    EXPECT_NE(m.find("malformed JSON"), std::string::npos) << m;
}

// A zip archive in memory from (name, content) pairs, written by libzip.
std::string make_zip(const test::ScratchDir& dir, const std::vector<std::pair<std::string, std::string>>& entries) {
    const std::string path = (dir.path() / "p.zip").string();
    int err = 0;
    zip_t* z = zip_open(path.c_str(), ZIP_CREATE | ZIP_TRUNCATE, &err);
    EXPECT_NE(z, nullptr);
    for (const auto& [name, content] : entries) {
        zip_source_t* s = zip_source_buffer(z, content.data(), content.size(), 0);
        zip_file_add(z, name.c_str(), s, ZIP_FL_OVERWRITE);
    }
    EXPECT_EQ(zip_close(z), 0);
    return path;
}

TEST(ProjectZip, WithoutStateJsonListsAtMostTenEntries) {
    test::ScratchDir dir;
    std::vector<std::pair<std::string, std::string>> entries;
    for (int i = 0; i < 40; ++i) entries.push_back({"file" + std::to_string(i) + ".txt", "x"});
    const std::string path = make_zip(dir, entries);
    const std::string m = input_error_of([&] { load_project(path); });
    EXPECT_NE(m.find("no state.json in the archive (it holds: file0.txt, "), std::string::npos) << m;
    EXPECT_NE(m.find("file9.txt and 30 more)"), std::string::npos) << m;
    EXPECT_EQ(m.find("file10.txt"), std::string::npos) << m;
}

TEST(ProjectZip, DeeplyNestedStateJsonIsAnInputError) {
    test::ScratchDir dir;
    const std::string path = make_zip(dir, {{"state.json", std::string(4 << 20, '[')}});
    const std::string m = input_error_of([&] { load_project(path); });
    EXPECT_NE(m.find("p.zip:state.json:1:65: JSON nested more than 64 levels deep"), std::string::npos) << m;
}

TEST(ProjectZip, OversizedStateJsonIsRejectedUnread) {
    test::ScratchDir dir;
    const std::string path = make_zip(dir, {{"state.json", std::string(kMaxProjectBytes + 1, ' ')}});
    const std::string m = input_error_of([&] { load_project(path); });
    EXPECT_NE(m.find("state.json is 33554433 bytes; glint reads at most 32 MiB"), std::string::npos) << m;
}

TEST(InfoLog, HundredThousandCharacterLinesParse) {
    // A valid shader with a 100,000-character identifier was graded CRASH (std::regex's stack).
    const std::string id(100000, 'x');
    const ShaderFile f{"s.frag", "void main() {}\n"};
    const auto d = parse_info_log("ERROR: s.frag:1: '" + id + "' : undeclared identifier\n", &f, "glslang");
    ASSERT_EQ(d.size(), 1u);
    EXPECT_EQ(d[0].line, 1);
    EXPECT_EQ(d[0].message, id + ": undeclared identifier");
    const auto m = parse_info_log("0:1(5): error: `" + id + "' undeclared\n", &f, "driver");
    ASSERT_EQ(m.size(), 1u);
    EXPECT_EQ(m[0].severity, "error");
}

TEST(InfoLog, FormsAreReadAsBefore) {
    const ShaderFile f{"shaderlab.json:Model/base.frag", "a\nb\nc\n"};
    auto d = parse_info_log("ERROR: shaderlab.json:Model/base.frag:2: 'x' : undeclared identifier\n"
                            "WARNING: 0:3: '' :  unused\nERROR: 2 compilation errors.  No code generated.\n"
                            "0:3(7): warning: w\nerror: link failed\nchatter\n",
                            &f, "glslang");
    ASSERT_EQ(d.size(), 4u);
    EXPECT_EQ(d[0].line, 2);
    EXPECT_EQ(d[0].message, "x: undeclared identifier");
    EXPECT_EQ(d[0].quoted, "b");
    EXPECT_EQ(d[1].severity, "warning");
    EXPECT_EQ(d[1].line, 3);
    EXPECT_EQ(d[1].message, "unused");
    EXPECT_EQ(d[2].line, 3);
    EXPECT_EQ(d[2].message, "w");
    EXPECT_EQ(d[3].message, "link failed");
    // A line number past INT_MAX saturates instead of throwing from stoi.
    d = parse_info_log("0:99999999999(1): error: e\n", nullptr, "driver");
    ASSERT_EQ(d.size(), 1u);
    EXPECT_EQ(d[0].line, INT_MAX);
}

TEST(GlslVersion, HugeNumbersSaturateAndProfilesAreRead) {
    EXPECT_EQ(detect_version("#version 99999999999 es\n").number, INT_MAX);
    EXPECT_TRUE(detect_version("#version 99999999999 es\n").es);
    const GlslVersion v = detect_version("// c\n/* d */\n  #  version\t300   es\nvoid main(){}");
    EXPECT_EQ(v.number, 300);
    EXPECT_TRUE(v.es);
    EXPECT_FALSE(detect_version("#version 330 core\n").es);
    EXPECT_EQ(detect_version("#versionx 330\n").number, 100);
    EXPECT_EQ(detect_version("#version es\n").number, 100);
    EXPECT_EQ(detect_version("").number, 100);
}

}  // namespace
}  // namespace glint
