#include "check/check_batch.hpp"

#include <algorithm>
#include <memory>
#include <optional>
#include <sstream>

#include <fmt/format.h>
#include <unistd.h>

#include "check/check_job.hpp"
#include "util/error.hpp"

namespace glint {
namespace {

namespace fs = std::filesystem;

// A check reads its files relative to its submission's folder, so the names in
// its messages are the student's own (as when `glint grade` ran it there).
class WorkingDirectory {
public:
    explicit WorkingDirectory(const fs::path& dir) {
        if (dir.empty()) return;
        old_ = fs::current_path();
        fs::current_path(dir);
    }
    ~WorkingDirectory() {
        std::error_code ec;
        if (!old_.empty()) fs::current_path(old_, ec);
    }
    WorkingDirectory(const WorkingDirectory&) = delete;
    WorkingDirectory& operator=(const WorkingDirectory&) = delete;

private:
    fs::path old_;
};

// Parses and prepares one entry; nullptr with `result` filled when it ends here.
std::unique_ptr<CheckJob> prepare(const BatchEntry& e, BatchEntryResult& result) {
    CheckArgs args;
    try {
        args = parse_check_arguments(e.args);
    } catch (const CheckUsageError& err) {
        result.exit_code = ExitCode::usage;
        result.output = fmt::format("glint check: {}\n", err.what());
        return nullptr;
    }
    try {
        WorkingDirectory here(e.cwd);
        return std::make_unique<CheckJob>(args);
    } catch (const InputError& err) {
        result.exit_code = ExitCode::usage;
        result.output = fmt::format("glint: {}\n", err.what());
    } catch (const std::exception& err) {
        result.exit_code = ExitCode::internal;
        result.output = fmt::format("glint: internal error: {}\n", err.what());
    }
    return nullptr;
}

}  // namespace

void run_check_batch(const std::vector<BatchEntry>& entries, const WorkerPoolOptions& pool,
                     const std::function<void(size_t, BatchEntryResult)>& done, const std::atomic<bool>* stop) {
    std::vector<std::unique_ptr<CheckJob>> checks(entries.size());
    std::vector<SuiteJob> suites;
    std::vector<size_t> entry_of;  // suite index -> entry index
    for (size_t i = 0; i < entries.size(); ++i) {
        BatchEntryResult early;
        checks[i] = prepare(entries[i], early);
        if (!checks[i]) {
            done(i, std::move(early));
            continue;
        }
        suites.push_back(checks[i]->suite());
        entry_of.push_back(i);
    }
    run_suites_in_workers(
        suites, pool,
        [&](size_t k, SuiteResult r) {
            const size_t i = entry_of[k];
            BatchEntryResult result;
            result.wall_s = r.report.wall_ms / 1000.0;
            if (!r.input_error.empty()) {
                result.exit_code = ExitCode::usage;
                result.output = fmt::format("glint: {}\n", r.input_error);
            } else {
                std::ostringstream out;
                try {
                    WorkingDirectory here(entries[i].cwd);
                    result.exit_code = checks[i]->finish(std::move(r.report), out, out, false);
                } catch (const InputError& err) {
                    out << "glint: " << err.what() << "\n";
                    result.exit_code = ExitCode::usage;
                } catch (const std::exception& err) {
                    out << "glint: internal error: " << err.what() << "\n";
                    result.exit_code = ExitCode::internal;
                }
                result.output = out.str();
            }
            checks[i].reset();  // its cases and scratch files are no longer needed
            done(i, std::move(result));
        },
        stop);
}

}  // namespace glint
