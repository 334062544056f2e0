#pragma once
// Reading a file that submission discovery found, without following a link
// at any step below the submission folder: each folder is opened with
// O_NOFOLLOW from the one above it, the file itself with O_NOFOLLOW, and only a
// regular file is read. Discovery already refused links; this closes the gap
// between looking and reading, and keeps `check --submission` safe on its own.
#include <filesystem>
#include <string>

#include "shader/shader_source.hpp"

namespace glint {

// `relative` (hw3/phong.frag) inside `folder`, at most `max_bytes`. Throws
// InputError naming `shown` (what messages call the file) when a step is a
// link, the file is not a regular file, or it is larger than the cap.
std::string read_submission_file(const std::filesystem::path& folder, const std::filesystem::path& relative,
                                 const std::string& shown, size_t max_bytes, const std::string& what);

// Throws InputError when a step of `relative` below `folder` is a symbolic
// link or the last one is not a regular file (for files read by path later,
// such as a project).
void refuse_links_below(const std::filesystem::path& folder, const std::filesystem::path& relative,
                        const std::string& shown);

// A shader file the way read_shader_file makes one, read as above.
ShaderFile read_submission_shader(const std::filesystem::path& folder, const std::filesystem::path& relative,
                                  const std::string& shown);

// Throws InputError when `file`'s text holds a NUL, DEL or a control byte
// other than whitespace: it is not a shader someone wrote, and the compiler's
// messages would quote its bytes (a binary, /proc/self/environ) back.
// Says where the first such byte is, never what the bytes around it are.
void require_text(const ShaderFile& file);

// check's shader pair: with `submission` (check --submission DIR: `vert` and
// `frag` are DIR/relative, or relative for DIR ".") read as above, else as the
// user named them (a link the user gives on the command line is the user's
// choice); either way require_text of both.
ShaderPair read_check_shaders(const std::string& submission, const std::string& vert, const std::string& frag);

// check --submission DIR's project file: refuse_links_below; nothing without DIR.
void refuse_project_links(const std::string& submission, const std::string& project);

}  // namespace glint
