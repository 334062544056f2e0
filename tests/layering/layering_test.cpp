// The house rules as a test: harness/'s folders include only what
// docs/architecture.md's folder table allows, and nothing forms a cycle.
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "layering.hpp"

namespace glint::layering {
namespace {

namespace fs = std::filesystem;

std::string read(const fs::path& p) {
    std::ifstream in(p);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

std::string joined(const std::vector<std::string>& v) {
    std::string out;
    for (const auto& s : v) out += (out.empty() ? "" : " ") + s;
    return out;
}

TEST(Layering, HarnessKeepsTheFolderTableOfArchitectureMd) {
    const fs::path source = GLINT_SOURCE_DIR;
    const Rules rules = parse_rules(read(source / "docs" / "architecture.md"));
    ASSERT_GE(rules.size(), 10u) << "docs/architecture.md has no folder table";
    const Findings f = check(rules, source / "harness");
    for (const auto& d : f.unlisted_folders) ADD_FAILURE() << "harness/" << d << "/ has no row in docs/architecture.md";
    for (const auto& d : f.missing_folders) ADD_FAILURE() << "docs/architecture.md lists " << d << "/, which harness/ lacks";
    for (const auto& i : f.against_the_table)
        ADD_FAILURE() << "harness/" << i.file << ":" << i.line << ": " << i.from << "/ may not include " << i.to
                      << "/ (docs/architecture.md's table)";
    for (const auto& c : f.cycles) ADD_FAILURE() << "folder cycle: " << joined(c);
    for (const auto& c : f.table_cycles) ADD_FAILURE() << "the table itself allows a cycle: " << joined(c);
}

struct Tree {
    fs::path root;
    Tree() {
        std::string t = (fs::temp_directory_path() / "glint-layering-XXXXXX").string();
        if (!::mkdtemp(t.data())) throw std::runtime_error("mkdtemp");
        root = t;
    }
    ~Tree() {
        std::error_code ec;
        fs::remove_all(root, ec);
    }
    void file(const std::string& rel, const std::string& text) {
        fs::create_directories((root / rel).parent_path());
        std::ofstream(root / rel) << text;
    }
};

TEST(Layering, ReadsTheTableRowsAndNothingElse) {
    const Rules r = parse_rules(
        "# heading\n| folder | holds | may include | when |\n| --- | --- | --- | --- |\n"
        "| `util/` | helpers | — | always |\n| `mesh/` | meshes | `util/` | a mesh |\n"
        "| `run/` | the executor | `mesh/`, `util/` | a run |\n| not a folder | x | `util/` | |\n");
    ASSERT_EQ(r.size(), 3u);
    EXPECT_TRUE(r.at("util").empty());
    EXPECT_EQ(r.at("mesh"), (std::set<std::string>{"util"}));
    EXPECT_EQ(r.at("run"), (std::set<std::string>{"mesh", "util"}));
}

TEST(Layering, FindsAnUpwardIncludeAndTheCycleItCloses) {
    Tree t;
    t.file("low/a.hpp", "#pragma once\n#include \"high/b.hpp\"\n");
    t.file("high/b.hpp", "#pragma once\n#include \"low/a.hpp\"\n#include <vector>\n");
    const Findings f = check({{"low", {}}, {"high", {"low"}}}, t.root);
    ASSERT_EQ(f.against_the_table.size(), 1u);
    EXPECT_EQ(f.against_the_table[0].file, "low/a.hpp");
    EXPECT_EQ(f.against_the_table[0].line, 2);
    EXPECT_EQ(f.against_the_table[0].to, "high");
    ASSERT_EQ(f.cycles.size(), 1u);
    EXPECT_EQ(f.cycles[0], (std::vector<std::string>{"high", "low"}));
    EXPECT_FALSE(f.ok());
}

TEST(Layering, EveryFolderMeansEveryFolderButStillNoCycle) {
    const Rules r = parse_rules("| `top/` | the verbs | every folder | |\n| `low/` | x | `top/` | |\n");
    Tree t;
    t.file("top/a.cpp", "#include \"low/b.hpp\"\n");
    t.file("low/b.hpp", "#pragma once\n");
    const Findings f = check(r, t.root);
    EXPECT_TRUE(f.against_the_table.empty());
    EXPECT_EQ(f.table_cycles.size(), 1u) << "low/ may include top/, which may include everything";
}

TEST(Layering, ATableThatAllowsACycleIsItselfAFinding) {
    Tree t;
    t.file("a/x.cpp", "#include \"b/y.hpp\"\n");
    t.file("b/y.hpp", "#pragma once\n");
    const Findings f = check({{"a", {"b"}}, {"b", {"a"}}}, t.root);
    EXPECT_TRUE(f.against_the_table.empty());
    EXPECT_TRUE(f.cycles.empty());
    ASSERT_EQ(f.table_cycles.size(), 1u);
    EXPECT_FALSE(f.ok());
}

TEST(Layering, AFolderWithoutARowAndARowWithoutAFolder) {
    Tree t;
    t.file("a/x.cpp", "#include \"a/x.hpp\"\n");
    t.file("new_folder/y.cpp", "");
    const Findings f = check({{"a", {}}, {"gone", {}}}, t.root);
    EXPECT_EQ(f.unlisted_folders, (std::vector<std::string>{"new_folder"}));
    EXPECT_EQ(f.missing_folders, (std::vector<std::string>{"gone"}));
    EXPECT_TRUE(f.against_the_table.empty());  // a folder including itself
}

TEST(Layering, IncludesOfThirdPartyOrUnknownFoldersAreNotFolderIncludes) {
    Tree t;
    t.file("a/x.cpp", "#include \"glm/vec3.hpp\"\n#include <b/y.hpp>\n// #include \"b/y.hpp\" in a comment\n");
    t.file("b/y.hpp", "");
    const auto inc = folder_includes(t.root);
    EXPECT_TRUE(inc.empty()) << "a comment line starting with // is not an include";
}

}  // namespace
}  // namespace glint::layering
