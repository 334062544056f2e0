#pragma once
// The build keeps the house rules: docs/architecture.md's folder table says
// which folders of harness/ each folder may include; this reads the table and
// every #include "folder/file" under harness/, and says what breaks it.
#include <filesystem>
#include <map>
#include <set>
#include <string>
#include <vector>

namespace glint::layering {

// folder -> the folders it may include (itself always may); kAnyFolder: all.
inline const std::string kAnyFolder = "*";
using Rules = std::map<std::string, std::set<std::string>>;

// The rows of the markdown table whose first cell is a folder in backticks
// ("`util/`") and whose third cell lists the folders it may include ("`util/`,
// `mesh/`", "—" for none, or "every folder").
Rules parse_rules(const std::string& markdown);

struct Include {
    std::string file;    // relative to the harness root, e.g. "run/case_runner.cpp"
    int line = 0;
    std::string from, to;  // folders
};

// Every #include "<folder>/..." in the .hpp/.cpp files of `root`'s folders
// that names another folder of `root`.
std::vector<Include> folder_includes(const std::filesystem::path& root);

struct Findings {
    std::vector<std::string> unlisted_folders;  // a folder of root the table has no row for
    std::vector<std::string> missing_folders;   // a row for a folder root does not have
    std::vector<Include> against_the_table;     // an include the table does not allow
    std::vector<std::vector<std::string>> cycles;  // among the folders' actual includes
    std::vector<std::vector<std::string>> table_cycles;  // the table itself allows a cycle
    bool ok() const {
        return unlisted_folders.empty() && missing_folders.empty() && against_the_table.empty() && cycles.empty() &&
               table_cycles.empty();
    }
};

Findings check(const Rules& rules, const std::filesystem::path& root);

// Strongly connected components of more than one node (or a self-loop) of a folder graph.
std::vector<std::vector<std::string>> cycles_of(const std::map<std::string, std::set<std::string>>& graph);

}  // namespace glint::layering
