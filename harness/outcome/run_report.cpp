#include "outcome/run_report.hpp"

#include <algorithm>

#include <fmt/format.h>

namespace glint {

size_t RunReport::count(Verdict v) const {
    return size_t(std::count_if(cases.begin(), cases.end(), [&](const auto& c) { return c.verdict == v; }));
}

bool RunReport::any_rejected() const {
    return std::any_of(shaders.begin(), shaders.end(), [](const auto& s) { return s.rejected; });
}

std::vector<const CaseOutcome*> RunReport::by_total_time() const {
    std::vector<const CaseOutcome*> rows;
    for (const auto& c : cases)
        if (c.verdict == Verdict::passed || c.verdict == Verdict::failed) rows.push_back(&c);
    std::stable_sort(rows.begin(), rows.end(),
                     [](const CaseOutcome* a, const CaseOutcome* b) { return a->times.total_ms() > b->times.total_ms(); });
    return rows;
}

bool RunReport::any_cannot_check() const {
    return std::any_of(shaders.begin(), shaders.end(), [](const auto& s) { return !s.cannot_check.empty(); });
}

std::optional<SixteenBitSummary> RunReport::sixteen_bit() const {
    if (std::none_of(shaders.begin(), shaders.end(), [](const auto& s) { return s.asks_reduced_precision; }))
        return std::nullopt;
    SixteenBitSummary out;
    for (const auto& s : shaders)
        if (!s.rejected_as_written.empty()) out.rejected = s.rejected_as_written;
    for (const auto& c : cases) {
        if (!c.at_16_bits) {
            out.missing += c.verdict == Verdict::passed || c.verdict == Verdict::failed;
            continue;
        }
        ++out.cases;
        if (!c.at_16_bits->passed) ++out.would_fail;
        if (out.worst_case.empty() || c.at_16_bits->max_error > out.worst_lsb) {
            out.worst_lsb = c.at_16_bits->max_error;
            out.worst_case = c.name;
        }
    }
    return out;
}

ExitCode RunReport::exit_code() const {
    if (any_rejected()) return ExitCode::rejected;
    if (any_cannot_check()) return ExitCode::cannot_check;
    for (const auto& c : cases)
        if (is_failure(c.verdict)) return ExitCode::fail;
    return ExitCode::pass;
}

std::string_view run_verdict_word(const RunReport& r) {
    switch (r.exit_code()) {
        case ExitCode::pass: return "PASS";
        case ExitCode::rejected: return "SHADER REJECTED";
        case ExitCode::cannot_check: return "CANNOT CHECK";
        default: return "FAIL";
    }
}

std::string cannot_check_text(const RunReport& r) {
    for (const auto& s : r.shaders)
        if (!s.cannot_check.empty()) return "cannot check: " + s.cannot_check;
    return "";
}

std::string sixteen_bit_text(const RunReport& r) {
    const auto s = r.sixteen_bit();
    if (!s) return "";
    const std::string head = "at 16 bits (mediump as phones run it): ";
    if (!s->rejected.empty()) return head + "the driver rejects the shaders as written: " + s->rejected;
    const std::string missing =
        s->missing ? fmt::format(" ({} more not run at 16 bits: that run's time ran out)", s->missing) : "";
    if (s->cases == 0) return head + "no case ran" + missing;
    if (s->would_fail == 0)
        return head + fmt::format("all {} cases would still pass (worst {:.2f} LSB in {})", s->cases, s->worst_lsb,
                                  s->worst_case) + missing;
    return head + fmt::format("{} of {} cases would fail, worst {:.0f} LSB in {}", s->would_fail, s->cases,
                              s->worst_lsb, s->worst_case) + missing;
}

}  // namespace glint
