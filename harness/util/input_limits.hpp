#pragma once
// Caps on what glint reads from untrusted files. The parent process runs with
// no memory limit, so every input it parses is bounded before parsing: a
// 250 MiB zip entry of "[" or a 300 MB project is an input error, not 19 GB of RSS.
#include <cstddef>
#include <filesystem>
#include <string>

namespace glint {

inline constexpr size_t kMiB = size_t(1) << 20;
// A ShaderLabWeb project (.json, or state.json in a .zip): uploaded textures
// travel as base64 inside it, a few MiB each.
inline constexpr size_t kMaxProjectBytes = 32 * kMiB;
// An OBJ mesh: ShaderLabWeb's teapot is 0.4 MiB.
inline constexpr size_t kMaxObjBytes = 64 * kMiB;
// A case file (TOML): the bundled ones are under 2 KiB.
inline constexpr size_t kMaxCaseBytes = 1 * kMiB;
// A shader source file.
inline constexpr size_t kMaxShaderBytes = 4 * kMiB;
// How deep a project's JSON may nest; ShaderLabWeb's own states nest about 8 deep.
inline constexpr int kMaxJsonDepth = 64;
// Entries listed in a message about a zip archive.
inline constexpr size_t kMaxListedZipEntries = 10;

// The whole file, or InputError "PATH: cannot read WHAT" / "PATH: WHAT is N
// bytes; glint reads at most M MiB" (checked before anything is allocated).
std::string read_capped_file(const std::filesystem::path& path, size_t max_bytes, const std::string& what);

}  // namespace glint
