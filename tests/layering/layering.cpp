#include "layering.hpp"

#include <algorithm>
#include <fstream>
#include <functional>
#include <regex>
#include <sstream>

namespace glint::layering {

namespace fs = std::filesystem;

namespace {

std::vector<std::string> cells(const std::string& row) {
    std::vector<std::string> out;
    std::string cell;
    for (size_t i = 1; i < row.size(); ++i) {  // row[0] is the opening '|'
        if (row[i] == '|') {
            out.push_back(cell);
            cell.clear();
        } else {
            cell += row[i];
        }
    }
    return out;
}

// "`util/`, `mesh/`" -> {util, mesh}
std::set<std::string> folders_in(const std::string& cell) {
    static const std::regex folder("`([a-z_]+)/`");
    std::set<std::string> out;
    for (auto it = std::sregex_iterator(cell.begin(), cell.end(), folder); it != std::sregex_iterator(); ++it)
        out.insert((*it)[1]);
    return out;
}

}  // namespace

Rules parse_rules(const std::string& markdown) {
    Rules rules;
    std::istringstream in(markdown);
    static const std::regex first("^\\s*`([a-z_]+)/`\\s*$");
    for (std::string line; std::getline(in, line);) {
        if (line.empty() || line[0] != '|') continue;
        const auto c = cells(line);
        std::smatch m;
        if (c.size() < 3 || !std::regex_match(c[0], m, first)) continue;
        rules[m[1]] = c[2].find("every folder") != std::string::npos ? std::set<std::string>{kAnyFolder} : folders_in(c[2]);
    }
    return rules;
}

std::vector<Include> folder_includes(const fs::path& root) {
    std::set<std::string> folders;
    for (const auto& e : fs::directory_iterator(root))
        if (e.is_directory()) folders.insert(e.path().filename().string());
    static const std::regex include("^\\s*#\\s*include\\s+\"([a-z_]+)/[^\"]+\"");
    std::vector<Include> out;
    for (const auto& e : fs::recursive_directory_iterator(root)) {
        const auto ext = e.path().extension();
        if (!e.is_regular_file() || (ext != ".hpp" && ext != ".cpp")) continue;
        const std::string rel = fs::relative(e.path(), root).generic_string();
        const std::string from = rel.substr(0, rel.find('/'));
        if (from == rel) continue;  // a file at the root belongs to no folder
        std::ifstream in(e.path());
        int n = 0;
        for (std::string line; std::getline(in, line);) {
            ++n;
            std::smatch m;
            if (std::regex_search(line, m, include) && folders.count(m[1]) && m[1] != from)
                out.push_back({rel, n, from, m[1]});
        }
    }
    std::sort(out.begin(), out.end(), [](const Include& a, const Include& b) {
        return std::tie(a.file, a.line) < std::tie(b.file, b.line);
    });
    return out;
}

std::vector<std::vector<std::string>> cycles_of(const std::map<std::string, std::set<std::string>>& graph) {
    // Tarjan's strongly connected components.
    std::map<std::string, int> index, low;
    std::vector<std::string> stack;
    std::set<std::string> on_stack;
    std::vector<std::vector<std::string>> out;
    int next = 0;
    std::function<void(const std::string&)> visit = [&](const std::string& v) {
        index[v] = low[v] = next++;
        stack.push_back(v);
        on_stack.insert(v);
        if (const auto it = graph.find(v); it != graph.end())
            for (const auto& w : it->second) {
                if (!index.count(w)) {
                    visit(w);
                    low[v] = std::min(low[v], low[w]);
                } else if (on_stack.count(w)) {
                    low[v] = std::min(low[v], index[w]);
                }
            }
        if (low[v] != index[v]) return;
        std::vector<std::string> component;
        std::string w;
        do {
            w = stack.back();
            stack.pop_back();
            on_stack.erase(w);
            component.push_back(w);
        } while (w != v);
        const auto self = graph.find(v);
        if (component.size() > 1 || (self != graph.end() && self->second.count(v))) {
            std::sort(component.begin(), component.end());
            out.push_back(component);
        }
    };
    for (const auto& [v, edges] : graph)
        if (!index.count(v)) visit(v);
    return out;
}

Findings check(const Rules& rules, const fs::path& root) {
    Findings f;
    std::set<std::string> folders;
    for (const auto& e : fs::directory_iterator(root))
        if (e.is_directory()) folders.insert(e.path().filename().string());
    for (const auto& d : folders)
        if (!rules.count(d)) f.unlisted_folders.push_back(d);
    for (const auto& [d, allowed] : rules)
        if (!folders.count(d)) f.missing_folders.push_back(d);
    std::map<std::string, std::set<std::string>> actual;
    for (const auto& inc : folder_includes(root)) {
        actual[inc.from].insert(inc.to);
        const auto it = rules.find(inc.from);
        if (it != rules.end() && !it->second.count(inc.to) && !it->second.count(kAnyFolder))
            f.against_the_table.push_back(inc);
    }
    f.cycles = cycles_of(actual);
    std::map<std::string, std::set<std::string>> table(rules.begin(), rules.end());
    for (auto& [d, allowed] : table) {
        allowed.erase(d);  // a folder including itself is no cycle
        if (allowed.erase(kAnyFolder)) allowed.insert(folders.begin(), folders.end()), allowed.erase(d);
    }
    f.table_cycles = cycles_of(table);
    return f;
}

}  // namespace glint::layering
