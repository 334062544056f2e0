#pragma once
// The executor: one case through both paths (GL render and CPU reference),
// then the comparison.
#include <filesystem>
#include <functional>

#include "case/case_file.hpp"
#include "case/case_scene.hpp"
#include "gl/gl_renderer.hpp"
#include "outcome/case_outcome.hpp"
#include "outcome/repair_result.hpp"
#include "run/shader_under_test.hpp"

namespace glint {

struct GroupRun;

struct RunOptions {
    std::filesystem::path mesh_dir;         // where OBJ meshes are found
    std::filesystem::path references_dir;   // when set, also check the reference against its stored image
    // Each case's images (shown, reference, error map, coverage) stay in its
    // outcome, for on_case_judged and, with send_shown_images, the parent.
    bool keep_images = false;
    // Called in the process that judged the case, as it finishes: in an isolated
    // run the only place its images exist (the check writes its PNGs here). May
    // be called from several judging threads at once.
    std::function<void(const CaseOutcome&)> on_case_judged;
    bool send_shown_images = false;         // isolated: the shown image crosses the pipe (the cross-check reads it)
    bool diagnose = true;                   // evaluate the mistake catalogue on failing cases
    bool estimate_spread = false;           // the fp32 spread at every pixel, even where the plain tolerance suffices
    int repeat = 1;                         // renders per case; the reported GL time is their median
    int progress_fd = -1;                   // isolated child: JSON lines about each shader and case, as they finish
    int judge_threads = 1;                  // cases judged at once, beside the GL thread rendering the next
    int reference_threads = 1;              // threads one case's reference may use (util/parallel.hpp)
    // After a group's cases are judged and reported, in the process that
    // judged them (isolated: the child, under the same limits), when a case
    // FAILED and every other one passed, failed or does not apply: the repair
    // search (harness/repair/, set by check/), which renders edited pairs
    // against the judged cases' memoised references. Null: no search.
    std::function<std::optional<RepairResult>(const GroupRun&)> after_failing_group;
};

CaseOutcome run_case(const ShaderUnderTest& shader, const CaseFile& c, GlRenderer& renderer, const RunOptions& options,
                     JudgeMemo* memo = nullptr);

// run_case in its two halves, so that cases can be judged on other threads
// while the GL thread renders the next one. The render half does everything
// that needs the GL context; the judge half (thread-safe) the rest.
struct RenderedCase {
    CaseOutcome outcome;          // final already when there is no scene (not applicable, or an error)
    std::optional<Scene> scene;
    GlRenderer::Output rendered;
    // The sanitizer's renders and what they were made with (empty sites: it did not run).
    const InstrumentedPair* instrumented = nullptr;
    SanitizerRenders sanitizer;
};
RenderedCase render_case(const ShaderUnderTest& shader, const CaseFile& c, GlRenderer& renderer, const RunOptions& options);
// The sanitizer's renders for a case rendered before `shader` had its
// sanitized program (attach_sanitizer): what render_case adds when it has one.
// Nothing when there is no scene, no sanitized program, or they are there already.
void add_sanitizer_renders(const ShaderUnderTest& shader, RenderedCase& rc, GlRenderer& renderer);
// memo: keep what the reference computed (and reuse what it holds) for judging
// other images of the same case later (judge.hpp, JudgeMemo).
CaseOutcome judge_case(RenderedCase&& rendered, const CaseFile& c, const RunOptions& options,
                       JudgeMemo* memo = nullptr);

// The case once more with the pair as written, for a shader that asks for
// mediump or lowp (llvmpipe runs them at 16 bits, as phones do): judged against
// the same tolerance without a diagnosis. A note beside the verdict, never the
// verdict, so it runs after the verdict's run (isolated: in a child of its own,
// so its time never counts against the verdict's). nullopt where the case does not apply.
std::optional<SixteenBitRun> run_case_at_16_bits(const ShaderUnderTest& shader, const CaseFile& c, GlRenderer& renderer,
                                                 const RunOptions& options);

// The scene the case runs for this shader: a headlight shader's light moved to
// the case's camera (for the GL upload and the reference alike).
Scene build_scene_for(const ShaderUnderTest& shader, const CaseFile& c, const std::filesystem::path& mesh_dir);

}  // namespace glint
