// glint stability [CASE...]: every case with its task's reference shader, as a
// table sorted by conditioning: ill-conditioned and undefined pixels, the
// widest estimated fp32 spread, and how far the reference shader itself lands
// from the fp64 reference.
#include <algorithm>
#include <iostream>
#include <map>
#include <memory>

#include <fmt/format.h>

#include "cli/verbs.hpp"
#include "compare/image_compare.hpp"
#include "outcome/outcome_json.hpp"
#include "util/atomic_file.hpp"

namespace glint {

namespace {

struct StabilityArgs {
    CommonOptions common;
    std::vector<std::string> files;
};

ExitCode run_stability(const StabilityArgs& a) {
    const DataPaths paths = resolve_paths(a.common.root, a.common.meshes);
    const auto cases = cases_from_args(paths, a.files);
    const std::vector<SuiteGroup> groups = reference_groups(paths, cases);
    CommonOptions common = a.common;
    common.estimate_spread = true;
    RunReport report = run_groups(groups, common, paths, false);
    report.command = "stability";

    std::vector<const CaseOutcome*> rows;
    for (const auto& c : report.cases) rows.push_back(&c);
    // Worst conditioned first: pixels without a verdict, then the widest spread.
    std::sort(rows.begin(), rows.end(), [](const CaseOutcome* x, const CaseOutcome* y) {
        const size_t nx = x->metrics.ill_conditioned + x->metrics.undefined, ny = y->metrics.ill_conditioned + y->metrics.undefined;
        if (nx != ny) return nx > ny;
        return x->metrics.max_spread > y->metrics.max_spread;
    });
    size_t width = 4;
    for (const auto* c : rows) width = std::max(width, c->name.size());
    std::cout << fmt::format("{:<{}}  {:>7}  {:>9}  {:>9}  {:>12}  {:>12}  {}\n", "case", width, "verdict", "ill-cond",
                             "undefined", "fp32 spread", "shader dev.", "undefined operations");
    for (const auto* c : rows) {
        const auto& m = c->metrics;
        std::cout << fmt::format("{:<{}}  {:>7}  {:>9}  {:>9}  {:>12.3g}  {:>12.3g}  {}\n", c->name, width,
                                 verdict_name(c->verdict), m.ill_conditioned, m.undefined, m.max_spread, m.max_error,
                                 undefined_ops_text(m.undefined_ops));
    }
    std::cout << "fp32 spread: widest estimated deviation of a correct fp32 evaluation from fp64 among judged pixels (LSB);\n"
                 "shader dev.: the reference shader's largest deviation from the fp64 reference on llvmpipe (LSB).\n";
    size_t failing = 0;
    for (const auto& c : report.cases) failing += is_failure(c.verdict);
    std::cout << fmt::format("{} passed, {} failed\n", report.count(Verdict::passed), failing);
    write_outputs(report, a.common, std::cout);
    return report.exit_code();
}

}  // namespace

Verb add_stability_verb(CLI::App& app) {
    auto args = std::make_shared<StabilityArgs>();
    auto* cmd = app.add_subcommand("stability", "Conditioning summary: every case with its reference shader, sorted by "
                                                "ill-conditioned and undefined pixels and fp32 spread");
    cmd->add_option("CASE", args->files, "case files or directories (default: every case)");
    add_common_options(cmd, args->common, true);
    return {cmd, [args] { return run_stability(*args); }};
}

}  // namespace glint
