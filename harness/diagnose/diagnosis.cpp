#include "diagnose/diagnosis.hpp"

#include <algorithm>
#include <map>
#include <set>

#include <fmt/format.h>

#include "diagnose/judge.hpp"

namespace glint {
namespace {

bool failed(const CaseEvidence& c) { return c.failed; }

// A case that fails by a handful of pixels beyond even the closest accepted
// formulation (a narrow highlight, a stiff case's edge) can be explained by no
// mistake (explains() wants more pixels than that), so it is no evidence for
// or against one. The diagnosis counts the decisive cases, when there are any.
bool decisive(const CaseEvidence& c) {
    return failed(c) && c.closest_variant_failing_pixels >= double(kExplainMinFailingPixels);
}

// Which cases a diagnosis rests on: the decisive ones, or every failing one when none is.
struct Evidence {
    bool decisive_only = false;
    bool operator()(const CaseEvidence& c) const { return decisive_only ? decisive(c) : failed(c); }
};

// A mistake must explain at least three quarters of the failing cases: a
// stiff case can fail to be explained for reasons of its own (GLSL leaves
// pow(0, 0) undefined, and a driver's answer differs from the model's there).
size_t needed(size_t failing) { return std::max<size_t>(1, (3 * failing + 3) / 4); }

double median(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    const size_t n = v.size();
    return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

std::optional<Diagnosis> structural(const std::vector<CaseEvidence>& cases, const Evidence& counts, size_t failing) {
    struct Tally {
        size_t cases = 0;
        double worst_rmse = 0.0, closest = 0.0;
        double total_rmse = 0.0;
        std::string description, advice;
        std::vector<RepairEdit> undone_by;
    };
    std::map<std::string, Tally> tally;
    for (const auto& c : cases) {
        if (!counts(c)) continue;
        for (const auto& m : c.explaining) {
            Tally& t = tally[m.name];
            ++t.cases;
            t.description = m.description;
            t.advice = m.advice;
            t.undone_by = m.undone_by;
            t.total_rmse += m.rmse;
            if (m.rmse >= t.worst_rmse) {
                t.worst_rmse = m.rmse;
                t.closest = c.closest_variant_rmse;
            }
        }
    }
    std::vector<std::pair<std::string, Tally>> all;
    for (auto& [name, t] : tally)
        if (t.cases >= needed(failing)) all.emplace_back(name, t);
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
    const Tally& best = all[0].second;
    Diagnosis d;
    d.name = all[0].first;
    d.description = best.description;
    d.advice = best.advice;
    d.undone_by = best.undone_by;
    d.rmse = best.worst_rmse;
    d.closest_variant_rmse = best.closest;
    for (size_t i = 1; i < all.size(); ++i) d.also_possible.push_back(all[i].first);
    return d;
}

// The parameters' fitted/case ratios, median over the cases the fit explains;
// and whether the deviations agree from case to case.
struct FitSummary {
    std::map<Parameter, double> ratios;
    std::vector<Deviation> deviations;  // in the enum's order, which is the names' order
    size_t explained = 0;
    double worst_rmse = 0.0, closest = 0.0;
    bool consistent = true;
};

FitSummary summarise_fits(const std::vector<CaseEvidence>& cases, const Evidence& counts) {
    FitSummary s;
    std::map<Parameter, std::vector<double>> ratios;
    std::map<Deviation, size_t> deviation_cases;
    for (const auto& c : cases) {
        if (!counts(c) || !c.fit || !c.fit->explains) continue;
        ++s.explained;
        for (const auto& p : c.fit->parameters)
            if (p.determined && p.expected != 0.0) ratios[p.parameter].push_back(p.ratio());
        for (const auto& d : c.fit->deviations) ++deviation_cases[d];
        if (c.fit->rmse >= s.worst_rmse) {
            s.worst_rmse = c.fit->rmse;
            s.closest = c.closest_variant_rmse;
        }
    }
    for (auto& [parameter, v] : ratios) {
        const double m = median(v);
        s.ratios[parameter] = m;
        // The same wrong number from case to case: three quarters of the cases within 15 % of the median
        // (a case whose highlight or diffuse term clips on screen may fit less well), or near zero together.
        const size_t agreeing = size_t(std::count_if(v.begin(), v.end(), [&](double r) {
            return std::abs(r - m) <= 0.15 * std::max(std::abs(m), 0.1);
        }));
        if (agreeing < needed(v.size()) && deviation_cases.count(deviation_of(parameter, m))) s.consistent = false;
    }
    // A deviation must show in most of the cases where its parameter could be told apart.
    for (const auto& [deviation, n] : deviation_cases)
        if (n * 2 > s.explained) s.deviations.push_back(deviation);
    return s;
}

std::string fit_description(const FitSummary& s) {
    std::vector<std::string> parts;
    const auto ratio = [&](Parameter p) { return s.ratios.count(p) ? s.ratios.at(p) : 0.0; };
    for (const Deviation d : s.deviations) {
        switch (d) {
            case Deviation::ambient_missing: parts.push_back("the ambient term is missing (ka fitted at 0x the case's)"); break;
            case Deviation::diffuse_missing: parts.push_back("the diffuse term is missing"); break;
            case Deviation::specular_missing: parts.push_back("the specular term is missing"); break;
            case Deviation::ambient_scaled: parts.push_back(fmt::format("ka is {:.2f}x the case's", ratio(Parameter::ka))); break;
            case Deviation::diffuse_scaled: parts.push_back(fmt::format("kd is {:.2f}x the case's", ratio(Parameter::kd))); break;
            case Deviation::specular_scaled: parts.push_back(fmt::format("ks is {:.2f}x the case's", ratio(Parameter::ks))); break;
            case Deviation::shininess_off:
                parts.push_back(fmt::format("the exponent is {:.2f}x the case's shininess", ratio(Parameter::shininess)));
                break;
            case Deviation::specular_tinted: parts.push_back("the specular colour is tinted (not the light colour)"); break;
        }
    }
    std::string out = "the material parameters are off: ";
    for (size_t i = 0; i < parts.size(); ++i) out += (i ? "; " : "") + parts[i];
    return out;
}

}  // namespace

std::optional<Diagnosis> combined_diagnosis(const std::vector<CaseEvidence>& cases) {
    const Evidence counts{std::any_of(cases.begin(), cases.end(), decisive)};
    const size_t failing = size_t(std::count_if(cases.begin(), cases.end(), counts));
    if (failing == 0) return std::nullopt;
    const FitSummary fits = summarise_fits(cases, counts);
    std::optional<Diagnosis> d = structural(cases, counts, failing);
    // A structural mistake from the catalogue is more specific than a fit with
    // free parameters: it wins when it explains the cases.
    const bool fit_diagnoses = fits.explained >= needed(failing) && fits.consistent && !fits.deviations.empty();
    if (!d && fit_diagnoses) {
        d = Diagnosis{};
        for (const Deviation dev : fits.deviations) {
            if (!d->name.empty()) d->name += '+';
            d->name += deviation_name(dev);
        }
        d->description = fit_description(fits);
        for (const Deviation dev : fits.deviations) {
            const MistakeWords w = words_of(dev);
            if (!d->advice.empty()) d->advice += "; ";
            d->advice += w.change;
            d->undone_by.insert(d->undone_by.end(), w.undone_by.begin(), w.undone_by.end());
        }
        d->rmse = fits.worst_rmse;
        d->closest_variant_rmse = fits.closest;
        // The fit's numbers belong to the fit's diagnosis only: beside a structural
        // mistake they are symptoms of it (a reversed light "fits" as kd near 0),
        // and JSON's `diagnosis.fit` would read as a second cause.
        d->fit_ratios = fits.ratios;
        d->fit_text = d->description;
    }
    return d;
}

}  // namespace glint
