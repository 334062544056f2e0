#pragma once
// Write-then-rename: readers see the old file or the whole new one, never half.
#include <filesystem>
#include <string>

namespace glint {

class AtomicFile {
public:
    explicit AtomicFile(std::filesystem::path target);
    ~AtomicFile();  // removes the temporary file unless committed
    AtomicFile(const AtomicFile&) = delete;
    AtomicFile& operator=(const AtomicFile&) = delete;

    const std::filesystem::path& temp_path() const { return temp_; }
    void commit();  // renames the temporary file over the target

private:
    std::filesystem::path target_, temp_;
    bool committed_ = false;
};

// Writes `contents` to `path` atomically, creating parent directories.
void write_file_atomically(const std::filesystem::path& path, const std::string& contents);

}  // namespace glint
