#include "report/student_answer.hpp"

#include <algorithm>

#include <fmt/format.h>

#include "diagnose/sanitizer_verdict.hpp"
#include "report/fix_text.hpp"

namespace glint {
namespace {

constexpr size_t kNamedCases = 3;  // "seen in" names this many cases, then counts the rest

bool shows(const CaseOutcome& c, const Diagnosis& d) {
    if (c.verdict != Verdict::failed) return false;
    for (const auto& m : c.explaining)
        if (m.name == d.name) return true;
    // A fit diagnosis (no catalogue mistake of that name): the cases the fit explains.
    // (only a fit diagnosis carries the fit's ratios).
    return !d.fit_ratios.empty() && c.fit && c.fit->explains;
}

std::string verdict_line(const RunReport& r) {
    if (r.cases.empty()) return fmt::format("verdict: {}", run_verdict_word(r));  // rejected, or nothing to check
    std::string counts = fmt::format("{} passed", r.count(Verdict::passed));
    size_t failing = 0;
    for (const auto& c : r.cases) failing += is_failure(c.verdict);
    if (failing) counts += fmt::format(", {} failed", failing);
    if (const size_t na = r.count(Verdict::not_applicable)) counts += fmt::format(", {} not applicable", na);
    return fmt::format("verdict: {} ({})", run_verdict_word(r), counts);
}

// The sanitizer's verdict text when every compared failure is the sanitizer's
// (its reason is a finding of that case's), else "".
std::string sanitizer_cause(const RunReport& r) {
    std::string first;
    for (const auto& c : r.cases) {
        if (c.verdict != Verdict::failed) continue;
        const bool by_sanitizer = std::any_of(c.sanitizer.begin(), c.sanitizer.end(), [&](const SanitizerFinding& f) {
            return f.decided > 0 && sanitizer_verdict_text(f) == c.reason;
        });
        if (!by_sanitizer) return "";
        if (first.empty()) first = c.reason;
    }
    if (first.empty()) return "";
    return "an undefined operation in the shader decides what is drawn, in the first failing case: " + first;
}

}  // namespace

std::string mistake_words(const RunReport& r, const std::string& name) {
    if (r.diagnosis && r.diagnosis->name == name && !r.diagnosis->description.empty()) return r.diagnosis->description;
    for (const auto& c : r.cases)
        for (const auto& m : c.explaining)
            if (m.name == name && !m.description.empty()) return m.description;
    std::string words = name;
    std::replace(words.begin(), words.end(), '-', ' ');
    std::replace(words.begin(), words.end(), '+', ',');
    return words;
}

std::string case_figure(const CaseOutcome& c) {
    if (!c.reason.empty()) return c.reason;
    if (c.verdict != Verdict::failed) return "";
    const auto& m = c.metrics;
    if (m.nan_inf) return fmt::format("{} px NaN or Inf", m.nan_inf);
    return fmt::format("{} px off ({:.1f}%), up to {:.0f} LSB", m.failing, 100.0 * m.failing_fraction, m.max_error);
}

std::string case_answer(const CaseOutcome& c) {
    const std::string figure = case_figure(c);
    return std::string(verdict_name(c.verdict)) + (figure.empty() ? "" : ": " + figure);
}

std::vector<std::string> StudentAnswer::lines() const {
    std::vector<std::string> out{verdict};
    if (!diagnosis.empty()) out.push_back(diagnosis);
    if (!change.empty()) out.push_back(change);
    // A verified repair ("fix: ..."), right after the change to make.
    if (!fix.empty()) out.push_back(fix);
    if (!seen_in.empty()) out.push_back(seen_in);
    return out;
}

StudentAnswer student_answer(const RunReport& r) {
    StudentAnswer a;
    a.verdict = verdict_line(r);
    if (!r.ran_cases()) return a;
    a.fix = fix_text(r);
    const size_t compared_failures = r.count(Verdict::failed);
    if (!r.diagnosis) {
        // Cases failed only by the sanitizer (their images match the reference,
        // but an undefined operation of the shader's own decides pixels) have a
        // cause already: the operation and its line, in the case's reason.
        const std::string undefined = sanitizer_cause(r);
        if (!undefined.empty()) a.diagnosis = "diagnosis: " + undefined;
        else if (compared_failures)
            a.diagnosis = "diagnosis: none; no known mistake explains the failing images clearly";
        return a;
    }
    const Diagnosis& d = *r.diagnosis;
    if (d.name.empty()) {
        // Mistakes that give the same image are one answer, said as one sentence
        // with "or": naming either alone could be the wrong one.
        std::string either;
        for (size_t i = 0; i < d.also_possible.size(); ++i)
            either += (i ? ", or " : "") + mistake_words(r, d.also_possible[i]);
        a.diagnosis = "diagnosis: " + either + " (these give the same image; glint cannot tell which)";
        if (!d.advice.empty()) a.change = "change: " + d.advice;
        return a;
    }
    a.diagnosis = "diagnosis: " + mistake_words(r, d.name);
    if (!d.advice.empty()) a.change = "change: " + d.advice;
    std::vector<std::string> names;
    for (const auto& c : r.cases)
        if (shows(c, d)) names.push_back(c.name);
    if (!names.empty()) {
        std::string listed;
        for (size_t i = 0; i < std::min(names.size(), kNamedCases); ++i) listed += (i ? ", " : "") + names[i];
        if (names.size() > kNamedCases) listed += fmt::format(" and {} more", names.size() - kNamedCases);
        a.seen_in = fmt::format("seen in: {} of the {} failing cases: {}", names.size(), compared_failures, listed);
    }
    return a;
}

}  // namespace glint
