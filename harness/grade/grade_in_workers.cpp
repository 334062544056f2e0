#include "grade/grade_in_workers.hpp"

#include <chrono>
#include <fstream>

#include "check/check_batch.hpp"

namespace glint {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

std::vector<GradeResult> grade_in_workers(const std::vector<Submission>& subs, const GradeOptions& o,
                                          const std::function<void(const GradeProgress&)>& progress,
                                          const std::atomic<bool>* stop) {
    const auto t0 = Clock::now();
    std::vector<std::optional<GradeResult>> results(subs.size());
    std::vector<BatchEntry> entries;
    std::vector<size_t> sub_of;
    size_t done = 0;
    const auto report = [&] {
        if (progress) progress({done, subs.size(), {}, std::chrono::duration<double>(Clock::now() - t0).count()});
    };
    for (size_t i = 0; i < subs.size(); ++i) {
        if ((results[i] = start_submission(subs[i], o))) {
            ++done;
            continue;
        }
        std::vector<std::string> args = check_arguments(subs[i], o);
        args.erase(args.begin());  // "check"
        entries.push_back({std::move(args), fs::absolute(subs[i].dir)});
        sub_of.push_back(i);
    }
    report();
    WorkerPoolOptions pool;
    pool.workers = std::max(1, o.jobs);
    run_check_batch(
        entries, pool,
        [&](size_t k, BatchEntryResult r) {
            const Submission& s = subs[sub_of[k]];
            const fs::path out = o.out_dir / s.name;
            std::ofstream(out / "output.txt", std::ios::binary) << r.output;
            CheckExit exit;
            exit.code = exit_status(r.exit_code);
            GradeResult g = classify_check(s, exit, read_check_report(out / "check.json"), r.output);
            g.wall_s = r.wall_s;
            results[sub_of[k]] = std::move(g);
            ++done;
            report();
        },
        stop);
    std::vector<GradeResult> out;
    for (auto& r : results)
        if (r) out.push_back(std::move(*r));
    return out;
}

}  // namespace glint
