// Issue 22, round 3, findings 2 and 15: glslang on a student's text runs under
// the check's limits wherever glint runs it, and --timeout is CPU time, which
// load on the machine does not stretch.
#include <gtest/gtest.h>

#include <sys/resource.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <csignal>
#include <string>
#include <thread>
#include <vector>

#include "isolate/supervisor.hpp"
#include "isolate/worker_pool.hpp"
#include "run/isolated_validation.hpp"
#include "shader/glslang_validator.hpp"

using namespace glint;

namespace {

// `depth` levels of ten: 10^depth terms from a few hundred bytes.
std::string macro_bomb(int depth) {
    std::string s = "#version 300 es\nprecision highp float;\nuniform float u;\n#define M0 u+u+u+u+u+u+u+u+u+u\n";
    for (int i = 1; i < depth; ++i) {
        s += "#define M" + std::to_string(i) + " ";
        for (int k = 0; k < 10; ++k) s += (k ? "+M" : "M") + std::to_string(i - 1);
        s += "\n";
    }
    s += "out vec4 fragColor;\nvoid main() { float y = M" + std::to_string(depth - 1) + "; fragColor = vec4(y); }\n";
    return s;
}

const char* kVertex = R"(#version 300 es
in vec3 vertexPosition;
in vec3 vertexNormal;
uniform mat4 mMatrix, vMatrix, pMatrix;
out vec3 n;
void main() { n = vertexNormal; gl_Position = pMatrix * vMatrix * mMatrix * vec4(vertexPosition, 1.0); }
)";

const char* kFragment = R"(#version 300 es
precision highp float;
in vec3 n;
uniform vec3 objectColor;
uniform float weights[3];
out vec4 fragColor;
void main() { fragColor = vec4(objectColor * max(n.z, 0.0) * weights[2], 1.0); }
)";

ShaderPair pair(const std::string& frag) { return {{"a.vert", kVertex, 0}, {"b.frag", frag, 0}}; }

long max_rss_kib() {
    rusage u{};
    ::getrusage(RUSAGE_SELF, &u);
    return u.ru_maxrss;
}

double seconds_since(std::chrono::steady_clock::time_point t) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

void burn_cpu(double seconds) {
    const auto start = std::chrono::steady_clock::now();
    timespec ts{};
    double used = 0;
    volatile double x = 1.0;
    while (used < seconds) {
        for (int i = 0; i < 100000; ++i) x = x * 1.0000001 + 1e-9;
        ::clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
        used = double(ts.tv_sec) + 1e-9 * double(ts.tv_nsec);
        if (seconds_since(start) > 120) break;
    }
}

// Busy threads on every core (and more), for as long as the object lives.
struct Load {
    std::atomic<bool> stop{false};
    std::vector<std::thread> threads;
    explicit Load(unsigned n) {
        for (unsigned i = 0; i < n; ++i)
            threads.emplace_back([this] {
                while (!stop.load(std::memory_order_relaxed)) {}
            });
    }
    ~Load() {
        stop = true;
        for (auto& t : threads) t.join();
    }
};

}  // namespace

TEST(IsolatedValidation, AMacroBombEndsUnderTheLimitsAndThisProcessStaysSmall) {
    const long rss_before = max_rss_kib();
    const auto start = std::chrono::steady_clock::now();
    const IsolationLimits limits{3.0, size_t(1024) << 20};
    const IsolatedValidation v = validate_isolated(pair(macro_bomb(8)), limits);
    const double wall = seconds_since(start);
    EXPECT_FALSE(v.result.has_value());
    EXPECT_TRUE(v.failure.find("did not finish within --timeout") != std::string::npos ||
                v.failure.find("ran out of memory (--memory-limit 1024 MiB)") != std::string::npos)
        << v.failure;
    EXPECT_LT(wall, limits.wall_backstop_s() + 5.0);
    // The glslang that grew was the child's.
    EXPECT_LT(max_rss_kib() - rss_before, 200 * 1024);
}

TEST(IsolatedValidation, AnExpressionTooDeepForGlslangsStackIsTheChildsCrash) {
    // 10^6 terms: glslang's recursive passes overflow the stack (it took `glint export` down).
    const IsolatedValidation v = validate_isolated(pair(macro_bomb(6)), {20.0, size_t(2048) << 20});
    EXPECT_FALSE(v.result.has_value());
    EXPECT_FALSE(v.failure.empty());
    EXPECT_EQ(v.failure.rfind("glslang ", 0), 0u) << v.failure;
}

TEST(IsolatedValidation, TheChildsAnswerIsGlslangsOwn) {
    const ShaderPair p = pair(kFragment);
    const ValidationResult here = validate_with_glslang(p);
    const IsolatedValidation there = validate_isolated(p, {10.0, 0});
    ASSERT_TRUE(there.result.has_value()) << there.failure;
    const ValidationResult& v = *there.result;
    ASSERT_TRUE(here.ok);
    EXPECT_TRUE(v.ok);
    EXPECT_EQ(v.version.number, here.version.number);
    EXPECT_EQ(v.version.es, here.version.es);
    ASSERT_EQ(v.reflection.uniforms.size(), here.reflection.uniforms.size());
    for (size_t i = 0; i < v.reflection.uniforms.size(); ++i) {
        EXPECT_EQ(v.reflection.uniforms[i].name, here.reflection.uniforms[i].name);
        EXPECT_EQ(v.reflection.uniforms[i].type, here.reflection.uniforms[i].type);
        EXPECT_EQ(v.reflection.uniforms[i].gl_type, here.reflection.uniforms[i].gl_type);
        EXPECT_EQ(v.reflection.uniforms[i].array_size, here.reflection.uniforms[i].array_size);
    }
    ASSERT_EQ(v.reflection.attributes.size(), here.reflection.attributes.size());
    for (size_t i = 0; i < v.reflection.attributes.size(); ++i)
        EXPECT_EQ(v.reflection.attributes[i].name, here.reflection.attributes[i].name);
    EXPECT_TRUE(v.reflection.uses("weights[0]") == here.reflection.uses("weights[0]"));
}

TEST(IsolatedValidation, ARejectionComesBackWithItsDiagnostics) {
    const IsolatedValidation v = validate_isolated(pair("#version 300 es\nvoid main() { nonsense; }\n"), {10.0, 0});
    ASSERT_TRUE(v.result.has_value()) << v.failure;
    EXPECT_FALSE(v.result->ok);
    ASSERT_FALSE(v.result->diagnostics.empty());
    EXPECT_EQ(v.result->diagnostics.front().file, "b.frag");
    EXPECT_EQ(v.result->diagnostics.front().line, 2);
}

TEST(CpuTimeLimit, AChildThatWaitsIsNotTimedOutByTheWallClock) {
    // 2.5 s asleep under a 1 s limit: before, a wall-clock limit killed it at 1 s.
    const ChildOutcome out = run_isolated([](int) { ::usleep(2500000); return 0; }, {1.0, 0});
    EXPECT_EQ(out.kind, ChildOutcome::Kind::exited) << out.describe();
    EXPECT_GE(out.wall_s, 2.4);
}

TEST(CpuTimeLimit, AChildThatSpinsIsStoppedAtItsCpuTime) {
    const ChildOutcome out = run_isolated([](int) { burn_cpu(1e9); return 0; }, {1.0, 0});
    EXPECT_EQ(out.kind, ChildOutcome::Kind::timed_out);
    EXPECT_FALSE(out.wall_backstop);
    EXPECT_GE(out.cpu_s, 1.0);
    EXPECT_LT(out.cpu_s, 2.0);
    EXPECT_EQ(out.describe(), "timed out (used its 1 s of CPU time)");  // the same words in every run
}

TEST(CpuTimeLimit, LoadDoesNotStretchIt) {
    // 0.6 s of work under a 1 s limit, while twice as many busy threads as
    // cores compete: the wall time passes 1 s (a wall-clock limit killed it),
    // the CPU time does not.
    Load load(2 * std::max(1u, std::thread::hardware_concurrency()));
    const ChildOutcome out = run_isolated([](int) { burn_cpu(0.6); return 0; }, {1.0, 0});
    EXPECT_EQ(out.kind, ChildOutcome::Kind::exited) << out.describe() << " after " << out.wall_s << " s wall";
    std::cout << "0.6 CPU-s under load: " << out.wall_s << " s wall, " << out.cpu_s << " s CPU\n";
}

TEST(CpuTimeLimit, AWorkersJobsEachHaveTheirOwnBudget) {
    // Three jobs of 0.5 CPU-s in one worker under a 1 s limit each (1.5 s in
    // all), then one that spins: only that one times out, and the job after it
    // gets a fresh worker.
    Load load(2 * std::max(1u, std::thread::hardware_concurrency()));
    std::vector<ChildOutcome> outcomes(5);
    std::vector<pid_t> pids(5, 0);
    run_in_workers(
        5, [](size_t) { return IsolationLimits{1.0, 0}; },
        [](size_t job, int fd) {
            send_progress(fd, std::to_string(::getpid()));
            burn_cpu(job == 3 ? 1e9 : 0.5);
            return 0;
        },
        [&](size_t job, ChildOutcome o) {
            if (!o.lines.empty()) pids[job] = pid_t(std::stol(o.lines.front()));
            outcomes[job] = std::move(o);
        });
    for (size_t j : {0u, 1u, 2u, 4u}) EXPECT_EQ(outcomes[j].kind, ChildOutcome::Kind::exited) << j << ": " << outcomes[j].describe();
    EXPECT_EQ(outcomes[3].kind, ChildOutcome::Kind::timed_out);
    EXPECT_FALSE(outcomes[3].wall_backstop);
    EXPECT_EQ(pids[0], pids[2]);  // one worker served the first three
    EXPECT_NE(pids[4], pids[3]);
}

TEST(CpuTimeLimit, TheWallClockBackstopStillEndsAChildThatBlocks) {
    // The default rule: twice the CPU limit plus 30 s.
    EXPECT_DOUBLE_EQ((IsolationLimits{0.05, 0}.wall_backstop_s()), 30.1);
    // The same path with a 1 s fixed part (the default's 30 s would hold a ctest slot for
    // half a minute): a child that blocks, using no CPU, is ended by the wall clock alone.
    IsolationLimits limits{0.05, 0};
    limits.backstop_slack_s = 1.0;
    EXPECT_DOUBLE_EQ(limits.wall_backstop_s(), 1.1);
    const auto start = std::chrono::steady_clock::now();
    const ChildOutcome out = run_isolated([](int) { ::pause(); return 0; }, limits);
    const double wall = seconds_since(start);
    EXPECT_EQ(out.kind, ChildOutcome::Kind::timed_out);
    EXPECT_TRUE(out.wall_backstop);
    EXPECT_GE(wall, 1.1);
    // Not the default's 30 s (a generous bound: the machine may be loaded).
    EXPECT_LT(wall, 10.0);
    EXPECT_NE(out.describe().find("of wall time (the backstop"), std::string::npos) << out.describe();
}
