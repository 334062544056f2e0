// glint: checks GLSL lighting shaders against CPU references of the handout's
// models. Each verb lives in its own *_verb.cpp; this file only dispatches.
#include <iostream>
#include <vector>

#include <CLI/CLI.hpp>

#include "cli/verbs.hpp"
#include "cli/version.hpp"
#include "util/allocator_tuning.hpp"
#include "util/error.hpp"
#include "util/printable.hpp"

int main(int argc, char** argv) {
    using namespace glint;
    keep_freed_memory();
    CLI::App app{"glint: a headless conformance harness for GLSL lighting shaders (ShaderLabWeb conventions).\n"
                 "Exit codes: 0 every case passes, 1 some case fails, 2 a shader was rejected, 3 usage, input or output error,\n"
                 "4 internal error (a bug in glint), 5 cannot check (a texture sampler no --bind gives a texture)."};
    app.require_subcommand(1);
    // A usage error quotes the argument it could not take, which may come from
    // a file name a student chose: its control bytes are shown, not obeyed.
    app.failure_message([](const CLI::App* a, const CLI::Error& e) {
        return printable(CLI::FailureMessage::simple(a, e), true);
    });
    // The driver is asked only when --version is given.
    app.set_version_flag("--version", [] { return version_text(); });
    const std::vector<Verb> verbs{add_check_verb(app), add_run_verb(app), add_bless_verb(app), add_grade_verb(app), add_sweep_verb(app),
                                  add_stability_verb(app), add_autograder_verb(app), add_batch_verb(app),
                                  add_export_verb(app)};

    try {
        app.parse(argc, argv);
    } catch (const CLI::CallForHelp& e) {
        return app.exit(e);
    } catch (const CLI::CallForAllHelp& e) {
        return app.exit(e);
    } catch (const CLI::CallForVersion& e) {
        return app.exit(e);
    } catch (const CLI::ParseError& e) {
        app.exit(e);
        return exit_status(ExitCode::usage);
    }
    try {
        for (const Verb& v : verbs)
            if (*v.command) return exit_status(v.run());
    } catch (const InputError& e) {
        std::cerr << "glint: " << e.what() << "\n";
        return exit_status(ExitCode::usage);
    } catch (const OutputError& e) {
        // A report that cannot be written is neither the shader's fault nor a pass.
        std::cerr << "glint: output error: " << e.what() << "\n";
        return exit_status(ExitCode::usage);
    } catch (const std::bad_alloc&) {
        // With the parent's inputs capped (util/input_limits.hpp), running out of
        // memory here is an input too large to hold, not a bug in glint.
        std::cerr << "glint: out of memory reading the input (is a file far larger than it should be?)\n";
        return exit_status(ExitCode::usage);
    } catch (const std::exception& e) {
        std::cerr << "glint: internal error: " << printable(e.what(), true) << "\n";
        return exit_status(ExitCode::internal);
    }
    return exit_status(ExitCode::usage);
}
