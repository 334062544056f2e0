#include "check/batch_entries.hpp"

#include <CLI/CLI.hpp>

#include <climits>
#include <map>

#include <fmt/format.h>

#include "util/error.hpp"
#include "util/printable.hpp"

namespace glint {

namespace fs = std::filesystem;

namespace {

// ".exit" and ".json" are the longest suffixes a name gets.
constexpr size_t kSuffix = 5;
constexpr size_t kNameMax = 255;  // NAME_MAX on Linux's file systems
constexpr size_t kMaxParts = 32;

}  // namespace

void check_batch_names(const std::vector<std::string>& names, const std::string& list, const fs::path& out) {
    std::map<std::string, size_t> seen;  // normalised name -> entry
    for (size_t i = 0; i < names.size(); ++i) {
        const std::string& name = names[i];
        const auto fail = [&](const std::string& why) {
            throw InputError(fmt::format("{}: entry {} name '{}': {}", list, i, printable(name), why));
        };
        if (name.empty()) fail("must not be empty");
        if (first_non_text_byte(name) != std::string::npos)
            fail("holds a NUL or control byte; a name becomes the file names NAME.json, NAME.out and NAME.exit");
        const fs::path p(name);
        if (p.is_absolute() || name.find("..") != std::string::npos) fail("must be a relative path without ..");
        const fs::path normal = p.lexically_normal();
        if (!normal.has_filename() || normal == ".")
            fail("must end in a file name (not / or .): it is the stem of NAME.json");
        size_t parts = 0;
        for (const auto& part : normal) {
            ++parts;
            if (part.string().size() + kSuffix > kNameMax)
                fail(fmt::format("a part of it is {} bytes; with .json added a file name holds at most {}",
                                 part.string().size(), kNameMax));
        }
        if (parts > kMaxParts) fail(fmt::format("{} folders deep; at most {}", parts, kMaxParts));
        if ((out / normal).string().size() + kSuffix >= PATH_MAX)
            fail(fmt::format("{}/NAME.json would be longer than {} bytes, the longest path Linux opens",
                             printable(out.string()), PATH_MAX - 1));
        const auto [it, fresh] = seen.emplace(normal.string(), i);
        if (!fresh)
            fail(fmt::format("the same as entry {}'s ('{}'): both would write {}.json, and one result would be lost",
                             it->second, printable(names[it->second]), printable(normal.string())));
    }
}

bool names_json_file(const std::vector<std::string>& args) {
    for (const auto& a : args) {
        if (a == "--") return false;
        if (a == "--json" || a.starts_with("--json=")) return true;
    }
    return false;
}

std::optional<std::string> unknown_check_option(const CLI::App& check, const std::vector<std::string>& args) {
    for (const auto& a : args) {
        if (a == "--") break;  // what follows is positional
        if (a.size() < 2 || a[0] != '-') continue;
        // "-0.5" is a number (a --param or --bind value), not an option.
        if (a[1] == '.' || (a[1] >= '0' && a[1] <= '9')) continue;
        const std::string name = a.substr(0, a.find('='));
        if (name == "--help" || name == "-h")
            return fmt::format("{}: a batch entry is a check to run, and has no help to show; see `glint check --help`",
                               printable(a));
        if (!check.get_option_no_throw(name))
            return fmt::format("{}: check has no such option (see `glint check --help`)", printable(a));
    }
    return std::nullopt;
}

}  // namespace glint
