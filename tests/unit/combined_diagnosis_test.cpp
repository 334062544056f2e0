// diagnose/diagnosis.hpp's combined_diagnosis(): one diagnosis for a check
// from each case's evidence, written by hand (no image, no GL). It pins the
// rules: three quarters of the failing cases, decisive cases only when there
// are any, silence with the candidates when two mistakes tie, the fit's
// consistency from case to case, a structural mistake before the fit (and
// without the fit's figures).
#include <optional>
#include <vector>

#include <gtest/gtest.h>

#include "diagnose/diagnosis.hpp"

namespace glint {
namespace {

constexpr double kDecisive = double(kExplainMinFailingPixels);

CaseEvidence failing_case(std::vector<MistakeMatch> explaining = {}, double closest_failing = 500.0) {
    CaseEvidence c;
    c.failed = true;
    c.closest_variant_failing_pixels = closest_failing;
    c.closest_variant_rmse = 20.0;
    c.explaining = std::move(explaining);
    return c;
}

MistakeMatch match(const char* name, double rmse = 1.0) { return {name, std::string("described: ") + name, rmse, 0.0, "", {}}; }

// A fit that explains its case, with kd fitted at `kd_ratio` of the case's.
ParameterFit kd_fit(double kd_ratio) {
    ParameterFit f;
    f.parameters = {{Parameter::ka, 0.1, 0.1, true}, {Parameter::kd, 0.7 * kd_ratio, 0.7, true}};
    f.rmse = 0.5;
    f.explains = true;
    if (std::abs(kd_ratio - 1.0) > 0.05) f.deviations = {deviation_of(Parameter::kd, kd_ratio)};
    return f;
}

// NOLINTNEXTLINE(bugprone-easily-swappable-parameters): every call reads (name, explained, of failing), as the rule says it
std::vector<CaseEvidence> cases_explained_by(const char* name, size_t explained, size_t failing) {
    std::vector<CaseEvidence> cases;
    cases.reserve(failing);
    for (size_t i = 0; i < failing; ++i) cases.push_back(failing_case(i < explained ? std::vector{match(name)} : std::vector<MistakeMatch>{}));
    return cases;
}

TEST(CombinedDiagnosis, NamesAMistakeExplainingThreeQuartersOfTheFailingCases) {
    const auto d = combined_diagnosis(cases_explained_by("light-reversed", 3, 4));
    ASSERT_TRUE(d);
    EXPECT_EQ(d->name, "light-reversed");
    EXPECT_EQ(d->description, "described: light-reversed");
    EXPECT_FALSE(combined_diagnosis(cases_explained_by("light-reversed", 2, 4)));
    // Five failing cases need four: (3 * 5 + 3) / 4 rounds down to 4.
    EXPECT_TRUE(combined_diagnosis(cases_explained_by("light-reversed", 4, 5)));
    EXPECT_FALSE(combined_diagnosis(cases_explained_by("light-reversed", 3, 5)));
}

TEST(CombinedDiagnosis, PassingCasesAreNoEvidence) {
    std::vector<CaseEvidence> cases = cases_explained_by("light-reversed", 1, 1);
    for (int i = 0; i < 5; ++i) cases.push_back(CaseEvidence{});  // passed
    ASSERT_TRUE(combined_diagnosis(cases));
    EXPECT_FALSE(combined_diagnosis(std::vector<CaseEvidence>(3)));
}

TEST(CombinedDiagnosis, CountsOnlyDecisiveCasesWhenThereAreAny) {
    // One decisive case explained by A; three cases failing by a handful of
    // pixels, explained by B: those are no evidence while a decisive case exists.
    std::vector<CaseEvidence> cases{failing_case({match("a")}, kDecisive)};
    for (int i = 0; i < 3; ++i) cases.push_back(failing_case({match("b")}, kDecisive - 1));
    const auto d = combined_diagnosis(cases);
    ASSERT_TRUE(d);
    EXPECT_EQ(d->name, "a");
    EXPECT_TRUE(d->also_possible.empty());
    // Without a decisive case, every failing case counts: B explains three of four.
    cases[0].closest_variant_failing_pixels = kDecisive - 1;
    const auto without = combined_diagnosis(cases);
    ASSERT_TRUE(without);
    EXPECT_EQ(without->name, "b");
}

TEST(CombinedDiagnosis, TwoMistakesExplainingAsWellLeaveOnlyCandidates) {
    const auto two = [](double a_rmse, double b_rmse) {
        std::vector<CaseEvidence> cases;
        cases.reserve(2);
        for (int i = 0; i < 2; ++i) cases.push_back(failing_case({match("a", a_rmse), match("b", b_rmse)}));
        return combined_diagnosis(cases);
    };
    // A's total RMSE at half of B's or less: A is clearly the best.
    const auto clear = two(1.0, 2.0);
    ASSERT_TRUE(clear);
    EXPECT_EQ(clear->name, "a");
    EXPECT_EQ(clear->also_possible, std::vector<std::string>{"b"});
    const auto tie = two(1.01, 2.0);
    ASSERT_TRUE(tie);
    EXPECT_EQ(tie->name, "");
    EXPECT_EQ(tie->also_possible, (std::vector<std::string>{"a", "b"}));
}

TEST(CombinedDiagnosis, MoreCasesExplainedBeatsACloserMatch) {
    std::vector<CaseEvidence> cases;
    cases.reserve(4);
    for (int i = 0; i < 4; ++i) cases.push_back(failing_case(i < 3 ? std::vector{match("a", 0.1), match("b", 2.0)} : std::vector{match("b", 2.0)}));
    const auto d = combined_diagnosis(cases);
    ASSERT_TRUE(d);
    EXPECT_EQ(d->name, "b");
    EXPECT_EQ(d->also_possible, std::vector<std::string>{"a"});
}

std::vector<CaseEvidence> fitted_cases(const std::vector<double>& kd_ratios) {
    std::vector<CaseEvidence> cases;
    for (double r : kd_ratios) {
        cases.push_back(failing_case());
        cases.back().fit = kd_fit(r);
    }
    return cases;
}

TEST(CombinedDiagnosis, TheFitNamesAConsistentDeviation) {
    const auto d = combined_diagnosis(fitted_cases({0.5, 0.5, 0.5, 1.5}));  // three of four within 15 % of the median
    ASSERT_TRUE(d);
    EXPECT_EQ(d->name, "diffuse-scaled");
    EXPECT_EQ(d->description, "the diffuse term has the wrong strength: it comes out at about 0.50 times what kd gives");
    EXPECT_EQ(d->fit_text, d->description);
    ASSERT_EQ(d->fit_ratios.count(Parameter::kd), 1u);
    EXPECT_DOUBLE_EQ(d->fit_ratios.at(Parameter::kd), 0.5);
    EXPECT_DOUBLE_EQ(d->fit_ratios.at(Parameter::ka), 1.0);
}

TEST(CombinedDiagnosis, TheFitIsSilentWhenTheDeviationDiffersFromCaseToCase) {
    EXPECT_FALSE(combined_diagnosis(fitted_cases({0.5, 0.5, 1.5, 1.5})));  // median 1.0: none agrees
    EXPECT_FALSE(combined_diagnosis(fitted_cases({0.4, 0.5, 0.6, 1.5})));  // two of four within 15 % of the median 0.55
}

TEST(CombinedDiagnosis, TheFitMustExplainThreeQuartersOfTheFailingCases) {
    std::vector<CaseEvidence> cases = fitted_cases({0.5, 0.5, 0.5, 0.5});
    cases[0].fit->explains = false;
    EXPECT_TRUE(combined_diagnosis(cases));
    cases[1].fit->explains = false;
    EXPECT_FALSE(combined_diagnosis(cases));
}

TEST(CombinedDiagnosis, SeveralDeviationsJoinInTheirNamesOrder) {
    std::vector<CaseEvidence> cases = fitted_cases({0.5, 0.5, 0.5});
    for (auto& c : cases) {
        c.fit->parameters.push_back({Parameter::shininess, 64.0, 32.0, true});
        c.fit->deviations = {Deviation::shininess_off, Deviation::diffuse_scaled};
        c.fit->parameters[0].fitted = 0.0;
        c.fit->deviations.push_back(Deviation::ambient_missing);
    }
    const auto d = combined_diagnosis(cases);
    ASSERT_TRUE(d);
    EXPECT_EQ(d->name, "ambient-missing+diffuse-scaled+shininess-off");
}

TEST(CombinedDiagnosis, AStructuralMistakeBeatsTheFit) {
    std::vector<CaseEvidence> cases = fitted_cases({0.5, 0.5, 0.5, 0.5});
    for (auto& c : cases) c.explaining = {match("kd-omitted", 0.7)};
    const auto d = combined_diagnosis(cases);
    ASSERT_TRUE(d);
    EXPECT_EQ(d->name, "kd-omitted");
    EXPECT_DOUBLE_EQ(d->rmse, 0.7);
    // The fit's figures are symptoms of the structural mistake, not a second
    // cause: neither JSON's diagnosis.fit nor the text carries them (issue 19).
    EXPECT_TRUE(d->fit_ratios.empty());
    EXPECT_EQ(d->fit_text, "");
}

// A case a mistake predicts too little of (judge.hpp's unpredicting: fp32
// rounding decides its image) is no evidence for or against that mistake, and
// only that mistake: three quarters of the rest, and two cases at least.
TEST(CombinedDiagnosis, CasesAMistakeCannotPredictAreLeftOutForItAlone) {
    std::vector<CaseEvidence> cases = cases_explained_by("normal-derivatives", 3, 6);
    EXPECT_FALSE(combined_diagnosis(cases));  // 3 of 6
    for (size_t i = 3; i < 6; ++i) cases[i].unpredicting = {"normal-derivatives"};
    const auto d = combined_diagnosis(cases);  // 3 of the 3 it predicts
    ASSERT_TRUE(d);
    EXPECT_EQ(d->name, "normal-derivatives");
    // Left out for another mistake, they still count against this one.
    for (size_t i = 3; i < 6; ++i) cases[i].unpredicting = {"something-else"};
    EXPECT_FALSE(combined_diagnosis(cases));
}

TEST(CombinedDiagnosis, AMistakeThatPredictsOneCaseOnlyIsNotNamed) {
    std::vector<CaseEvidence> cases = cases_explained_by("normal-derivatives", 1, 4);
    for (size_t i = 1; i < 4; ++i) cases[i].unpredicting = {"normal-derivatives"};
    EXPECT_FALSE(combined_diagnosis(cases));
    // Predicting none of them, it explains nothing.
    cases[0].explaining.clear();
    cases[0].unpredicting = {"normal-derivatives"};
    EXPECT_FALSE(combined_diagnosis(cases));
    // Two predicted and explained, two left out: named.
    std::vector<CaseEvidence> two = cases_explained_by("normal-derivatives", 2, 4);
    for (size_t i = 2; i < 4; ++i) two[i].unpredicting = {"normal-derivatives"};
    EXPECT_TRUE(combined_diagnosis(two));
}

}  // namespace
}  // namespace glint
