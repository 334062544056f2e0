#pragma once
// What `glint grade` (and the autograder's `glint check --submission`) finds in
// a folder of submissions: one sub-folder per student, holding either a shader
// pair (exactly one *.vert and one *.frag, any names, at any depth: an
// uploaded zip often unpacks as alice/hw3/phong.vert) or a ShaderLabWeb export
// (shaderlab.json, or a single *.zip).
//
// A submission is untrusted. Symbolic links are never followed, at the top
// level or inside: a phong.frag linked to /etc/shadow would be compiled and its
// first line quoted back to the student, and a folder linked to another
// student's would be graded as this one's. Such a submission is a verdict that
// says a link was found, never the link's contents.
#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

namespace glint {

struct Submission {
    enum class Kind { shader_pair, project, invalid };
    std::string name;                 // the sub-folder's name (raw bytes: the folder under --out has it too)
    std::filesystem::path dir;
    Kind kind = Kind::invalid;
    std::filesystem::path vertex, fragment;  // shader_pair: paths relative to dir (hw3/phong.vert)
    std::filesystem::path project;           // project: shaderlab.json or the .zip, relative to dir
    std::string problem;                     // invalid: what is wrong, for the summary
};

// How far inside a submission its files are looked for, and how many entries
// are looked at: a hostile upload's tree is not walked without end.
inline constexpr int kMaxSubmissionDepth = 8;
inline constexpr size_t kMaxSubmissionEntries = 10000;

// Every entry of `dir` but the hidden ones and plain files, sorted by name:
// each folder as inspect_submission finds it, each symbolic link (to a folder,
// a file, nowhere, itself) as an invalid submission that says so. Throws
// InputError when `dir` cannot be read.
std::vector<Submission> find_submissions(const std::filesystem::path& dir);

// One sub-folder, searched to kMaxSubmissionDepth without following links;
// hidden entries and __MACOSX are skipped. A complete shader pair wins over an
// export; several candidates, a missing stage or a candidate that is a link or
// not a regular file is an invalid submission naming the files found.
Submission inspect_submission(const std::filesystem::path& folder);

}  // namespace glint
