#include "util/input_limits.hpp"

#include <fstream>
#include <system_error>

#include <fmt/format.h>

#include "util/error.hpp"

namespace glint {

std::string read_capped_file(const std::filesystem::path& path, size_t max_bytes, const std::string& what) {
    std::error_code ec;
    if (std::filesystem::is_directory(path, ec))
        throw InputError(fmt::format("{}: cannot read {}: it is a directory", path.string(), what));
    std::ifstream in(path, std::ios::binary);
    if (!in) throw InputError(fmt::format("{}: cannot read {}", path.string(), what));
    // Read at most one byte past the cap: a FIFO or /dev/zero has no size to ask for.
    std::string bytes;
    char chunk[1 << 16];
    while (in && bytes.size() <= max_bytes) {
        in.read(chunk, sizeof chunk);
        bytes.append(chunk, size_t(in.gcount()));
    }
    if (in.bad()) throw InputError(fmt::format("{}: cannot read {}", path.string(), what));
    if (bytes.size() > max_bytes)
        throw InputError(fmt::format("{}: {} is over {} MiB; glint reads at most {} MiB", path.string(), what,
                                     max_bytes / kMiB, max_bytes / kMiB));
    return bytes;
}

}  // namespace glint
