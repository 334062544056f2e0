#include "sweep/progress_bar.hpp"

#include <fmt/format.h>
#include <sys/ioctl.h>
#include <unistd.h>

namespace glint {

namespace {

void write_all(int fd, const std::string& s) {
    const char* p = s.data();
    size_t left = s.size();
    while (left > 0) {
        const ssize_t n = ::write(fd, p, left);
        if (n <= 0) return;
        p += n;
        left -= size_t(n);
    }
}

}  // namespace

std::string progress_line(size_t done, size_t total, const std::string& what, size_t width) {
    constexpr size_t kBar = 24;
    const size_t filled = total ? kBar * done / total : kBar;
    std::string line = fmt::format("[{:#<{}}{:-<{}}] {}/{}", "", filled, "", kBar - filled, done, total);
    if (!what.empty()) line += fmt::format("  {}", what);
    if (line.size() > width) line.resize(width);
    return line;
}

ProgressBar::ProgressBar(int fd) : fd_(fd), enabled_(::isatty(fd) == 1) {}

ProgressBar::~ProgressBar() { clear(); }

void ProgressBar::update(size_t done, size_t total, const std::string& what) {
    if (!enabled_) return;
    winsize ws{};
    const size_t columns = ::ioctl(fd_, TIOCGWINSZ, &ws) == 0 && ws.ws_col > 1 ? size_t(ws.ws_col) - 1 : 79;
    write_all(fd_, "\r\033[K" + progress_line(done, total, what, columns));
    drawn_ = true;
}

void ProgressBar::clear() {
    if (!enabled_ || !drawn_) return;
    write_all(fd_, "\r\033[K");
    drawn_ = false;
}

}  // namespace glint
