#pragma once
// Many `glint check`s in one glint process: each is prepared here (its files
// read, its cases built), then the GL work of all of them runs in long-lived
// isolated workers (isolate/worker_pool.hpp), and each check's report is
// written exactly as `glint check` writes it. What a check prints goes to its
// result's output instead of the terminal. `glint batch` and `glint grade` use it.
#include <atomic>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "isolate/worker_pool.hpp"
#include "outcome/exit_code.hpp"

namespace glint {

struct BatchEntry {
    std::vector<std::string> args;  // check's arguments, as after `glint check`
    std::filesystem::path cwd;      // where relative file names in args are read (empty: here)
};

struct BatchEntryResult {
    ExitCode exit_code = ExitCode::pass;  // check's exit code
    std::string output;   // what the check would have printed (stdout and stderr)
    double wall_s = 0.0;  // the GL work's wall time in the workers
};

// `done(entry, result)` is called in this process as each entry finishes; an
// entry with bad arguments or input finishes before any GL work starts.
void run_check_batch(const std::vector<BatchEntry>& entries, const WorkerPoolOptions& pool,
                     const std::function<void(size_t entry, BatchEntryResult result)>& done,
                     const std::atomic<bool>* stop = nullptr);

}  // namespace glint
