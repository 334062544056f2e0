// Every mistake glint can name has words a student can act on (issue 19): a
// description of what is wrong in their code, the change to make, and the
// repair edits that undo it. The catalogue's names and the fit's deviations
// are kebab-case identifiers for machines; the words must not be.
#include <map>
#include <regex>
#include <set>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "diagnose/diagnosis.hpp"
#include "diagnose/material_parameter.hpp"
#include "reference/formulation.hpp"
#include "shader/repair_edit.hpp"

namespace glint {
namespace {

const std::vector<Task> kTasks{Task::lambert, Task::gouraud, Task::phong, Task::blinn_phong, Task::flat};
const std::vector<Deviation> kDeviations{
    Deviation::ambient_added,    Deviation::ambient_missing,  Deviation::ambient_scaled,       Deviation::diffuse_missing,
    Deviation::diffuse_scaled,   Deviation::kd_ks_swapped,    Deviation::shininess_hard_coded, Deviation::shininess_off,
    Deviation::specular_missing, Deviation::specular_scaled,  Deviation::specular_tinted};

// An identifier such as "normal-not-renormalised": lowercase words joined by
// two hyphens or more. (English compounds such as "view-space" have one.)
bool has_kebab_identifier(const std::string& words) {
    static const std::regex kebab("[a-z]+-[a-z]+-[a-z]+");
    return std::regex_search(words, kebab);
}

// Every identifier a diagnosis or repair may print: none belongs in the words.
std::set<std::string> identifiers() {
    std::set<std::string> out;
    for (Task t : kTasks)
        for (const auto& f : mistake_catalogue(t)) out.insert(f.name);
    for (Deviation d : kDeviations) out.insert(std::string(deviation_name(d)));
    return out;
}

void expect_student_words(const std::string& what, const std::string& description, const std::string& advice) {
    SCOPED_TRACE(what);
    EXPECT_FALSE(description.empty());
    EXPECT_FALSE(advice.empty());
    EXPECT_NE(description, advice);
    EXPECT_FALSE(has_kebab_identifier(description)) << description;
    EXPECT_FALSE(has_kebab_identifier(advice)) << advice;
    for (const auto& id : identifiers()) {
        if (id.find('-') == std::string::npos) continue;
        EXPECT_EQ(description.find(id), std::string::npos) << id << " in: " << description;
        EXPECT_EQ(advice.find(id), std::string::npos) << id << " in: " << advice;
    }
}

TEST(CatalogueWords, EveryMistakeOfEveryTaskHasWordsAndAnEditThatUndoesIt) {
    for (Task t : kTasks) {
        const auto catalogue = mistake_catalogue(t);
        ASSERT_FALSE(catalogue.empty());
        std::map<std::string, const Formulation*> first;
        for (const auto& f : catalogue) {
            expect_student_words(std::string(task_info(t).name) + " " + f.name, f.description, f.advice);
            EXPECT_FALSE(f.undone_by.empty()) << f.name;
            for (RepairEdit e : f.undone_by) EXPECT_NE(repair_edit_name(e), "?") << f.name;
            // One name written two ways (max or clamp, reflect or the handout) is one mistake: one set of words.
            auto [it, inserted] = first.emplace(f.name, &f);
            if (!inserted) {
                EXPECT_EQ(it->second->description, f.description) << f.name;
                EXPECT_EQ(it->second->advice, f.advice) << f.name;
                EXPECT_EQ(it->second->undone_by, f.undone_by) << f.name;
            }
        }
    }
}

TEST(CatalogueWords, TheDetectorRejectsIdentifiers) {
    // The negative half: the check above would catch a name left as the words.
    EXPECT_TRUE(has_kebab_identifier("the normal-not-renormalised mistake"));
    EXPECT_FALSE(has_kebab_identifier("the view-space position"));
}

TEST(CatalogueWords, EveryFitDeviationHasWordsAndAnEditThatUndoesIt) {
    for (Deviation d : kDeviations) {
        const MistakeWords w = words_of(d);
        expect_student_words(std::string(deviation_name(d)), std::string(w.what), std::string(w.change));
        EXPECT_FALSE(w.undone_by.empty()) << deviation_name(d);
        EXPECT_EQ(parse_deviation(deviation_name(d)), d);
    }
}

TEST(CatalogueWords, EveryRepairEditHasAName) {
    for (int i = 0; i <= int(RepairEdit::move_between_stages); ++i) {
        const auto e = RepairEdit(i);
        EXPECT_NE(repair_edit_name(e), "?") << i;
        EXPECT_EQ(parse_repair_edit(repair_edit_name(e)), e);
    }
}

CaseEvidence failing(std::vector<MistakeMatch> explaining = {}) {
    CaseEvidence c;
    c.failed = true;
    c.closest_variant_failing_pixels = 500;
    c.closest_variant_rmse = 20;
    c.explaining = std::move(explaining);
    return c;
}

TEST(CatalogueWords, TwoMistakesThatDrawTheSameImageAreSaidTogetherWithOr) {
    const MistakeMatch a{"normal-object-space", "the normal is left in object space", 1.0, 0, "transform it", {RepairEdit::inverse_transpose_normal}};
    const MistakeMatch b{"normal-model-matrix", "the normal is transformed by M", 1.01, 0, "use the inverse transpose", {RepairEdit::inverse_transpose_normal, RepairEdit::change_space}};
    const auto d = combined_diagnosis({failing({a, b}), failing({a, b})});
    ASSERT_TRUE(d);
    EXPECT_EQ(d->name, "");  // still no one name
    EXPECT_EQ(d->description, "the normal is left in object space, or the normal is transformed by M");
    EXPECT_EQ(d->advice, "transform it, or use the inverse transpose");
    EXPECT_EQ(d->undone_by, (std::vector<RepairEdit>{RepairEdit::inverse_transpose_normal, RepairEdit::change_space}));
}

// A fit explaining its case with the exponent fitted at `fitted`, the case's being `shininess`.
CaseEvidence exponent_case(double fitted, double shininess) {
    CaseEvidence c = failing();
    ParameterFit f;
    f.parameters = {{Parameter::ka, 0.1, 0.1, true}, {Parameter::kd, 0.7, 0.7, true}, {Parameter::ks, 0.5, 0.5, true},
                    {Parameter::shininess, fitted, shininess, true}};
    f.explains = true;
    f.deviations = {Deviation::shininess_off};
    c.fit = f;
    return c;
}

TEST(CatalogueWords, TheSameExponentWhateverTheCaseIsAHardCodedShininess) {
    const auto d = combined_diagnosis({exponent_case(16, 32), exponent_case(16.4, 64), exponent_case(15.8, 8)});
    ASSERT_TRUE(d);
    EXPECT_EQ(d->name, "shininess-hard-coded");
    EXPECT_NE(d->description.find("about 16"), std::string::npos) << d->description;
    EXPECT_EQ(d->undone_by.front(), RepairEdit::literal_to_uniform);
    // The same ratio in every case is an exponent off, not a number written in.
    const auto ratio = combined_diagnosis({exponent_case(16, 32), exponent_case(32, 64), exponent_case(4, 8)});
    ASSERT_TRUE(ratio);
    EXPECT_EQ(ratio->name, "shininess-off");
    EXPECT_EQ(ratio->description.find("x the case"), std::string::npos) << ratio->description;
    // One shininess in every case cannot tell the two apart: an exponent off.
    const auto same = combined_diagnosis({exponent_case(16, 32), exponent_case(16, 32)});
    ASSERT_TRUE(same);
    EXPECT_EQ(same->name, "shininess-off");
    // Exponents that neither agree nor keep one ratio: no diagnosis.
    EXPECT_FALSE(combined_diagnosis({exponent_case(16, 32), exponent_case(60, 64), exponent_case(2, 8)}));
}

TEST(CatalogueWords, AlphaBelowOneOnMostOfTheObjectIsNamedUnlessAMistakeExplainsTheImage) {
    std::vector<CaseEvidence> cases{failing(), failing()};
    for (auto& c : cases) c.alpha_not_one_fraction = 0.9;
    const auto d = combined_diagnosis(cases);
    ASSERT_TRUE(d);
    EXPECT_EQ(d->name, "alpha-not-one");
    EXPECT_EQ(d->undone_by, std::vector<RepairEdit>{RepairEdit::alpha_one});
    // A few pixels with alpha != 1 (an edge, a NaN) are not the cause.
    for (auto& c : cases) c.alpha_not_one_fraction = 0.2;
    EXPECT_FALSE(combined_diagnosis(cases));
    // A catalogue mistake explaining the image comes first.
    const MistakeMatch m{"light-reversed", "the light vector points the wrong way", 1.0, 0, "reverse it", {RepairEdit::reverse_difference}};
    std::vector<CaseEvidence> explained{failing({m}), failing({m})};
    for (auto& c : explained) c.alpha_not_one_fraction = 0.9;
    const auto s = combined_diagnosis(explained);
    ASSERT_TRUE(s);
    EXPECT_EQ(s->name, "light-reversed");
}

TEST(CatalogueWords, TheFitSaysSentencesNotRatios) {
    CaseEvidence c = failing();
    ParameterFit f;
    f.parameters = {{Parameter::ka, 0.05, 0.1, true}, {Parameter::kd, 0.7, 0.7, true}};
    f.explains = true;
    f.deviations = {Deviation::ambient_scaled};
    c.fit = f;
    const auto d = combined_diagnosis({c, c});
    ASSERT_TRUE(d);
    EXPECT_EQ(d->name, "ambient-scaled");
    EXPECT_EQ(d->description, "the ambient term has the wrong strength: it comes out at about 0.50 times what ka gives");
    EXPECT_EQ(d->description.find("x the case"), std::string::npos);
}

}  // namespace
}  // namespace glint

namespace glint {
namespace {

// A case whose fit finds kd at the case's ks and ks at its kd (as parameter_fit does for a swap).
CaseEvidence swapped_case(double kd, double ks, bool swap_found = true) {
    CaseEvidence c = failing();
    ParameterFit f;
    f.parameters = {{Parameter::ka, 0.1, 0.1, true}, {Parameter::kd, ks, kd, true}, {Parameter::ks, kd, ks, true},
                    {Parameter::shininess, 32, 32, true}};
    f.explains = true;
    f.deviations = swap_found ? std::vector{Deviation::kd_ks_swapped}
                              : std::vector{Deviation::diffuse_scaled, Deviation::specular_scaled};
    c.fit = f;
    return c;
}

TEST(CatalogueWords, KdAndKsSwappedInMostCasesIsNamedThoughTheirRatiosVary) {
    const auto d = combined_diagnosis({swapped_case(0.7, 0.6), swapped_case(0.5, 0.8), swapped_case(0.9, 0.6)});
    ASSERT_TRUE(d);
    EXPECT_EQ(d->name, "kd-ks-swapped");
    EXPECT_EQ(d->undone_by, std::vector<RepairEdit>{RepairEdit::swap_uniform});
    // Scaled terms whose ratios vary from case to case are no one wrong number: silence.
    EXPECT_FALSE(combined_diagnosis({swapped_case(0.7, 0.6, false), swapped_case(0.5, 0.8, false), swapped_case(0.9, 0.6, false)}));
}

}  // namespace
}  // namespace glint
