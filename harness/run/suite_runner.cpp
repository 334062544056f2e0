#include "run/suite_runner.hpp"

#include <sys/resource.h>

#include <algorithm>
#include <deque>
#include <future>
#include <mutex>

#include <fmt/format.h>

#include "outcome/outcome_json.hpp"
#include "outcome/run_diagnosis.hpp"
#include "run/inert_samplers.hpp"
#include "run/shader_under_test.hpp"
#include "util/error.hpp"
#include "util/stopwatch.hpp"

namespace glint {

double process_cpu_now() {
    rusage u{};
    ::getrusage(RUSAGE_SELF, &u);
    return double(u.ru_utime.tv_sec + u.ru_stime.tv_sec) + 1e-6 * double(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

namespace {

// One renderer per context for the life of the process, like the context
// itself: its GL objects (framebuffer, uploaded meshes) belong to that context.
GlRenderer& renderer_for(GlApi api) {
    static GlRenderer* renderers[2] = {nullptr, nullptr};
    GlRenderer*& slot = renderers[api == GlApi::gles3 ? 0 : 1];
    if (!slot) slot = new GlRenderer();
    return *slot;
}

void emit(const RunOptions& o, const nlohmann::json& event) { send_progress(o.progress_fd, dump_json(event)); }

void run_group(const SuiteGroup& g, const RunOptions& options, RunReport& report) {
    const double cpu_at_start = process_cpu_now();
    auto shader = prepare_shader(g.shaders, g.binds, g.options);
    if (!shader->rejected()) bind_inert_samplers(*shader, g.cases, renderer_for(api_for(shader->validation.version)), options);
    report.gl = shader->gl;
    emit(options, {{"event", "gl"}, {"vendor", report.gl.vendor}, {"renderer", report.gl.renderer},
                   {"version", report.gl.version}, {"platform", report.gl.platform}});
    ShaderReport sr{g.shaders.vertex.name, g.shaders.fragment.name, shader->validation.version.str(),
                    shader->rejected(), shader->validation.diagnostics, shader->binding.warnings,
                    shader->glslang_ms, shader->driver_ms, "", false, "", {}, {}};
    sr.diagnostics.insert(sr.diagnostics.end(), shader->driver_diagnostics.begin(), shader->driver_diagnostics.end());
    sr.warnings.insert(sr.warnings.end(), shader->zero_init_warnings.begin(), shader->zero_init_warnings.end());
    if (!shader->rejected()) {
        sr.cannot_check = shader->binding.cannot_check_reason();
        sr.asks_reduced_precision = g.options.precision == PrecisionMode::browser && shader->asks_reduced_precision;
        sr.rejected_as_written = shader->rejected_as_written;
        sr.facts = shader->validation.facts;
        sr.light = light_uniforms(sr.facts, shader->binding, g.binds, g.options.convention);
    }
    const bool runs_cases = !shader->rejected() && sr.cannot_check.empty();
    emit(options, {{"event", "shader"}, {"shader", shader_to_json(sr)}});
    report.shaders.push_back(std::move(sr));
    if (!runs_cases) return;
    GlRenderer& renderer = renderer_for(api_for(shader->validation.version));
    // The GL thread renders case after case while up to judge_threads earlier
    // ones are judged (the CPU reference, comparison and diagnosis: most of a
    // case's time). Each judged case is reported as it finishes, so a report
    // line never waits on a later render that hangs; the report keeps case order.
    std::mutex emitting;
    // Each case's reference is kept when a repair search may follow (it
    // re-judges edited pairs against it; judge.hpp, JudgeMemo).
    std::vector<JudgeMemo> memos(options.after_failing_group ? g.cases.size() : 0);
    const size_t first_case = report.cases.size();
    const auto finish = [&](size_t index, RenderedCase rendered) {
        const CaseFile* c = g.cases[index];
        CaseOutcome outcome = judge_case(std::move(rendered), *c, options, memos.empty() ? nullptr : &memos[index]);
        if (options.on_case_judged) options.on_case_judged(outcome);
        const std::lock_guard lock(emitting);
        emit(options, {{"event", "case"}, {"case", case_to_json(outcome, options.send_shown_images)}});
        return outcome;
    };
    std::deque<std::future<CaseOutcome>> judging;
    const auto collect_oldest = [&] {
        report.cases.push_back(judging.front().get());
        judging.pop_front();
    };
    try {
        for (size_t index = 0; index < g.cases.size(); ++index) {
            const CaseFile* c = g.cases[index];
            {
                const std::lock_guard lock(emitting);
                emit(options, {{"event", "case_start"}, {"name", c->name}});
            }
            RenderedCase rendered = render_case(*shader, *c, renderer, options);
            {
                const std::lock_guard lock(emitting);
                emit(options, {{"event", "case_rendered"}, {"name", c->name}});
            }
            if (options.judge_threads <= 1) {
                report.cases.push_back(finish(index, std::move(rendered)));
                continue;
            }
            judging.push_back(std::async(std::launch::async, finish, index, std::move(rendered)));
            while (judging.size() >= size_t(options.judge_threads)) collect_oldest();
        }
        while (!judging.empty()) collect_oldest();
    } catch (...) {
        for (auto& f : judging)
            if (f.valid()) f.wait();  // no thread outlives what it reads
        throw;
    }
    // The verdicts are in: the parent keeps them whatever happens after this
    // line (a repair search that runs out of the child's time or memory costs
    // only the search; collect_group).
    emit(options, {{"event", "cases_done"}});
    if (!options.after_failing_group) return;
    const std::vector<CaseOutcome> outcomes(report.cases.begin() + long(first_case), report.cases.end());
    const auto judged = [](const CaseOutcome& o) {
        return o.verdict == Verdict::passed || o.verdict == Verdict::failed || o.verdict == Verdict::not_applicable;
    };
    const bool failed = std::any_of(outcomes.begin(), outcomes.end(), [](const auto& o) { return o.verdict == Verdict::failed; });
    if (!failed || !std::all_of(outcomes.begin(), outcomes.end(), judged) || outcomes.size() != g.cases.size()) return;
    const std::optional<Diagnosis> diagnosis = run_diagnosis(std::span(&report.shaders.back(), 1), outcomes);
    std::optional<RepairResult> repair =
        options.after_failing_group(GroupRun{g, *shader, outcomes, memos, renderer, options, diagnosis, cpu_at_start});
    if (!repair) return;
    emit(options, {{"event", "repair"}, {"repair", repair_to_json(*repair, true)}});
    report.repair = std::move(repair);
}

using SixteenBitResults = std::vector<std::pair<std::string, SixteenBitRun>>;

// The 16-bit pass of a group whose shader asks for mediump or lowp.
void run_sixteen_bit_pass(const SuiteGroup& g, const RunOptions& options, SixteenBitResults& out) {
    auto shader = prepare_shader(g.shaders, g.binds, g.options);
    if (shader->rejected() || !shader->as_written) return;
    GlRenderer& renderer = renderer_for(api_for(shader->validation.version));
    bind_inert_samplers(*shader, g.cases, renderer, options);
    if (!shader->binding.cannot_check_reason().empty()) return;
    for (const CaseFile* c : g.cases) {
        const auto r = run_case_at_16_bits(*shader, *c, renderer, options);
        if (!r) continue;
        emit(options, {{"event", "at_16_bits"}, {"name", c->name}, {"passed", r->passed},
                       {"max_error_lsb", r->max_error}, {"failing_pixels", r->failing}});
        out.emplace_back(c->name, *r);
    }
}

// Whether the group just run (the report's last shader pair) gets a 16-bit pass.
bool wants_sixteen_bit_pass(const RunReport& report) {
    if (report.shaders.empty()) return false;
    const ShaderReport& s = report.shaders.back();
    return s.asks_reduced_precision && !s.rejected && s.cannot_check.empty() && s.rejected_as_written.empty();
}

void merge_sixteen_bit(const SixteenBitResults& results, RunReport& report) {
    for (const auto& [name, r] : results)
        for (auto it = report.cases.rbegin(); it != report.cases.rend(); ++it)
            if (it->name == name) {
                if (it->verdict == Verdict::passed || it->verdict == Verdict::failed) it->at_16_bits = r;
                break;
            }
}

// Rebuilds a group's part of the report from the child's progress lines; a
// child that did not finish leaves its current case timed out or crashed and
// the cases after it not run.
void collect_group(const SuiteGroup& g, const ChildOutcome& child, RunReport& report) {
    std::string rendering, child_error, input_error, output_error;
    std::vector<std::string> judging;
    std::vector<CaseOutcome> done;
    bool cases_done = false;
    for (const auto& line : child.lines) {
        const auto j = nlohmann::json::parse(line, nullptr, false);
        if (j.is_discarded()) continue;
        const std::string event = j.value("event", "");
        if (event == "gl") report.gl = {j.value("vendor", ""), j.value("renderer", ""), j.value("version", ""), j.value("platform", "")};
        if (event == "shader") report.shaders.push_back(shader_from_json(j["shader"]));
        // A case is rendered (between case_start and case_rendered), then judged
        // on another thread until its case line; several may be judged at once.
        if (event == "case_start") rendering = j.value("name", "");
        if (event == "case_rendered") {
            judging.push_back(rendering);
            rendering.clear();
        }
        if (event == "case") {
            done.push_back(case_from_json(j["case"]));
            std::erase(judging, done.back().name);
        }
        if (event == "cases_done") cases_done = true;
        if (event == "repair") report.repair = repair_from_json(j["repair"]);
        if (event == "error") child_error = j.value("message", "");
        if (event == "input_error") input_error = j.value("message", "");
        if (event == "output_error") output_error = j.value("message", "");
    }
    if (!input_error.empty()) throw InputError(input_error);
    if (!output_error.empty()) throw OutputError(output_error);
    const bool exited = child.kind == ChildOutcome::Kind::exited && child.exit_code == 0;
    if (cases_done && !exited) {
        // Every case was judged before the child stopped: what stopped it was
        // the repair search, which never costs a verdict.
        for (const CaseFile* c : g.cases)
            for (CaseOutcome& o : done)
                if (o.name == c->name) {
                    report.cases.push_back(std::move(o));
                    break;
                }
        RepairResult stopped = report.repair.value_or(RepairResult{});
        if (!report.repair || stopped.stopped.empty())
            stopped.stopped = fmt::format("the search was stopped: {}", child.describe());
        stopped.capped = true;  // a limit, not the work budget, ended it
        report.repair = std::move(stopped);
        return;
    }
    const bool finished = exited;
    const Verdict interrupted = child.kind == ChildOutcome::Kind::timed_out ? Verdict::timed_out : Verdict::crashed;
    const std::string why = child.describe() + (child_error.empty() ? "" : ": " + child_error);
    // The case the child was on when it stopped: the one being rendered (a
    // shader that hangs or crashes the driver), else the oldest being judged.
    const std::string current = !rendering.empty() ? rendering : judging.empty() ? std::string() : judging.front();
    const bool rejected = !report.shaders.empty() &&
                          (report.shaders.back().rejected || !report.shaders.back().cannot_check.empty()) &&
                          current.empty() && done.empty();
    // A pair that runs out of time gets TIMEOUT on every case, those finished
    // before it included: how far it got depends on the machine and its load,
    // and the same submission must get the same score in every run
    // (docs/reliability.md, "Timeouts").
    const bool timed_out = child.kind == ChildOutcome::Kind::timed_out && !rejected;
    const std::string where = current.empty() ? std::string("before the first case (compiling the shaders)")
                                              : fmt::format("at {}", current);
    bool reached = false;
    for (const CaseFile* c : g.cases) {
        auto it = std::find_if(done.begin(), done.end(), [&](const auto& o) { return o.name == c->name; });
        if (timed_out) {
            // A fresh outcome: what a finished case measured is no evidence for the diagnosis now.
            CaseOutcome o;
            o.name = c->name;
            o.description = c->description;
            o.task = c->task;
            o.tolerance = c->tolerance;
            if (it != done.end())
                o.reason = fmt::format("{} {}; this case had finished ({}), but every case of a pair that times out "
                                       "is TIMEOUT, whatever finished first",
                                       why, where, verdict_name(it->verdict));
            else
                o.reason = c->name == current || current.empty()
                               ? fmt::format("{} {}", why, where)
                               : fmt::format("{} {}; every case of a pair that times out is TIMEOUT", why, where);
            o.verdict = Verdict::timed_out;
            report.cases.push_back(std::move(o));
            continue;
        }
        if (it != done.end()) {
            report.cases.push_back(std::move(*it));
            continue;
        }
        if (finished || rejected) continue;  // a rejected shader runs no case
        CaseOutcome o;
        o.name = c->name;
        o.description = c->description;
        o.task = c->task;
        o.tolerance = c->tolerance;
        if (!reached && (current.empty() || c->name == current)) {
            o.verdict = interrupted;
            o.reason = current.empty() ? why + " before the first case (compiling the shaders)" : why;
            reached = true;
        } else {
            o.verdict = Verdict::not_run;
            o.reason = reached || current.empty() ? "the check stopped at an earlier case"
                                                  : fmt::format("the check stopped at {}", current);
        }
        report.cases.push_back(std::move(o));
    }
}

// The as-written (16-bit mediump) run of a group, in its own child and time
// limit: the note never costs the verdict its time.
void add_sixteen_bit_note(const SuiteGroup& g, const RunOptions& options, const IsolationLimits& limits,
                          RunReport& report) {
    const ChildOutcome pass = run_isolated(
        [&](int fd) {
            RunOptions child_options = options;
            child_options.progress_fd = fd;
            child_options.keep_images = false;
            child_options.on_case_judged = nullptr;
            child_options.send_shown_images = false;
            SixteenBitResults ignored;
            try {
                run_sixteen_bit_pass(g, child_options, ignored);
            } catch (const std::exception&) {
            }
            return 0;
        },
        limits);
    SixteenBitResults results;
    for (const auto& line : pass.lines) {
        const auto j = nlohmann::json::parse(line, nullptr, false);
        if (j.is_discarded() || j.value("event", "") != "at_16_bits") continue;
        results.emplace_back(j.value("name", ""), SixteenBitRun{j.value("passed", false), j.value("max_error_lsb", 0.0),
                                                                j.value("failing_pixels", size_t(0))});
    }
    merge_sixteen_bit(results, report);
}

}  // namespace

RunReport run_suite(const std::vector<SuiteGroup>& groups, const RunOptions& options) {
    Stopwatch wall;
    RunReport report;
    for (const auto& g : groups) {
        run_group(g, options, report);
        if (!wants_sixteen_bit_pass(report)) continue;
        SixteenBitResults results;
        run_sixteen_bit_pass(g, options, results);
        merge_sixteen_bit(results, report);
    }
    report.diagnosis = run_diagnosis(report);
    report.wall_ms = wall.ms();
    return report;
}

RunReport run_suite_isolated(const std::vector<SuiteGroup>& groups, const RunOptions& options,
                             const IsolationLimits& limits) {
    SuiteResult result;
    run_suites_in_workers({SuiteJob{groups, options, limits}}, {}, [&](size_t, SuiteResult r) { result = std::move(r); });
    if (!result.input_error.empty()) throw InputError(result.input_error);
    return std::move(result.report);
}

void run_suites_in_workers(const std::vector<SuiteJob>& jobs, const WorkerPoolOptions& pool,
                           const std::function<void(size_t, SuiteResult)>& done, const std::atomic<bool>* stop) {
    // One worker job per group; each group's part of its report is kept apart
    // until the job's last group is in, so parallel workers cannot reorder it.
    struct Slot {
        size_t job, group;
    };
    std::vector<Slot> slots;
    for (size_t j = 0; j < jobs.size(); ++j)
        for (size_t g = 0; g < jobs[j].groups.size(); ++g) slots.push_back({j, g});
    std::vector<std::vector<RunReport>> parts(jobs.size());
    std::vector<std::string> input_errors(jobs.size());
    std::vector<size_t> left(jobs.size());
    std::vector<double> wall_s(jobs.size(), 0.0);
    for (size_t j = 0; j < jobs.size(); ++j) {
        parts[j].resize(jobs[j].groups.size());
        left[j] = jobs[j].groups.size();
    }
    const auto finish_job = [&](size_t j) {
        SuiteResult result;
        result.input_error = input_errors[j];
        if (result.input_error.empty()) {
            RunReport& report = result.report;
            for (RunReport& part : parts[j]) {
                if (!part.gl.renderer.empty()) report.gl = part.gl;
                for (auto& s : part.shaders) report.shaders.push_back(std::move(s));
                for (auto& c : part.cases) report.cases.push_back(std::move(c));
                if (part.repair) report.repair = std::move(part.repair);
            }
            if (wants_sixteen_bit_pass(report))
                for (const SuiteGroup& g : jobs[j].groups) add_sixteen_bit_note(g, jobs[j].options, jobs[j].limits, report);
            report.diagnosis = run_diagnosis(report);
            report.wall_ms = 1000.0 * wall_s[j];
        }
        parts[j].clear();
        done(j, std::move(result));
    };
    // A job without groups has nothing to run but still ends.
    for (size_t j = 0; j < jobs.size(); ++j)
        if (jobs[j].groups.empty()) finish_job(j);

    run_in_workers(
        slots.size(), [&](size_t k) { return jobs[slots[k].job].limits; },
        [&](size_t k, int fd) {
            const SuiteJob& job = jobs[slots[k].job];
            RunOptions child_options = job.options;
            child_options.progress_fd = fd;
            // Parallel workers share the cores their judging threads would use.
            child_options.judge_threads = std::max(1, job.options.judge_threads / std::max(1, pool.workers));
            child_options.reference_threads = std::max(1, job.options.reference_threads / std::max(1, pool.workers));
            RunReport partial;
            try {
                run_group(job.groups[slots[k].group], child_options, partial);
            } catch (const InputError& e) {
                send_progress(fd, dump_json(nlohmann::json{{"event", "input_error"}, {"message", e.what()}}));
            } catch (const OutputError& e) {
                // A report the worker cannot write ends the run (exit 3), never as a verdict on the shader.
                send_progress(fd, dump_json(nlohmann::json{{"event", "output_error"}, {"message", e.what()}}));
            }
            return 0;
        },
        [&](size_t k, ChildOutcome child) {
            const auto [j, g] = slots[k];
            try {
                collect_group(jobs[j].groups[g], child, parts[j][g]);
            } catch (const InputError& e) {
                if (input_errors[j].empty()) input_errors[j] = e.what();
            }
            wall_s[j] += child.wall_s;
            if (--left[j] == 0) finish_job(j);
        },
        pool, stop);
}

}  // namespace glint
