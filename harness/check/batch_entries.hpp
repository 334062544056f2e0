#pragma once
// The checks of a `glint batch` list come from a file, not from a person at a
// terminal: their names become file names under --out and their arguments go
// to check's parser. What is checked here before anything runs.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>


namespace CLI {
class App;  // CLI11's: only the .cpp files that define options include it (it is heavy to compile)
}

namespace glint {

// Throws InputError (naming LIST and the entry) unless every name can be the
// stem of OUT/NAME.json, .out and .exit, distinct from every other entry's: no
// NUL or control byte (a NUL would make the three one file), relative, no ..,
// no empty last part, each part short enough for ".json" to fit in NAME_MAX,
// not too deep, the whole path within PATH_MAX, and no two names the same file.
void check_batch_names(const std::vector<std::string>& names, const std::string& list, const std::filesystem::path& out);

// True when `args` name check's --json file, as "--json FILE" or "--json=FILE".
bool names_json_file(const std::vector<std::string>& args);

// Why check's parser should not be asked to take `args` (an option it does not
// have: CLI11 would first say that --task is missing), or nullopt.
std::optional<std::string> unknown_check_option(const CLI::App& check, const std::vector<std::string>& args);

}  // namespace glint
