#include "check/submission_files.hpp"

#include <algorithm>
#include <cerrno>
#include <cstring>

#include <fcntl.h>
#include <fmt/format.h>
#include <sys/stat.h>
#include <unistd.h>

#include "util/error.hpp"
#include "util/input_limits.hpp"
#include "util/printable.hpp"

namespace glint {

namespace fs = std::filesystem;

namespace {

class Fd {
public:
    explicit Fd(int fd = -1) : fd_(fd) {}
    ~Fd() {
        if (fd_ >= 0) ::close(fd_);
    }
    Fd(const Fd&) = delete;
    Fd& operator=(const Fd&) = delete;
    Fd(Fd&& o) noexcept : fd_(o.fd_) { o.fd_ = -1; }
    Fd& operator=(Fd&& o) noexcept {
        std::swap(fd_, o.fd_);
        return *this;
    }
    int get() const { return fd_; }

private:
    int fd_;
};

std::string why_not(int err, bool last) {
    // O_NOFOLLOW on a link gives ELOOP; O_DIRECTORY|O_NOFOLLOW on one gives ENOTDIR or ELOOP.
    if (err == ELOOP || (!last && err == ENOTDIR))
        return "a symbolic link; glint reads only files uploaded in the submission and never follows a link";
    return std::strerror(err);
}

// The open file, every step below `folder` taken without following a link.
Fd open_below(const fs::path& folder, const fs::path& relative, const std::string& shown) {
    Fd dir(::open(folder.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC));
    if (dir.get() < 0) throw InputError(fmt::format("{}: cannot open its folder: {}", shown, std::strerror(errno)));
    std::vector<fs::path> steps;
    for (const auto& part : relative.lexically_normal()) {
        if (part.empty() || part == ".") continue;
        if (part == "..") throw InputError(fmt::format("{}: leaves the submission folder", shown));
        steps.push_back(part);
    }
    if (steps.empty() || relative.is_absolute()) throw InputError(fmt::format("{}: not a file inside the submission", shown));
    for (size_t i = 0; i < steps.size(); ++i) {
        const bool last = i + 1 == steps.size();
        // O_NONBLOCK: a FIFO opens without waiting for a writer, and is refused below.
        const int flags = O_RDONLY | O_NOFOLLOW | O_CLOEXEC | O_NOCTTY | (last ? O_NONBLOCK : O_DIRECTORY);
        Fd next(::openat(dir.get(), steps[i].c_str(), flags));
        if (next.get() < 0) {
            const int err = errno;
            const std::string step = printable(steps[i].string());
            throw InputError(fmt::format("{}: {}{}", shown, last ? "" : fmt::format("{} is ", step),
                                         why_not(err, last)));
        }
        dir = std::move(next);
    }
    struct stat st{};
    if (::fstat(dir.get(), &st) != 0 || !S_ISREG(st.st_mode))
        throw InputError(fmt::format("{}: not a regular file; upload the file itself", shown));
    return dir;
}

}  // namespace

std::string read_submission_file(const fs::path& folder, const fs::path& relative, const std::string& shown,
                                 size_t max_bytes, const std::string& what) {
    const Fd fd = open_below(folder, relative, shown);
    std::string bytes;
    char chunk[1 << 16];
    while (bytes.size() <= max_bytes) {
        const ssize_t n = ::read(fd.get(), chunk, sizeof chunk);
        if (n < 0 && (errno == EINTR)) continue;
        if (n < 0) throw InputError(fmt::format("{}: cannot read {}: {}", shown, what, std::strerror(errno)));
        if (n == 0) break;
        bytes.append(chunk, size_t(n));
    }
    if (bytes.size() > max_bytes)
        throw InputError(fmt::format("{}: {} is over {} MiB; glint reads at most {} MiB", shown, what,
                                     max_bytes / kMiB, max_bytes / kMiB));
    return bytes;
}

void refuse_links_below(const fs::path& folder, const fs::path& relative, const std::string& shown) {
    (void)open_below(folder, relative, shown);
}

ShaderFile read_submission_shader(const fs::path& folder, const fs::path& relative, const std::string& shown) {
    ShaderFile f;
    f.name = shown;
    f.text = read_submission_file(folder, relative, shown, kMaxShaderBytes, "shader file");
    // As read_shader_file does: a byte-order mark is the editor's, not the shader's.
    if (f.text.starts_with("\xEF\xBB\xBF")) f.text.erase(0, 3);
    return f;
}

void require_text(const ShaderFile& file) {
    // A NUL too: glslang rejects it, but the driver still compiled the file
    // and its error quoted "line 1", which for /proc/self/environ was the
    // whole environment.
    const std::string_view text(file.text);
    const size_t at = first_non_text_byte(text);
    if (at == std::string_view::npos) return;
    const size_t line = 1 + size_t(std::count(text.begin(), text.begin() + std::ptrdiff_t(at), '\n'));
    const auto byte = static_cast<unsigned char>(text[at]);
    throw InputError(fmt::format("{}:{}: not a text file ({}); a shader is GLSL text, so glint neither compiles nor "
                                 "quotes it",
                                 file.name, line, byte == 0 ? std::string("a NUL byte") : fmt::format("byte 0x{:02x}", byte)));
}

namespace {

// with_submission made `file` as DIR/relative (or relative for "."): take DIR
// off again, a trailing separator or "./" in DIR being no different.
fs::path relative_to(const std::string& submission, const std::string& file) {
    fs::path base = fs::path(submission).lexically_normal();
    if (!base.has_filename()) base = base.parent_path();
    if (base.empty() || base == ".") return fs::path(file).lexically_normal();
    return fs::path(file).lexically_normal().lexically_relative(base);
}

}  // namespace

ShaderPair read_check_shaders(const std::string& submission, const std::string& vert, const std::string& frag) {
    ShaderPair pair = submission.empty()
                          ? ShaderPair{read_shader_file(vert), read_shader_file(frag)}
                          : ShaderPair{read_submission_shader(submission, relative_to(submission, vert), vert),
                                       read_submission_shader(submission, relative_to(submission, frag), frag)};
    require_text(pair.vertex);
    require_text(pair.fragment);
    return pair;
}

void refuse_project_links(const std::string& submission, const std::string& project) {
    if (!submission.empty()) refuse_links_below(submission, relative_to(submission, project), project);
}

}  // namespace glint
