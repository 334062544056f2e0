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
        size_t unpredicted = 0;  // failing cases the mistake predicts too little of to be held to
        double worst_rmse = 0.0, closest = 0.0;
        double total_rmse = 0.0;
        std::string description, advice;
        std::vector<RepairEdit> undone_by;
    };
    std::map<std::string, Tally> tally;
    for (const auto& c : cases) {
        if (!counts(c)) continue;
        for (const auto& name : c.unpredicting) ++tally[name].unpredicted;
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
    // A case a mistake cannot predict (fp32 rounding decides its image) is no
    // evidence for or against it: the mistake needs three quarters of the rest,
    // and, having left cases out, two cases at least.
    for (auto& [name, t] : tally) {
        const size_t judged = failing - std::min(failing, t.unpredicted);
        const bool enough = t.unpredicted == 0 || t.cases >= 2;
        if (judged > 0 && t.cases >= needed(judged) && enough) all.emplace_back(name, t);
    }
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
        for (const auto& [name, t] : all) {
            ambiguous.also_possible.push_back(name);
            ambiguous.description += (ambiguous.description.empty() ? "" : ", or ") + t.description;
            ambiguous.advice += (ambiguous.advice.empty() ? "" : ", or ") + t.advice;
            for (const RepairEdit e : t.undone_by)
                if (std::find(ambiguous.undone_by.begin(), ambiguous.undone_by.end(), e) == ambiguous.undone_by.end())
                    ambiguous.undone_by.push_back(e);
        }
        return ambiguous;  // name stays empty: no diagnosis, only the candidates, said together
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
    double shininess = 0.0;  // shininess_hard_coded: the exponent every case fits (median)
    double ambient = 0.0;    // ambient_added: the fitted ambient coefficient (median)
};

// Within 15 % of the median (of 0.1 at least, for a median near 0): the same number from case to case.
constexpr double kAgreeing = 0.15;
constexpr double kAgreeingFloor = 0.1;
bool agrees(double x, double m) { return std::abs(x - m) <= kAgreeing * std::max(std::abs(m), kAgreeingFloor); }

// The cases' shininess varies when the largest is half as large again as the smallest.
constexpr double kShininessVaries = 1.5;

// A hard-coded exponent: the cases' shininess varies (by half or more) but the
// fitted exponent is one absolute number in three quarters of them.
std::optional<double> hard_coded_exponent(const std::vector<double>& fitted, const std::vector<double>& expected) {
    if (fitted.size() < 2) return std::nullopt;
    const auto [lo, hi] = std::minmax_element(expected.begin(), expected.end());
    if (*hi < kShininessVaries * *lo) return std::nullopt;
    const double m = median(fitted);
    const size_t agreeing = size_t(std::count_if(fitted.begin(), fitted.end(), [&](double f) { return agrees(f, m); }));
    if (agreeing < needed(fitted.size())) return std::nullopt;
    return m;
}

FitSummary summarise_fits(const std::vector<CaseEvidence>& cases, const Evidence& counts) {
    FitSummary s;
    std::map<Parameter, std::vector<double>> ratios;
    std::map<Deviation, size_t> deviation_cases;
    std::vector<double> exponents, shininess, ambients;
    for (const auto& c : cases) {
        if (!counts(c) || !c.fit || !c.fit->explains) continue;
        ++s.explained;
        for (const auto& p : c.fit->parameters) {
            if (p.determined && p.expected != 0.0) ratios[p.parameter].push_back(p.ratio());
            if (p.determined && p.parameter == Parameter::shininess) {
                exponents.push_back(p.fitted);
                shininess.push_back(p.expected);
            }
            if (p.determined && p.parameter == Parameter::ka && p.expected == 0.0) ambients.push_back(p.fitted);
        }
        for (const auto& d : c.fit->deviations) ++deviation_cases[d];
        if (c.fit->rmse >= s.worst_rmse) {
            s.worst_rmse = c.fit->rmse;
            s.closest = c.closest_variant_rmse;
        }
    }
    // An exponent off by another ratio in each case, but one number throughout: hard-coded.
    const std::optional<double> hard_coded =
        deviation_cases.count(Deviation::shininess_off) ? hard_coded_exponent(exponents, shininess) : std::nullopt;
    if (hard_coded) {
        s.shininess = *hard_coded;
        deviation_cases[Deviation::shininess_hard_coded] = deviation_cases[Deviation::shininess_off];
        deviation_cases.erase(Deviation::shininess_off);
    }
    if (!ambients.empty()) s.ambient = median(ambients);
    // kd and ks swapped in most cases: their ratios are ks/kd and kd/ks, which vary with the case by design.
    const auto swapped_in = deviation_cases.find(Deviation::kd_ks_swapped);
    const bool swapped = swapped_in != deviation_cases.end() && swapped_in->second * 2 > s.explained;
    for (auto& [parameter, v] : ratios) {
        const double m = median(v);
        s.ratios[parameter] = m;
        if (parameter == Parameter::shininess && hard_coded) continue;  // its ratios vary by design
        if ((parameter == Parameter::kd || parameter == Parameter::ks) && swapped) continue;
        // The same wrong number from case to case: three quarters of the cases within 15 % of the median
        // (a case whose highlight or diffuse term clips on screen may fit less well), or near zero together.
        const size_t agreeing = size_t(std::count_if(v.begin(), v.end(), [&](double r) { return agrees(r, m); }));
        if (agreeing < needed(v.size()) && deviation_cases.count(deviation_of(parameter, m))) s.consistent = false;
    }
    // A deviation must show in most of the cases where its parameter could be told apart.
    for (const auto& [deviation, n] : deviation_cases)
        if (n * 2 > s.explained) s.deviations.push_back(deviation);
    return s;
}

// The fit's outcome in words for a student: each deviation's sentence, with
// the fitted numbers where they help ("it is about 0.50 times kd").
std::string fit_description(const FitSummary& s) {
    std::vector<std::string> parts;
    const auto ratio = [&](Parameter p) { return s.ratios.count(p) ? s.ratios.at(p) : 0.0; };
    const auto scaled = [&](Deviation d, Parameter p, const char* term) {
        return fmt::format("{}: it comes out at about {:.2f} times {}", words_of(d).what, ratio(p), term);
    };
    for (const Deviation d : s.deviations) {
        switch (d) {
            case Deviation::ambient_added:
                parts.push_back(fmt::format("{} (about {:.2f} times the object colour)", words_of(d).what, s.ambient));
                break;
            case Deviation::ambient_scaled: parts.push_back(scaled(d, Parameter::ka, "what ka gives")); break;
            case Deviation::diffuse_scaled: parts.push_back(scaled(d, Parameter::kd, "what kd gives")); break;
            case Deviation::specular_scaled: parts.push_back(scaled(d, Parameter::ks, "what ks gives")); break;
            case Deviation::shininess_off:
                parts.push_back(fmt::format("{} (it acts like {:.2f} times the shininess)", words_of(d).what,
                                            ratio(Parameter::shininess)));
                break;
            case Deviation::shininess_hard_coded:
                parts.push_back(fmt::format("{} (the exponent is about {:.3g} in every case)", words_of(d).what, s.shininess));
                break;
            default: parts.push_back(std::string(words_of(d).what)); break;
        }
    }
    std::string out;
    for (size_t i = 0; i < parts.size(); ++i) out += (i ? "; and " : "") + parts[i];
    return out;
}

// Alpha != 1 on most of the object in three quarters of the failing cases:
// the canvas darkens what the shader computed, whatever else it computed.
bool alpha_not_one(const std::vector<CaseEvidence>& cases, const Evidence& counts, size_t failing) {
    const size_t with_alpha = size_t(std::count_if(cases.begin(), cases.end(), [&](const CaseEvidence& c) {
        return counts(c) && c.alpha_not_one_fraction > 0.5;
    }));
    return with_alpha >= needed(failing);
}

}  // namespace

std::optional<Diagnosis> combined_diagnosis(const std::vector<CaseEvidence>& cases) {
    const Evidence counts{std::any_of(cases.begin(), cases.end(), decisive)};
    const size_t failing = size_t(std::count_if(cases.begin(), cases.end(), counts));
    if (failing == 0) return std::nullopt;
    const FitSummary fits = summarise_fits(cases, counts);
    std::optional<Diagnosis> d = structural(cases, counts, failing);
    // A mistake from the catalogue explains the image as it is; failing that,
    // an alpha below 1 is a known cause before any fit of darker terms.
    if (!d && alpha_not_one(cases, counts, failing)) {
        d = Diagnosis{};
        d->name = "alpha-not-one";
        d->description = "the output's alpha is not 1, and ShaderLabWeb's canvas multiplies the colour by it, darkening it";
        d->advice = "write 1.0 as the output's alpha: fragColor = vec4(colour, 1.0)";
        d->undone_by = {RepairEdit::alpha_one};
        return d;
    }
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
