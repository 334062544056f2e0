// glint batch LIST --out DIR: many checks in one glint process, their GL work in
// long-lived isolated workers. LIST is JSON, [{"name": "...", "args": [...]}]
// with check's arguments; for each entry DIR/NAME.json (the check's --json
// report, unless its arguments name another file), DIR/NAME.out (what it
// printed) and DIR/NAME.exit (its exit code). The test suite runs a task's
// corpus this way: one process, one test per shader reading these files.
#include <fstream>
#include <algorithm>
#include <iostream>
#include <map>
#include <memory>
#include <sstream>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "check/batch_entries.hpp"
#include "check/check_batch.hpp"
#include "cli/verbs.hpp"
#include "util/atomic_file.hpp"
#include "util/error.hpp"

namespace glint {

namespace {

namespace fs = std::filesystem;

struct BatchArgs {
    std::string list, out;
    int jobs = 1;
};

struct Named {
    std::string name;
    BatchEntry entry;
};

std::vector<Named> read_list(const std::string& file) {
    std::ifstream in(file, std::ios::binary);
    if (!in) throw InputError(fmt::format("{}: cannot read the batch list", file));
    std::ostringstream text;
    text << in.rdbuf();
    const auto j = nlohmann::json::parse(text.str(), nullptr, false);
    if (j.is_discarded() || !j.is_array())
        throw InputError(fmt::format("{}: not a JSON array of {{\"name\": ..., \"args\": [...]}}", file));
    std::vector<Named> out;
    for (const auto& e : j) {
        if (!e.is_object() || !e.contains("name") || !e["name"].is_string() || !e.contains("args") || !e["args"].is_array())
            throw InputError(fmt::format("{}: entry {} needs \"name\" (a string) and \"args\" (an array)", file, out.size()));
        Named n;
        n.name = e["name"].get<std::string>();
        const fs::path p(n.name);
        if (n.name.empty() || p.is_absolute() || n.name.find("..") != std::string::npos)
            throw InputError(fmt::format("{}: entry name '{}' must be a relative path without ..", file, n.name));
        for (const auto& a : e["args"]) {
            if (!a.is_string()) throw InputError(fmt::format("{}: {}: every argument must be a string", file, n.name));
            n.entry.args.push_back(a.get<std::string>());
        }
        out.push_back(std::move(n));
    }
    return out;
}

// Whatever the file system says about OUT/NAME (a part that is a file, no
// room): the list's input or the output location, never an internal error.
template <class F>
void for_entry(const std::string& list, const std::string& name, F&& f) {
    try {
        f();
    } catch (const fs::filesystem_error& e) {
        throw OutputError(fmt::format("{}: entry '{}': {}", list, name, e.code().message()));
    }
}

ExitCode run_batch(const BatchArgs& a) {
    auto entries = read_list(a.list);
    const fs::path out = fs::absolute(a.out);
    std::vector<std::string> names;
    for (const auto& n : entries) names.push_back(n.name);
    check_batch_names(names, a.list, out);
    for (auto& n : entries) {
        const fs::path base = out / fs::path(n.name).lexically_normal();
        for_entry(a.list, n.name, [&] {
            fs::create_directories(base.parent_path());
            // Nothing stale: a test reading these files must see this run's results or none.
            for (const char* ext : {".json", ".out", ".exit"}) fs::remove(base.string() + ext);
        });
        if (!names_json_file(n.entry.args)) n.entry.args.insert(n.entry.args.end(), {"--json", base.string() + ".json"});
    }
    std::vector<BatchEntry> plain;
    for (const auto& n : entries) plain.push_back(n.entry);
    std::map<int, size_t> tally;
    WorkerPoolOptions pool;
    pool.workers = a.jobs;
    run_check_batch(plain, pool, [&](size_t i, BatchEntryResult r) {
        const std::string base = (out / fs::path(entries[i].name).lexically_normal()).string();
        write_file_atomically(base + ".out", r.output);
        write_file_atomically(base + ".exit", fmt::format("{}\n", exit_status(r.exit_code)));
        ++tally[exit_status(r.exit_code)];
    });
    std::string counts;
    for (const auto& [code, n] : tally) counts += fmt::format("{}{} exited {}", counts.empty() ? "" : ", ", n, code);
    std::cout << fmt::format("{} checks: {}; results in {}/\n", entries.size(), counts.empty() ? "none" : counts,
                             out.string());
    return ExitCode::pass;
}

}  // namespace

Verb add_batch_verb(CLI::App& app) {
    auto args = std::make_shared<BatchArgs>();
    auto* cmd = app.add_subcommand(
        "batch",
        "Run many checks in one process (their GL work in long-lived isolated workers; a crash or timeout costs only "
        "its own check). LIST: JSON [{\"name\": N, \"args\": [check's arguments]}]; writes OUT/N.json, OUT/N.out "
        "(what check printed) and OUT/N.exit (its exit code). Exit 0 once every check has a result");
    cmd->add_option("LIST", args->list, "the JSON list of checks")->required();
    cmd->add_option("--out", args->out, "directory for the results")->required();
    cmd->add_option("--jobs,-j", args->jobs, "workers running at once (default 1)")->check(CLI::Range(1, 256));
    return {cmd, [args] { return run_batch(*args); }};
}

}  // namespace glint
