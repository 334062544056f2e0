#pragma once
// A one-line progress bar on a terminal; silent when the stream is not a TTY,
// so logs and pipes get only the results.
#include <cstddef>
#include <string>

namespace glint {

class ProgressBar {
public:
    explicit ProgressBar(int fd = 2);  // enabled when `fd` is a terminal
    ~ProgressBar();                    // clears the line
    bool enabled() const { return enabled_; }
    void update(size_t done, size_t total, const std::string& what);
    void clear();

private:
    int fd_;
    bool enabled_;
    bool drawn_ = false;
};

// The line update() draws, without the carriage return: "[#####-----]  5/10  what".
std::string progress_line(size_t done, size_t total, const std::string& what, size_t width = 80);

}  // namespace glint
