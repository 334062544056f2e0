#pragma once
// Write-then-rename: readers see the old file or the whole new one, never half.
// Every step is checked through close and rename: a full disk or a read-only
// directory is an OutputError, never a silently truncated report.
#include <filesystem>
#include <string>

namespace glint {

class AtomicFile {
public:
    explicit AtomicFile(std::filesystem::path target);  // OutputError if the directory cannot be made
    ~AtomicFile();  // removes the temporary file unless committed
    AtomicFile(const AtomicFile&) = delete;
    AtomicFile& operator=(const AtomicFile&) = delete;

    const std::filesystem::path& temp_path() const { return temp_; }
    void commit();  // renames the temporary file over the target; OutputError on failure

private:
    std::filesystem::path target_, temp_;
    bool committed_ = false;
};

// Writes `contents` to `path` atomically, creating parent directories.
// Throws OutputError when any write, the close or the rename fails.
void write_file_atomically(const std::filesystem::path& path, const std::string& contents);

// Writes all of `data` to the open descriptor, retrying short writes and EINTR;
// false (errno set) on the first failure.
bool write_all(int fd, const char* data, size_t size);

// The temporary files AtomicFile leaves when its process is killed mid-write
// (NAME.tmpPID), under `dir`; removed, and how many.
size_t remove_stale_temp_files(const std::filesystem::path& dir);

// OutputError unless a file can be created in `path`'s directory (created if
// missing): --json, --junit, --gradescope are checked before anything renders,
// so an output fault never surfaces as a verdict on the shader.
void check_file_writable(const std::filesystem::path& path, const std::string& what);

// The same for a directory that will hold files (--report).
void check_dir_writable(const std::filesystem::path& dir, const std::string& what);

}  // namespace glint
