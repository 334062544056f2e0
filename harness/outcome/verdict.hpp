#pragma once
// A case's verdict. timed_out and crashed come from the supervisor when the
// isolated child running a student's shader hangs or dies; they fail the case
// like `failed`.
#include <optional>
#include <string_view>

namespace glint {

enum class Verdict { passed, failed, not_applicable, error, timed_out, crashed, not_run };
bool is_failure(Verdict v);
std::string_view verdict_name(Verdict v);
std::optional<Verdict> parse_verdict(std::string_view name);

}  // namespace glint
