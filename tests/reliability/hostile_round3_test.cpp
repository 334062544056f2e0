// Hostile submissions, round 3 (issue 22) and nested submissions (issue 21,
// item 4): what discovery follows, what a message may carry, what a binding
// may hand GL. Each test fails on the code before its fix.
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include "grade/grade_result.hpp"
#include "check/submission.hpp"
#include "check/submission_files.hpp"
#include "scene/binding.hpp"
#include "scene/param_overrides.hpp"
#include "util/error.hpp"
#include "util/printable.hpp"
#include "input_error_of.hpp"

namespace glint {
namespace {

namespace fs = std::filesystem;

using test::input_error_of;

constexpr const char* kSecret = "root:SECRET-FIRST-LINE:0:0";

class Tree : public ::testing::Test {
protected:
    void SetUp() override {
        base_ = fs::temp_directory_path() / ("glint-round3-" + std::to_string(::getpid()) + "-" +
                                             ::testing::UnitTest::GetInstance()->current_test_info()->name());
        fs::remove_all(base_);
        root_ = base_ / "class";
        fs::create_directories(root_);
        fs::create_directories(base_ / "outside");
        secret_ = base_ / "outside" / "shadow";
        std::ofstream(secret_) << kSecret << "\nsecond line\n";
    }
    void TearDown() override { fs::remove_all(base_); }
    fs::path file(const fs::path& rel, const std::string& text = "void main() {}\n") {
        fs::create_directories((root_ / rel).parent_path());
        std::ofstream(root_ / rel) << text;
        return root_ / rel;
    }
    fs::path base_, root_, secret_;
};

// --- 1. links ---------------------------------------------------------------

TEST_F(Tree, ASymlinkedShaderIsRefusedWithoutItsContents) {
    file("alice/phong.vert");
    fs::create_symlink(secret_, root_ / "alice" / "phong.frag");
    const Submission s = inspect_submission(root_ / "alice");
    EXPECT_EQ(s.kind, Submission::Kind::invalid);
    EXPECT_NE(s.problem.find("phong.frag is a symbolic link"), std::string::npos) << s.problem;
    EXPECT_EQ(s.problem.find("SECRET"), std::string::npos) << s.problem;
    EXPECT_EQ(s.problem.find(secret_.string()), std::string::npos) << "the link's target is not named: " << s.problem;
}

TEST_F(Tree, AFolderLinkedToAnotherStudentIsNotGradedAsThisOne) {
    file("bob/hw/phong.vert");
    file("bob/hw/phong.frag");
    fs::create_directories(root_ / "alice");
    fs::create_directory_symlink("../bob/hw", root_ / "alice" / "hw");
    const Submission alice = inspect_submission(root_ / "alice");
    EXPECT_EQ(alice.kind, Submission::Kind::invalid);
    EXPECT_NE(alice.problem.find("no shaders"), std::string::npos) << alice.problem;
    EXPECT_NE(alice.problem.find("not looked into: symbolic links hw"), std::string::npos) << alice.problem;
    // bob's own folder is his.
    EXPECT_EQ(inspect_submission(root_ / "bob").kind, Submission::Kind::shader_pair);
}

TEST_F(Tree, EveryTopLevelFolderAndLinkHasARow) {
    file("amy/a.vert");
    file("amy/a.frag");
    fs::create_directory_symlink("amy", root_ / "copy-of-amy");
    fs::create_directory_symlink("loop", root_ / "loop");  // a link to itself
    fs::create_symlink("nowhere", root_ / "dangling");
    fs::create_symlink(secret_, root_ / "shadow.frag");
    std::ofstream(root_ / "loose.txt") << "x";  // a plain file is not a submission (as before)
    const auto all = find_submissions(root_);
    ASSERT_EQ(all.size(), 5u);
    std::vector<std::string> names;
    for (const auto& s : all) names.push_back(s.name);
    EXPECT_EQ(names, (std::vector<std::string>{"amy", "copy-of-amy", "dangling", "loop", "shadow.frag"}));
    EXPECT_EQ(all[0].kind, Submission::Kind::shader_pair);
    for (size_t i = 1; i < all.size(); ++i) {
        EXPECT_EQ(all[i].kind, Submission::Kind::invalid) << all[i].name;
        EXPECT_NE(all[i].problem.find("a symbolic link, not a folder"), std::string::npos) << all[i].problem;
    }
}

TEST_F(Tree, ReadingBelowTheFolderNeverFollowsALink) {
    file("alice/hw3/phong.vert", "#version 300 es\nvoid main() {}\n");
    fs::create_symlink(secret_, root_ / "alice" / "hw3" / "phong.frag");
    fs::create_directory_symlink(base_ / "outside", root_ / "alice" / "out");
    const fs::path alice = root_ / "alice";
    EXPECT_EQ(read_submission_shader(alice, "hw3/phong.vert", "hw3/phong.vert").text.substr(0, 8), "#version");
    const std::string file_link = input_error_of([&] { read_submission_shader(alice, "hw3/phong.frag", "hw3/phong.frag"); });
    EXPECT_NE(file_link.find("hw3/phong.frag: a symbolic link"), std::string::npos) << file_link;
    const std::string folder_link = input_error_of([&] { read_submission_shader(alice, "out/shadow", "out/shadow"); });
    EXPECT_NE(folder_link.find("out is a symbolic link"), std::string::npos) << folder_link;
    EXPECT_NE(input_error_of([&] { read_submission_shader(alice, "../outside/shadow", "x"); }).find("leaves"),
              std::string::npos);
    const fs::path bob = root_ / "bob";
    file("bob/a.vert");
    ASSERT_EQ(::mkfifo((bob / "pipe.frag").c_str(), 0600), 0);
    EXPECT_NE(input_error_of([&] { read_submission_shader(bob, "pipe.frag", "pipe.frag"); }).find("not a regular file"),
              std::string::npos);
    // Discovery says the FIFO is no shader, without opening it (which would wait for a writer).
    EXPECT_NE(inspect_submission(bob).problem.find("pipe.frag: not a regular file"), std::string::npos)
        << inspect_submission(bob).problem;
}

TEST_F(Tree, CheckSubmissionReadsThroughTheSameGuard) {
    file("alice/hw3/phong.vert");
    fs::create_symlink(secret_, root_ / "alice" / "hw3" / "phong.frag");
    const std::string m = input_error_of([&] {
        read_check_shaders((root_ / "alice").string(), (root_ / "alice" / "hw3/phong.vert").string(),
                           (root_ / "alice" / "hw3/phong.frag").string());
    });
    EXPECT_NE(m.find("a symbolic link"), std::string::npos) << m;
    EXPECT_EQ(m.find("SECRET"), std::string::npos) << m;
}

// --- not text ----------------------------------------------------------------

TEST(NotText, ControlBytesAreNamedNotQuoted) {
    const ShaderFile esc{"phong.frag", "void main() {}\n// \x1b[2J\x01 binary\n"};
    const std::string m = input_error_of([&] { require_text(esc); });
    EXPECT_NE(m.find("phong.frag:2: not a text file (byte 0x1b)"), std::string::npos) << m;
    EXPECT_EQ(m.find("binary"), std::string::npos) << "nothing of the file is quoted: " << m;
    // A NUL too: the driver compiled past glslang's rejection and quoted "line 1" (/proc/self/environ).
    const std::string nul = input_error_of([&] { require_text({"a.frag", std::string("x\ny=1\0HOME=/root", 16)}); });
    EXPECT_NE(nul.find("a.frag:2: not a text file (a NUL byte)"), std::string::npos) << nul;
    EXPECT_EQ(nul.find("HOME"), std::string::npos) << nul;
    EXPECT_NO_THROW(require_text({"a.frag", "// caf\xe9 in Latin-1, tabs\t and CRLF\r\n"}));
    EXPECT_THROW(require_text({"a.frag", std::string("A=1\0\x7f", 5)}), InputError);
}

// --- 2. nested submissions -------------------------------------------------------

TEST_F(Tree, APairFoldersDownIsFound) {
    file("alice/hw3/shaders/phong.vert");
    file("alice/hw3/shaders/phong.frag");
    file("alice/__MACOSX/hw3/shaders/._phong.vert");  // a Mac's resource forks: never the shaders
    file("alice/hw3/.git/old.frag");
    const Submission s = inspect_submission(root_ / "alice");
    ASSERT_EQ(s.kind, Submission::Kind::shader_pair) << s.problem;
    EXPECT_EQ(s.vertex, "hw3/shaders/phong.vert");
    EXPECT_EQ(s.fragment, "hw3/shaders/phong.frag");
    file("bob/lab/shaderlab.json", "{}");
    const Submission bob = inspect_submission(root_ / "bob");
    EXPECT_EQ(bob.kind, Submission::Kind::project);
    EXPECT_EQ(bob.project, "lab/shaderlab.json");
}

TEST_F(Tree, SeveralPairsOrAMissingStageNameTheFilesFound) {
    file("alice/hw3/phong.vert");
    file("alice/hw3/phong.frag");
    file("alice/old/phong.vert");
    file("alice/old/phong.frag");
    const Submission two = inspect_submission(root_ / "alice");
    EXPECT_EQ(two.kind, Submission::Kind::invalid);
    EXPECT_NE(two.problem.find("2 *.vert (hw3/phong.vert, old/phong.vert) and 2 *.frag (hw3/phong.frag, old/phong.frag)"),
              std::string::npos)
        << two.problem;
    file("bob/hw3/phong.frag");
    EXPECT_NE(inspect_submission(root_ / "bob").problem.find("no *.vert beside hw3/phong.frag"), std::string::npos);
    fs::path deep = "carol";
    for (int i = 0; i < kMaxSubmissionDepth + 1; ++i) deep /= "d";
    file(deep / "a.vert");
    file(deep / "a.frag");
    const Submission carol = inspect_submission(root_ / "carol");
    EXPECT_NE(carol.problem.find("folders deeper than 8 levels"), std::string::npos) << carol.problem;
}

// --- 7. names with control bytes -------------------------------------------------

TEST_F(Tree, AnEscInAFolderNameIsShownEscaped) {
    const std::string name = "eve\x1b[2J\x07";
    file(name + "/a.vert");
    const auto all = find_submissions(root_);
    ASSERT_EQ(all.size(), 1u);
    EXPECT_EQ(all[0].name, name);  // the folder under --out keeps the real name
    const GradeResult r = invalid_submission(all[0]);
    EXPECT_EQ(r.submission, "eve\\x1b[2J\\x07");
    const std::string csv = summary_csv({r});
    EXPECT_NE(csv.find("eve\\x1b[2J\\x07,input-error"), std::string::npos) << csv;
    EXPECT_EQ(csv.find('\x1b'), std::string::npos);
    CheckExit e;
    e.code = 0;
    EXPECT_EQ(classify_check(all[0], e, std::nullopt, "").submission, "eve\\x1b[2J\\x07");
}

// --- 8. messages keep what follows a NUL -------------------------------------------

TEST(Messages, ANulOrControlByteIsEscapedNotCut) {
    const InputError e(std::string("before\0after \x1b[31m\r\nnext\tline", 29));
    EXPECT_EQ(std::string(e.what()), "before\\x00after \\x1b[31m\\x0d\nnext\tline");
    EXPECT_EQ(printable("\xc3\xa9\xff\xc2\x9b"), "\xc3\xa9\\xff\\xc2\\x9b");  // é stays; bad UTF-8 and C1 CSI do not
    EXPECT_EQ(printable_columns("a\x1b" "b", 2), 5u);
}

// --- 5, 6. binding values GL cannot hold ------------------------------------------

ReflectedVariable var(std::string name, GlslType type) { return {std::move(name), type, 0, 1}; }

std::string bind_error(GlslType type, const std::string& spec) {
    Reflection r;
    r.uniforms = {var("u", type)};
    return input_error_of([&] { resolve_binding(r, {{"u", spec}}); });
}

TEST(BindValues, NonFiniteConstantsAreInputErrorsWithACaret) {
    std::string m = bind_error(GlslType::float_, "nan");
    EXPECT_NE(m.find("--bind u=nan: uniform u is float, and nan is not a finite number\n    nan\n    ^"),
              std::string::npos) << m;
    m = bind_error(GlslType::vec3, "1, inf,0");
    EXPECT_NE(m.find("inf is not a finite number\n    1, inf,0\n       ^"), std::string::npos) << m;
    m = bind_error(GlslType::float_, "1e39");
    EXPECT_NE(m.find("beyond a 32-bit float"), std::string::npos) << m;
    m = bind_error(GlslType::int_, "1e10");
    EXPECT_NE(m.find("is not an int"), std::string::npos) << m;
    m = bind_error(GlslType::int_, "0.5");
    EXPECT_NE(m.find("0.5 is not an int"), std::string::npos) << m;
    m = bind_error(GlslType::uint_, "-1");
    EXPECT_NE(m.find("-1 is not a uint"), std::string::npos) << m;
    m = bind_error(GlslType::mat2, "1,0,0,nan");
    EXPECT_NE(m.find("\n    1,0,0,nan\n          ^"), std::string::npos) << m;
}

TEST(BindValues, OverflowingProductsAreRefusedWhereTheyOverflow) {
    std::string m = bind_error(GlslType::float_, "1e308*1e308");
    EXPECT_NE(m.find("beyond a 32-bit float (at most 3.4e38) (at column 1)\n    1e308*1e308\n    ^"), std::string::npos)
        << m;
    m = bind_error(GlslType::float_, "1e38*1e38");
    EXPECT_NE(m.find("product of the numbers so far is 1e+76, beyond a 32-bit float (at most 3.4e38) (at column 6)"),
              std::string::npos) << m;
    m = bind_error(GlslType::float_, "2*1e400");
    EXPECT_NE(m.find("(at column 3)\n    2*1e400\n      ^"), std::string::npos) << m;
    // A product of a number and the scene's value: refused when evaluated, not blamed on the shader.
    Reflection r;
    r.uniforms = {var("lz", GlslType::float_)};
    const Binding b = resolve_binding(r, {{"lz", "3e38*Light Position.z"}});
    Scene s;
    s.task = Task::lambert;
    s.light.type = LightType::point;
    s.light.position = {1.0, 2.0, 3.0};
    m = input_error_of([&] { evaluate_uniforms(b, s); });
    EXPECT_NE(m.find("uniform lz (float) is 9e+38 in this case's scene"), std::string::npos) << m;
    EXPECT_NE(m.find("\n    3e38*Light Position.z\n    ^^^^"), std::string::npos) << m;
}

TEST(BindValues, ANulInAnExpressionKeepsItsCaret) {
    Reflection r;
    r.uniforms = {var("c", GlslType::vec3)};
    const std::string m =
        input_error_of([&] { resolve_binding(r, {{"c", std::string("Object Color\0*2", 15)}}); });
    EXPECT_NE(m.find("expected '*', '/' or the end (at column 13)\n    Object Color\\x00*2\n                ^"),
              std::string::npos) << m;
}

TEST(ParamValues, BeyondAFloatIsRefusedWithACaret) {
    std::string m = input_error_of([] { parse_param_flags({"object_color=1e308,1,1"}, Task::phong); });
    EXPECT_NE(m.find("within a 32-bit float's range"), std::string::npos) << m;
    EXPECT_NE(m.find("\n    object_color=1e308,1,1\n                 ^"), std::string::npos) << m;
    m = input_error_of([] { parse_param_flags({"ka=nan"}, Task::phong); });
    EXPECT_NE(m.find("\n    ka=nan\n       ^"), std::string::npos) << m;
    m = input_error_of([] { parse_param_flags({"light.color=1,1,1e400"}, Task::phong); });
    EXPECT_NE(m.find("\n    light.color=1,1,1e400\n                    ^"), std::string::npos) << m;
    EXPECT_NO_THROW(parse_param_flags({"object_color=3e38,1,1"}, Task::phong));
}

}  // namespace
}  // namespace glint
