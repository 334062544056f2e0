#include "report/fix_text.hpp"

#include <filesystem>

#include <fmt/format.h>

namespace glint {
namespace {

std::string changes_text(const RepairCandidate& c) {
    std::string out;
    for (const RepairChange& ch : c.changes) {
        if (!out.empty()) out += "; ";
        out += fmt::format("{}:{}: `{}` → `{}`", std::filesystem::path(ch.file).filename().string(), ch.line, ch.before,
                           ch.after);
    }
    return out;
}

}  // namespace

std::string fix_text(const RunReport& r) {
    if (!r.repair) return "";
    const std::string change = r.repair->fix ? (r.repair->fix->changes.size() > 1 ? "these changes" : "this change")
                                             : (r.repair->closer && r.repair->closer->changes.size() > 1 ? "these changes"
                                                                                                          : "this change");
    if (r.repair->fix)
        return fmt::format("fix: {} — with {} all {} cases pass", changes_text(*r.repair->fix), change,
                           r.repair->fix->cases_total);
    // A time cap (the safety net under --timeout) ended the search, not its
    // work budget: a fix may exist that it did not reach, and the load decided.
    const std::string capped = r.repair->capped ? fmt::format(" (the search stopped early: {})", r.repair->stopped) : "";
    if (r.repair->closer)
        return fmt::format("closer: {} — with {} {} of {} cases pass (not yet a fix){}", changes_text(*r.repair->closer),
                           change, r.repair->closer->cases_passing, r.repair->closer->cases_total, capped);
    if (r.repair->capped) return "fix: none found" + capped;
    return "";
}

}  // namespace glint
