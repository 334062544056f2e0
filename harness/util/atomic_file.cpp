#include "util/atomic_file.hpp"

#include <fstream>
#include <stdexcept>
#include <system_error>

#include <unistd.h>

namespace glint {

AtomicFile::AtomicFile(std::filesystem::path target) : target_(std::move(target)) {
    if (target_.has_parent_path()) std::filesystem::create_directories(target_.parent_path());
    temp_ = target_;
    temp_ += ".tmp" + std::to_string(::getpid());
}

AtomicFile::~AtomicFile() {
    if (!committed_) {
        std::error_code ec;
        std::filesystem::remove(temp_, ec);
    }
}

void AtomicFile::commit() {
    std::filesystem::rename(temp_, target_);
    committed_ = true;
}

void write_file_atomically(const std::filesystem::path& path, const std::string& contents) {
    AtomicFile file(path);
    {
        std::ofstream out(file.temp_path(), std::ios::binary);
        out << contents;
        if (!out) throw std::runtime_error(path.string() + ": cannot write");
    }
    file.commit();
}

}  // namespace glint
