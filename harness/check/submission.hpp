#pragma once
// What `glint grade` finds in a folder of submissions: one sub-folder per
// student, holding either a shader pair (exactly one *.vert and one *.frag,
// any names) or a ShaderLabWeb export (shaderlab.json, or a single *.zip).
#include <filesystem>
#include <string>
#include <vector>

namespace glint {

struct Submission {
    enum class Kind { shader_pair, project, invalid };
    std::string name;                 // the sub-folder's name
    std::filesystem::path dir;
    Kind kind = Kind::invalid;
    std::filesystem::path vertex, fragment;  // shader_pair: file names inside dir
    std::filesystem::path project;           // project: shaderlab.json or the .zip, inside dir
    std::string problem;                     // invalid: what is wrong, for the summary
};

// The sub-folders of `dir` (hidden ones skipped), sorted by name.
std::vector<Submission> find_submissions(const std::filesystem::path& dir);

// One sub-folder. A complete shader pair wins over an export in the same folder.
Submission inspect_submission(const std::filesystem::path& folder);

}  // namespace glint
