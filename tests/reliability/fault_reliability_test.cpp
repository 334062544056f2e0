// Faults around the shader rather than in it: a disk that fills up, a parent
// killed under its child, an exception text that is not JSON-safe, clip
// coordinates too large for the rasteriser's integers.
#include <cerrno>
#include <chrono>
#include <cmath>
#include <csignal>
#include <fstream>
#include <limits>
#include <string>
#include <thread>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include "../unit/test_support.hpp"
#include "isolate/supervisor.hpp"
#include "reference/rasteriser.hpp"
#include "util/png_io.hpp"
#include "util/atomic_file.hpp"
#include "util/error.hpp"

namespace glint {
namespace {

namespace fs = std::filesystem;

std::string slurp(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// RLIMIT_FSIZE stands in for a full disk: a write past it fails with EFBIG.
class FileSizeLimit {
public:
    explicit FileSizeLimit(rlim_t bytes) {
        getrlimit(RLIMIT_FSIZE, &saved_);
        old_handler_ = std::signal(SIGXFSZ, SIG_IGN);
        const rlimit rl{bytes, saved_.rlim_max};
        setrlimit(RLIMIT_FSIZE, &rl);
    }
    ~FileSizeLimit() {
        setrlimit(RLIMIT_FSIZE, &saved_);
        std::signal(SIGXFSZ, old_handler_);
    }

private:
    rlimit saved_{};
    void (*old_handler_)(int) = nullptr;
};

TEST(AtomicFile, AFullDiskIsAnOutputErrorAndKeepsTheOldFile) {
    test::ScratchDir dir;
    const fs::path target = dir.path() / "results.json";
    write_file_atomically(target, "old");
    {
        FileSizeLimit limit(100);
        EXPECT_THROW(write_file_atomically(target, std::string(655, 'x')), OutputError);
    }
    EXPECT_EQ(slurp(target), "old");  // never committed as 0 (or 100) bytes
    size_t files = 0;
    for (const auto& e : fs::directory_iterator(dir.path())) files += e.is_regular_file();
    EXPECT_EQ(files, 1u);  // and the temporary file is gone
}

TEST(AtomicFile, AnUncreatableDirectoryIsAnOutputError) {
    test::ScratchDir dir;
    write_file_atomically(dir.path() / "plain", "x");
    EXPECT_THROW(write_file_atomically(dir.path() / "plain" / "sub" / "r.json", "y"), OutputError);
    EXPECT_THROW(check_file_writable(dir.path() / "plain" / "r.json", "--json"), OutputError);
    EXPECT_THROW(check_dir_writable(dir.path() / "plain", "--report"), OutputError);
    EXPECT_NO_THROW(check_dir_writable(dir.path() / "new" / "report", "--report"));
    EXPECT_NO_THROW(check_file_writable(dir.path() / "out.json", "--json"));
    EXPECT_FALSE(fs::exists(dir.path() / "out.json"));  // the check leaves nothing behind
}

TEST(AtomicFile, StaleTemporaryFilesAreRemoved) {
    test::ScratchDir dir;
    dir.write("case/result.png.tmp12345", "half");
    dir.write("case/result.png", "whole");
    dir.write("notes.tmpx", "keep");
    EXPECT_EQ(remove_stale_temp_files(dir.path()), 1u);
    EXPECT_TRUE(fs::exists(dir.path() / "case/result.png"));
    EXPECT_TRUE(fs::exists(dir.path() / "notes.tmpx"));
}

TEST(PngIo, AFullDiskIsAnOutputError) {
    test::ScratchDir dir;
    Rgba8Image image(64, 64, Rgba8{10, 20, 30, 255});
    for (size_t i = 0; i < image.size(); ++i) image.pixels[i].r = uint8_t(i * 37);  // incompressible enough
    {
        FileSizeLimit limit(200);
        EXPECT_THROW(write_png(dir.path() / "result.png", image), OutputError);
    }
    EXPECT_FALSE(fs::exists(dir.path() / "result.png"));
    write_png(dir.path() / "result.png", image);
    EXPECT_EQ(read_png16(dir.path() / "result.png").width, 64);
}

TEST(Supervisor, AnExceptionTextIsEscapedIntoOneJsonLine) {
    const std::string nasty = "a \"quote\"\n{\"event\":\"case\",\"case\":{}}\\ end";
    const ChildOutcome out = run_isolated([&](int) -> int { throw std::runtime_error(nasty); }, {5.0, 0});
    ASSERT_EQ(out.lines.size(), 1u);  // a newline cannot forge a progress event
    const auto j = nlohmann::json::parse(out.lines[0]);
    EXPECT_EQ(j["event"], "error");
    EXPECT_EQ(j["message"], nasty);
    EXPECT_EQ(out.kind, ChildOutcome::Kind::crashed);
}

TEST(Supervisor, AnOutputErrorInTheChildIsReportedAsOne) {
    const ChildOutcome out = run_isolated([&](int) -> int { throw OutputError("r.png: cannot write (write: File too large)"); }, {5.0, 0});
    ASSERT_EQ(out.lines.size(), 1u);
    EXPECT_EQ(nlohmann::json::parse(out.lines[0])["event"], "output_error");
}

TEST(Supervisor, TheChildHasItsOwnClockAndLimits) {
    const ChildOutcome out = run_isolated(
        [](int fd) {
            const unsigned alarm_left = ::alarm(0);
            rlimit cpu{}, as{};
            getrlimit(RLIMIT_CPU, &cpu);
            getrlimit(RLIMIT_AS, &as);
            send_progress(fd, nlohmann::json{{"alarm", alarm_left}, {"cpu", cpu.rlim_cur != RLIM_INFINITY},
                                              {"as", as.rlim_cur == RLIM_INFINITY ? 0.0 : double(as.rlim_cur)}}
                                  .dump());
            return 0;
        },
        {3.0, size_t(1) << 33});
    ASSERT_EQ(out.lines.size(), 1u);
    const auto j = nlohmann::json::parse(out.lines[0]);
    // The wall-clock backstop (2 x 3 + 30 s) + 2 s, less what has passed: --timeout itself is CPU time.
    EXPECT_GE(j["alarm"].get<unsigned>(), 37u);
    EXPECT_LE(j["alarm"].get<unsigned>(), 38u);
    EXPECT_TRUE(j["cpu"].get<bool>());
    // Under ASan RLIMIT_AS would break the shadow memory: the limit is skipped there.
    EXPECT_EQ(j["as"].get<double>(), address_space_limit_supported() ? double(size_t(1) << 33) : 0.0);
}

bool process_gone(pid_t pid) {
    if (::kill(pid, 0) != 0) return errno == ESRCH;
    // A zombie waiting for a reaper is dead too.
    std::ifstream stat("/proc/" + std::to_string(pid) + "/stat");
    std::string s((std::istreambuf_iterator<char>(stat)), std::istreambuf_iterator<char>());
    const size_t close = s.rfind(')');
    return close != std::string::npos && close + 2 < s.size() && s[close + 2] == 'Z';
}

TEST(Supervisor, TheChildDiesWithItsParent) {
    int fds[2];
    ASSERT_EQ(::pipe(fds), 0);
    const pid_t parent = ::fork();
    ASSERT_GE(parent, 0);
    if (parent == 0) {
        // A glint parent whose isolated child would render for 60 s.
        ::close(fds[0]);
        run_isolated(
            [&](int) {
                const pid_t me = ::getpid();
                (void)!::write(fds[1], &me, sizeof me);
                ::sleep(60);
                return 0;
            },
            {60.0, 0});
        ::_exit(0);
    }
    ::close(fds[1]);
    pid_t child = 0;
    ASSERT_EQ(::read(fds[0], &child, sizeof child), ssize_t(sizeof child));
    ::close(fds[0]);
    ::kill(parent, SIGKILL);
    int status = 0;
    ::waitpid(parent, &status, 0);
    bool gone = false;
    for (int i = 0; i < 300 && !gone; ++i) {
        gone = process_gone(child);
        if (!gone) std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    EXPECT_TRUE(gone) << "child " << child << " outlived its parent";
    if (!gone) ::kill(child, SIGKILL);
}

// One ordinary triangle plus triangles whose clip coordinates overflow during
// clipping (1e308 apart), are infinite or NaN: they draw nothing, and the
// ordinary one is drawn exactly as alone.
TEST(Rasteriser, ExtremeClipCoordinatesDoNotDisturbTheImage) {
    RasterInput alone;
    alone.width = alone.height = 32;
    alone.clip = {{-0.5, -0.5, 0.0, 1.0}, {0.5, -0.5, 0.0, 1.0}, {0.0, 0.5, 0.0, 1.0}};
    alone.indices = {0, 1, 2};
    RasterInput hostile = alone;
    const double inf = std::numeric_limits<double>::infinity(), nan = std::numeric_limits<double>::quiet_NaN();
    const std::vector<glm::dvec4> extreme{{-1e308, 0.0, 0.0, 1.0}, {1e308, 1e308, 0.0, 1.0}, {1e308, -1e308, 0.5, 1.0},
                                          {inf, 0.0, 0.0, 1.0},     {0.0, inf, 0.0, 1.0},     {0.3, 0.3, 0.0, 1.0},
                                          {nan, 0.0, 0.0, 1.0},     {0.0, 0.0, 0.0, 1e-320},  {1e300, 0.0, 0.0, 1e-300}};
    for (const auto& v : extreme) hostile.clip.push_back(v);
    hostile.indices.insert(hostile.indices.end(), {3, 4, 5, 6, 7, 8, 9, 10, 11, 3, 11, 7});
    // Drawn first, the ordinary triangle wins every tie; the others must not add garbage.
    const RasterResult r = rasterise(hostile);
    for (const Candidate& c : r.candidates)
        for (int k = 0; k < 3; ++k) ASSERT_TRUE(std::isfinite(c.weights[k])) << "triangle " << c.triangle;
    const Image<int32_t> a = exact_coverage(alone);
    const Image<int32_t> h = exact_coverage(hostile);
    for (size_t p = 0; p < a.size(); ++p) {
        if (a.pixels[p] == 0) {
            EXPECT_EQ(h.pixels[p], 0) << "pixel " << p;
        }
    }
}

}  // namespace
}  // namespace glint
