#include "diagnose/diagnosis.hpp"

#include <algorithm>
#include <map>

namespace glint {

std::optional<Diagnosis> combined_diagnosis(const std::vector<CaseOutcome>& cases) {
    struct Tally {
        size_t cases = 0;
        double worst_rmse = 0.0, closest = 0.0;
        double total_rmse = 0.0;
        std::string description;
    };
    std::map<std::string, Tally> tally;
    size_t failing = 0;
    for (const auto& c : cases) {
        if (c.verdict != Verdict::failed || c.reference_drift.value_or(0) > 0) continue;
        ++failing;
        for (const auto& m : c.explaining) {
            Tally& t = tally[m.name];
            ++t.cases;
            t.description = m.description;
            t.total_rmse += m.rmse;
            if (m.rmse >= t.worst_rmse) {
                t.worst_rmse = m.rmse;
                t.closest = c.closest_variant_rmse;
            }
        }
    }
    if (failing == 0) return std::nullopt;
    // A mistake must explain at least three quarters of the failing cases: a
    // stiff case can fail to be explained for reasons of its own (GLSL leaves
    // pow(0, 0) undefined, and a driver's answer differs from the model's there).
    const size_t needed = std::max<size_t>(1, (3 * failing + 3) / 4);
    std::vector<std::pair<std::string, Tally>> all;
    for (auto& [name, t] : tally)
        if (t.cases >= needed) all.emplace_back(name, t);
    if (all.empty()) return std::nullopt;
    // The most cases explained first, then the closest match.
    std::sort(all.begin(), all.end(), [](const auto& a, const auto& b) {
        if (a.second.cases != b.second.cases) return a.second.cases > b.second.cases;
        return a.second.total_rmse < b.second.total_rmse;
    });
    // Several mistakes explaining everything equally well (e.g. object-space normal and
    // M-transformed normal under a pure rotation): name one only if it is clearly the best.
    if (all.size() > 1 && all[0].second.cases == all[1].second.cases &&
        all[0].second.total_rmse > 0.5 * all[1].second.total_rmse) {
        Diagnosis ambiguous;
        for (const auto& [name, t] : all) ambiguous.also_possible.push_back(name);
        return ambiguous;  // name stays empty: no diagnosis, only the candidates
    }
    Diagnosis d{all[0].first, all[0].second.description, all[0].second.worst_rmse, all[0].second.closest, {}};
    for (size_t i = 1; i < all.size(); ++i) d.also_possible.push_back(all[i].first);
    return d;
}

}  // namespace glint
