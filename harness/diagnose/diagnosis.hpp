#pragma once
// One diagnosis for a whole check: the known mistake that explains the
// failing cases, when one clearly does. Silence when none or several do.
#include <optional>
#include <string>
#include <vector>

#include "run/case_outcome.hpp"

namespace glint {

struct Diagnosis {
    std::string name;
    std::string description;
    double rmse = 0.0;                  // worst case's RMSE against the mistake, LSB
    double closest_variant_rmse = 0.0;  // that case's RMSE against the closest accepted variant
    std::vector<std::string> also_possible;  // other mistakes that explain every failing case as well
};

std::optional<Diagnosis> combined_diagnosis(const std::vector<CaseOutcome>& cases);

}  // namespace glint
