// glint grade DIR --task T: every submission in DIR (one sub-folder each),
// checked in long-lived isolated workers (or, with --per-process, each by a
// `glint check` child process), in parallel; per-submission reports and one
// summary CSV in OUTDIR.
#include <algorithm>
#include <atomic>
#include <csignal>
#include <iostream>
#include <map>
#include <memory>

#include <fmt/format.h>
#include <sys/ioctl.h>
#include <unistd.h>

#include "cli/verbs.hpp"
#include "crosscheck/cross_check.hpp"
#include "grade/grade_in_workers.hpp"
#include "grade/grade_runner.hpp"
#include "grade/shards.hpp"
#include "report/course_file.hpp"
#include "util/input_limits.hpp"
#include "report/text_report.hpp"
#include "util/atomic_file.hpp"
#include "util/error.hpp"
#include "util/printable.hpp"
#include "util/stopwatch.hpp"

namespace glint {

namespace fs = std::filesystem;

namespace {

struct GradeArgs {
    CommonOptions common;  // --root, --meshes
    std::string dir, task, out, assets;
    int jobs = 2;
    double timeout_s = 10.0;
    double memory_limit_mib = -1;
    std::vector<std::string> binds;
    std::string images = "failing";
    bool per_process = false;
    std::string convention, precision, zero_init, cross_check;
    std::string config, shard;
    std::vector<std::string> merge;
};

// The task's case files (for the cross-check's time limit, which grows with them).
size_t case_files(const DataPaths& paths, const std::string& task) {
    size_t n = 0;
    std::error_code ec;
    for (const auto& e : fs::recursive_directory_iterator(paths.cases() / task, ec))
        n += e.is_regular_file() && e.path().extension() == ".toml";
    return n;
}

// grade --cross-check: each check gets it, and the per-process watchdog (2 x
// --timeout + 60 s) the browser's own limit on top, so it never cuts a browser
// that is still within its time.
constexpr double kWatchdogAllowance_s = 60.0;
void add_cross_check(GradeOptions& o, const std::string& kind, size_t cases) {
    o.extra.insert(o.extra.end(), {"--cross-check", kind});
    o.watchdog_s = 2.0 * o.timeout_s + kWatchdogAllowance_s + browser_time_limit_s(o.timeout_s, cases);
}

// Each submission's cross-check, as its check.json counts it.
void record_cross_check(std::vector<GradeResult>& results, const fs::path& out) {
    for (auto& r : results) {
        const auto report = read_check_report(out / r.folder / "check.json");
        r.cross_check = report && report->is_object() ? cross_check_of(*report) : "not run";
    }
}

void print_cross_check(std::ostream& out, const std::vector<GradeResult>& results, const std::string& kind) {
    size_t flagged = 0;
    for (const auto& r : results)
        flagged += r.cross_check && !r.cross_check->starts_with("0 of") && *r.cross_check != "not run";
    out << fmt::format("cross-check ({}): {} of {} submissions have a case the browser shows otherwise "
                       "(summary.csv's cross_check column)\n",
                       kind, flagged, results.size());
}

std::atomic<bool> g_stop{false};
extern "C" void on_stop_signal(int) { g_stop = true; }

int terminal_width(int fd) {
    winsize ws{};
    if (::ioctl(fd, TIOCGWINSZ, &ws) == 0 && ws.ws_col >= 40) return ws.ws_col;
    return 80;
}

// A one-line progress bar on a terminal's stderr, redrawn in place.
class GradeProgressBar {
public:
    GradeProgressBar() : enabled_(::isatty(2)), colour_(colour_wanted(2)) {}
    void draw(const GradeProgress& p) {
        if (!enabled_) return;
        const int width = terminal_width(2);
        const int bar = 24;
        const int filled = p.total ? int(bar * p.done / p.total) : bar;
        const int secs = int(p.elapsed_s);
        std::string running;
        for (const auto& n : p.running) running += (running.empty() ? "" : ", ") + printable(n);  // not obeyed
        std::string hashes(size_t(filled), '#'), dots(size_t(bar - filled), '.');
        std::string text = fmt::format(" {}/{}  {}:{:02}  {}", p.done, p.total, secs / 60, secs % 60, running);
        const size_t room = size_t(std::max(0, width - bar - 3));
        if (text.size() > room) text = text.substr(0, room);
        const std::string line = "[" + (colour_ && filled ? "\033[32m" + hashes + "\033[0m" : hashes) + dots + "]" + text;
        const size_t visible = size_t(bar) + 2 + text.size();
        std::cerr << "\r" << line << std::string(last_ > visible ? last_ - visible : 0, ' ') << std::flush;
        last_ = visible;
    }
    void clear() {
        if (enabled_ && last_) std::cerr << "\r" << std::string(last_, ' ') << "\r" << std::flush;
        last_ = 0;
    }

private:
    bool enabled_, colour_;
    size_t last_ = 0;
};

const char* verdict_colour(GradeVerdict v) {
    switch (v) {
        case GradeVerdict::pass: return "32";
        case GradeVerdict::fail: return "31;1";
        case GradeVerdict::rejected: return "31";
        case GradeVerdict::input_error: return "33";
        case GradeVerdict::timed_out: case GradeVerdict::crashed: case GradeVerdict::cannot_check: return "35;1";
    }
    return "0";
}

void print_table(std::ostream& out, const std::vector<GradeResult>& results, bool colour) {
    size_t name_w = 10;
    for (const auto& r : results) name_w = std::max(name_w, std::min<size_t>(r.submission.size(), 32));
    const int width = ::isatty(1) ? terminal_width(1) : 120;
    out << fmt::format("{:<{}}  {:<11}  {:>7}  {:>5}  {:>6}  {}\n", "submission", name_w, "verdict", "cases", "score",
                       "time", "diagnosis");
    for (const auto& r : results) {
        std::string name = r.submission.size() > 32 ? r.submission.substr(0, 31) + "~" : r.submission;
        const std::string verdict = fmt::format("{:<11}", grade_verdict_name(r.verdict));
        std::string line_start = fmt::format("{:<{}}  ", name, name_w);
        std::string rest = fmt::format("  {:>7}  {:>5.2f}  {:>5.1f}s  ",
                                       fmt::format("{}/{}", r.cases_passed, r.cases_total), r.score, r.wall_s);
        const size_t used = line_start.size() + verdict.size() + rest.size();
        std::string diagnosis = r.diagnosis;
        const size_t room = size_t(std::max(20, width - int(used)));
        if (diagnosis.size() > room) diagnosis = diagnosis.substr(0, room - 3) + "...";
        out << line_start << (colour ? fmt::format("\033[{}m{}\033[0m", verdict_colour(r.verdict), verdict) : verdict)
            << rest << diagnosis << "\n";
    }
}

// What every submission's check gets: the grade's own limits and the check
// flags it passes through.
GradeOptions grade_options(const GradeArgs& a, const DataPaths& paths, const fs::path& out) {
    GradeOptions o;
    o.task = a.task;
    o.out_dir = out;
    o.jobs = a.jobs;
    o.timeout_s = a.timeout_s;
    o.images = a.images;
    o.extra = {"--root", fs::absolute(paths.root).string()};
    if (!paths.meshes.empty()) o.extra.insert(o.extra.end(), {"--meshes", fs::absolute(paths.meshes).string()});
    if (!a.assets.empty()) {
        if (!fs::is_directory(a.assets)) throw InputError(fmt::format("--assets {}: not a directory", a.assets));
        o.extra.insert(o.extra.end(), {"--assets", fs::absolute(a.assets).string()});
    }
    if (a.memory_limit_mib >= 0) o.extra.insert(o.extra.end(), {"--memory-limit", fmt::format("{}", a.memory_limit_mib)});
    if (!a.convention.empty()) o.extra.insert(o.extra.end(), {"--convention", a.convention});
    if (!a.precision.empty()) o.extra.insert(o.extra.end(), {"--precision", a.precision});
    if (!a.zero_init.empty()) o.extra.insert(o.extra.end(), {"--zero-init", a.zero_init});
    if (!a.cross_check.empty()) add_cross_check(o, a.cross_check, case_files(paths, a.task));
    if (!a.binds.empty()) {
        o.extra.push_back("--bind");
        o.extra.insert(o.extra.end(), a.binds.begin(), a.binds.end());
    }
    return o;
}

ExitCode run_merge(const GradeArgs& a) {
    if (!a.dir.empty() || !a.task.empty() || !a.shard.empty() || !a.config.empty())
        throw InputError("--merge takes only shard folders and --out (the shards already know their DIR, --task and --config)");
    if (a.out.empty()) throw InputError("--merge needs --out DIR, where the merged grade goes");
    std::vector<fs::path> shards(a.merge.begin(), a.merge.end());
    const ClassRecord merged = merge_shards(shards, a.out);
    print_table(std::cout, merged.results, colour_wanted(1));
    std::cout << fmt::format("{} submissions from {} shards merged into {}/ (summary.csv, grade.json, index.html)\n",
                             merged.results.size(), shards.size(), fs::path(a.out).string());
    return ExitCode::pass;
}

ExitCode run_grade(const GradeArgs& a) {
    if (!a.merge.empty()) return run_merge(a);
    if (a.dir.empty()) throw InputError("DIR is required (the folder of submissions), or --merge SHARD-OUT...");
    if (a.task.empty()) throw InputError("--task is required");
    // Both are read before anything is graded: a bad one is an input error now, not after an hour.
    const std::optional<ShardSpec> shard = a.shard.empty() ? std::nullopt : std::optional(parse_shard_spec(a.shard));
    std::optional<CourseFile> course;
    std::string course_text;
    if (!a.config.empty()) {
        course_text = read_capped_file(a.config, kMaxCaseBytes, "course file");
        course = parse_course_text(course_text, a.config);
        check_course_task(*course, a.task);
    }
    if (!parse_task(a.task))
        throw InputError(fmt::format("--task {}: not one of lambert, gouraud, phong, blinn-phong, flat", a.task));
    if (!fs::is_directory(a.dir)) throw InputError(fmt::format("{}: not a directory of submissions", a.dir));
    const DataPaths paths = resolve_paths(a.common.root, a.common.meshes);
    // No trailing separator (an empty last component): DIR.grade must be DIR's sibling.
    const auto normal = [](const fs::path& p) {
        fs::path n = fs::weakly_canonical(fs::absolute(p)).lexically_normal();
        return n.has_filename() || n == n.root_path() ? n : n.parent_path();
    };
    const fs::path dir = normal(a.dir);
    const fs::path out = a.out.empty() ? fs::path(dir.string() + ".grade") : normal(a.out);
    const auto [d_end, o_it] = std::mismatch(dir.begin(), dir.end(), out.begin(), out.end());
    if (d_end == dir.end())
        throw InputError(fmt::format("--out {}: must not lie inside the submissions folder {}", out.string(), dir.string()));

    const GradeOptions o = grade_options(a, paths, out);

    const auto listing = find_submissions(dir);
    if (listing.empty()) throw InputError(fmt::format("{}: no submission folders in it", dir.string()));
    const auto submissions = shard ? shard_of(listing, *shard) : listing;
    std::error_code ec;
    fs::create_directories(out, ec);
    if (ec || !fs::is_directory(out))
        throw InputError(fmt::format("--out {}: cannot create it: {}", out.string(), ec.message()));

    struct sigaction sa{};
    sa.sa_handler = on_stop_signal;
    sigemptyset(&sa.sa_mask);
    struct sigaction old_int{}, old_term{};
    ::sigaction(SIGINT, &sa, &old_int);
    ::sigaction(SIGTERM, &sa, &old_term);

    Stopwatch wall;
    GradeProgressBar bar;
    const auto draw = [&](const GradeProgress& p) { bar.draw(p); };
    auto results = a.per_process ? grade_submissions(submissions, o, draw, &g_stop)
                                 : grade_in_workers(submissions, o, draw, &g_stop);
    bar.clear();
    ::sigaction(SIGINT, &old_int, nullptr);
    ::sigaction(SIGTERM, &old_term, nullptr);

    if (!a.cross_check.empty()) record_cross_check(results, out);
    if (course) apply_course(results, *course, a.task);
    ClassRecord record;
    record.task = a.task;
    record.shard = shard;
    for (const auto& s : listing) record.listing.push_back(s.name);
    record.course = course ? course_digest(course_text) : "";
    record.results = results;
    write_class_files(out, record);
    print_table(std::cout, results, colour_wanted(1));
    std::map<GradeVerdict, size_t> counts;
    for (const auto& r : results) ++counts[r.verdict];
    std::string tally;
    for (const auto& [v, n] : counts) tally += fmt::format("{}{} {}", tally.empty() ? "" : ", ", n, grade_verdict_name(v));
    std::cout << fmt::format("{} of {} submissions graded{}: {}  ({:.1f} s, --jobs {})\n", results.size(),
                             submissions.size(),
                             shard ? fmt::format(" (shard {}/{} of {})", shard->index, shard->count, listing.size()) : "",
                             tally, wall.ms() / 1000.0, a.jobs);
    if (!a.cross_check.empty()) print_cross_check(std::cout, results, a.cross_check);
    std::cout << "summary written to " << (out / "summary.csv").string() << ", the class overview to "
              << (out / "index.html").string() << ", reports in " << out.string() << "/\n";
    if (g_stop) {
        std::cerr << "glint: grade interrupted; the summary lists the submissions graded so far\n";
        return ExitCode::interrupted;
    }
    return ExitCode::pass;
}

}  // namespace

Verb add_grade_verb(CLI::App& app) {
    auto args = std::make_shared<GradeArgs>();
    auto* cmd = app.add_subcommand(
        "grade",
        "Grade a folder of submissions (one sub-folder each: one *.vert and one *.frag, or a ShaderLabWeb export) in "
        "parallel; per-submission reports and summary.csv in OUTDIR. Exit 0 once every submission has a verdict "
        "(pass, fail, rejected, input-error, timed-out, crashed, cannot-check), 3 on usage errors");
    cmd->add_option("DIR", args->dir, "folder with one sub-folder per submission (required unless --merge)");
    cmd->add_option("--task", args->task, "lambert | gouraud | phong | blinn-phong | flat (required unless --merge)");
    cmd->add_option("--jobs,-j", args->jobs, "submissions checked at once (default 2)")->check(CLI::Range(1, 256));
    cmd->add_option("--out", args->out,
                    "where OUTDIR/<submission>/ (check.json, output.txt, report/), OUTDIR/summary.csv, "
                    "OUTDIR/grade.json (the class record --merge reads) and OUTDIR/index.html (the class overview, "
                    "one self-contained page) go (default: DIR.grade beside DIR); score = cases passed / applicable "
                    "cases");
    cmd->add_option("--timeout", args->timeout_s, "CPU-time limit in seconds for each submission's shaders, all their child's threads together (default 10; load does not stretch it, and a pair that runs out of it gets TIMEOUT on every case; wall-clock backstop 2 x this + 30 s)")
        ->check(CLI::PositiveNumber);
    cmd->add_option("--memory-limit", args->memory_limit_mib,
                    "address-space limit in MiB for each submission's shader process (default: check's)")
        ->check(CLI::NonNegativeNumber);
    cmd->add_option("--assets", args->assets,
                    "ShaderLabWeb's public/assets (teapot.obj, sphere.obj) for the scenes of exported projects, as for check");
    cmd->add_option("--bind", args->binds, "NAME=SEMANTIC or NAME=VALUE for every submission, as for check")->take_all();
    cmd->add_option("--images", args->images,
                    "which cases of each report get PNGs: failing (default; the ones a person looks at) or all")
        ->check(CLI::IsMember({"all", "failing"}));
    cmd->add_flag("--per-process", args->per_process,
                  "run each submission as its own `glint check` process (slower; the default shares long-lived "
                  "isolated workers, a fresh one after any crash or timeout)");
    cmd->add_option("--convention", args->convention, "shaderlab | three | three-raw | three-glsl3 for every submission, as for check");
    cmd->add_option("--precision", args->precision, "browser | as-written for every submission, as for check");
    cmd->add_option("--zero-init", args->zero_init, "browser | as-written for every submission, as for check");
    cmd->add_option("--cross-check", args->cross_check,
                    "browser: each submission also in headless Chromium's WebGL 2, as for check (one browser launch "
                    "per submission); summary.csv gains cross_check, the cases flagged implementation-dependent")
        ->check(CLI::IsMember({"browser"}));
    cmd->add_option("--config", args->config,
                    "a course file (TOML): the task's total points, weights per case (glob patterns on case names), "
                    "which count, how n/a cases score; summary.csv gains points,max_points (docs/grading-at-scale.md)");
    cmd->add_option("--shard", args->shard,
                    "K/N: grade only shard K of N (1 <= K <= N): the submissions whose index in DIR's sorted listing "
                    "is K-1 modulo N; merge the shards' OUTDIRs with --merge");
    cmd->add_option("--merge", args->merge,
                    "SHARD-OUT...: merge the OUTDIRs of every shard of one class into --out, as one run would have "
                    "written them (no DIR or --task)")
        ->expected(1, -1);
    add_common_options(cmd, args->common, false);
    return {cmd, [args] { return run_grade(*args); }};
}

}  // namespace glint
