#pragma once
// One diagnosis for a whole check: the known mistake that explains the
// failing cases, when one clearly does — a structural one from the catalogue,
// or, failing that, material parameters the fit finds consistently off.
// Silence when none or several do.
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "diagnose/judge.hpp"
#include "diagnose/material_parameter.hpp"
#include "diagnose/parameter_fit.hpp"

namespace glint {

struct Diagnosis {
    std::string name;            // kebab-case, `diagnosis.mistake`; not for students
    std::string description;     // what is wrong, a sentence for the student
    std::string advice;          // what to change in the code
    std::vector<RepairEdit> undone_by;  // the repair search tries these first
    double rmse = 0.0;                  // worst case's RMSE against the mistake (or the fit), LSB
    double closest_variant_rmse = 0.0;  // that case's RMSE against the closest accepted variant
    std::vector<std::string> also_possible;  // other mistakes that explain every failing case as well
    // Fitted / case value per parameter, median over the failing cases the fit
    // explains (empty when the fit explains none).
    std::map<Parameter, double> fit_ratios;
    std::string fit_text;
};

// What the diagnosis reads of one case's judgement.
struct CaseEvidence {
    // Failed its comparison, with the CPU reference reproducing its stored
    // image (a drifting reference is evidence of nothing).
    bool failed = false;
    double closest_variant_failing_pixels = 0.0;  // pixels the closest accepted formulation fails
    double closest_variant_rmse = 0.0;            // LSB
    std::vector<MistakeMatch> explaining;         // mistakes that explain the image (judge.hpp)
    std::optional<ParameterFit> fit;
    // Of the covered pixels, the fraction whose raw output has alpha != 1
    // (ShaderLabWeb's canvas multiplies the colour by it three times).
    double alpha_not_one_fraction = 0.0;
    std::vector<std::string> unpredicting;        // mistakes this case is no evidence for or against (judge.hpp)
};

std::optional<Diagnosis> combined_diagnosis(const std::vector<CaseEvidence>& cases);

}  // namespace glint
