#include "util/atomic_file.hpp"

#include <cerrno>
#include <cstring>
#include <system_error>

#include <fcntl.h>
#include <fmt/format.h>
#include <unistd.h>

#include "util/error.hpp"

namespace glint {
namespace fs = std::filesystem;

namespace {

[[noreturn]] void fail(const fs::path& path, const std::string& step, int err) {
    throw OutputError(fmt::format("{}: cannot write ({}: {})", path.string(), step, std::strerror(err)));
}

void make_parent(const fs::path& target) {
    if (!target.has_parent_path()) return;
    std::error_code ec;
    fs::create_directories(target.parent_path(), ec);
    if (ec) throw OutputError(fmt::format("{}: cannot create the directory ({})", target.parent_path().string(), ec.message()));
}

// Writes and closes one file; errno-checked at every step, the close included
// (NFS and some full-disk cases report there).
void write_and_close(const fs::path& file, const fs::path& named, const std::string& contents) {
    const int fd = ::open(file.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
    if (fd < 0) fail(named, "open", errno);
    if (!write_all(fd, contents.data(), contents.size())) {
        const int err = errno;
        ::close(fd);
        fail(named, "write", err);
    }
    if (::close(fd) != 0) fail(named, "close", errno);
}

}  // namespace

bool write_all(int fd, const char* data, size_t size) {
    while (size > 0) {
        const ssize_t n = ::write(fd, data, size);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) {
            if (n == 0) errno = ENOSPC;
            return false;
        }
        data += n;
        size -= size_t(n);
    }
    return true;
}

AtomicFile::AtomicFile(fs::path target) : target_(std::move(target)) {
    make_parent(target_);
    temp_ = target_;
    temp_ += ".tmp" + std::to_string(::getpid());
}

AtomicFile::~AtomicFile() {
    if (!committed_) {
        std::error_code ec;
        fs::remove(temp_, ec);
    }
}

void AtomicFile::commit() {
    std::error_code ec;
    fs::rename(temp_, target_, ec);
    if (ec) throw OutputError(fmt::format("{}: cannot write (rename: {})", target_.string(), ec.message()));
    committed_ = true;
}

void write_file_atomically(const fs::path& path, const std::string& contents) {
    AtomicFile file(path);
    write_and_close(file.temp_path(), path, contents);
    file.commit();
}

size_t remove_stale_temp_files(const fs::path& dir) {
    std::error_code ec;
    size_t removed = 0;
    for (auto it = fs::recursive_directory_iterator(dir, ec); !ec && it != fs::recursive_directory_iterator();
         it.increment(ec)) {
        const std::string ext = it->path().extension().string();
        if (ext.size() > 4 && ext.compare(0, 4, ".tmp") == 0 &&
            ext.find_first_not_of("0123456789", 4) == std::string::npos && it->is_regular_file(ec)) {
            std::error_code rm;
            removed += fs::remove(it->path(), rm) ? 1 : 0;
        }
    }
    return removed;
}

void check_file_writable(const fs::path& path, const std::string& what) {
    std::error_code ec;
    if (fs::is_directory(path, ec))
        throw OutputError(fmt::format("{} {}: is a directory, not a file", what, path.string()));
    const fs::path probe = fs::path(path).concat(".probe" + std::to_string(::getpid()));
    try {
        make_parent(path);
        write_and_close(probe, path, "glint checks that it can write here\n");
    } catch (const OutputError& e) {
        fs::remove(probe, ec);
        throw OutputError(fmt::format("{}: {}", what, e.what()));
    }
    fs::remove(probe, ec);
}

void check_dir_writable(const fs::path& dir, const std::string& what) {
    std::error_code ec;
    if (fs::exists(dir, ec) && !fs::is_directory(dir, ec))
        throw OutputError(fmt::format("{} {}: exists and is not a directory", what, dir.string()));
    check_file_writable(dir / ".glint-write-check", what);
}

}  // namespace glint
