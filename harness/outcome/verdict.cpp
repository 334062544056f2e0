#include "outcome/verdict.hpp"

namespace glint {

std::string_view verdict_name(Verdict v) {
    switch (v) {
        case Verdict::passed: return "pass";
        case Verdict::failed: return "FAIL";
        case Verdict::not_applicable: return "n/a";
        case Verdict::error: return "error";
        case Verdict::timed_out: return "TIMEOUT";
        case Verdict::crashed: return "CRASH";
        case Verdict::not_run: return "not run";
    }
    return "?";
}

bool is_failure(Verdict v) { return v != Verdict::passed && v != Verdict::not_applicable; }

std::optional<Verdict> parse_verdict(std::string_view name) {
    for (Verdict v : {Verdict::passed, Verdict::failed, Verdict::not_applicable, Verdict::error, Verdict::timed_out,
                      Verdict::crashed, Verdict::not_run})
        if (verdict_name(v) == name) return v;
    return std::nullopt;
}

}  // namespace glint
