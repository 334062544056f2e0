#include "grade/autograder_script.hpp"

#include <fmt/format.h>

namespace glint {

std::string shell_quote(const std::string& s) {
    std::string out = "'";
    for (char ch : s) {
        if (ch == '\'') out.append("'\\''");
        else out.push_back(ch);
    }
    out.push_back('\'');
    return out;
}

std::string run_autograder_script(const AutograderSpec& spec) {
    std::string args;
    for (const auto& a : spec.check_args) args.append(" ").append(shell_quote(a));
    // Every path has an override so the script can be run against a simulated
    // /autograder (tests/autograder does); Gradescope sets none of them.
    return fmt::format(R"sh(#!/usr/bin/env bash
# Gradescope autograder for the glint task "{task}", written by glint {version}
# (`glint autograder --task {task}`). Gradescope runs it as root with the
# student's files in $AUTOGRADER_ROOT/submission: one *.vert and one *.frag, or
# a ShaderLabWeb export (shaderlab.json or one *.zip). It writes
# $AUTOGRADER_ROOT/results/results.json (one test per case, the diagnosis) and
# the report with every image under $AUTOGRADER_ROOT/results/report/.
set -u
AUTOGRADER_ROOT="${{AUTOGRADER_ROOT:-/autograder}}"
SUBMISSION="${{GLINT_SUBMISSION:-$AUTOGRADER_ROOT/submission}}"
RESULTS="${{GLINT_RESULTS:-$AUTOGRADER_ROOT/results}}"
GLINT="${{GLINT:-glint}}"
{course_line}
mkdir -p "$RESULTS"
rm -f "$RESULTS/results.json"
rm -rf "$RESULTS/report"
# Run inside the submission so messages name the student's own files.
cd "$SUBMISSION" || {{ echo "run_autograder: no submission folder $SUBMISSION" >&2; exit 1; }}
"$GLINT" check --task {task} --submission . --gradescope "$RESULTS/results.json" --report "$RESULTS/report"{course}{args}
code=$?
# 0 pass, 1 some case fails, 2 shaders rejected, 3 input error: glint wrote
# results.json for each. Anything else (glint missing, killed) still leaves one.
if [ ! -s "$RESULTS/results.json" ]; then
  printf '{{"score": 0, "output": "glint could not check the submission (exit status %s); the autograder log has the details.\\n", "tests": []}}\n' "$code" > "$RESULTS/results.json"
fi
exit 0
)sh",
                       fmt::arg("task", spec.task), fmt::arg("version", spec.glint_version), fmt::arg("args", args),
                       fmt::arg("course", spec.course ? " --config \"$COURSE\"" : ""),
                       fmt::arg("course_line",
                                spec.course ? "# The course file (points, weights, visibility), bundled beside this script.\n"
                                              "COURSE=\"${GLINT_COURSE:-$(dirname \"$0\")/course.toml}\"\n"
                                            : ""));
}

std::string setup_script(const AutograderSpec& spec) {
    const std::string deb = spec.deb_file.empty() ? "glint_*.deb" : spec.deb_file;
    return fmt::format(R"sh(#!/usr/bin/env bash
# Gradescope runs this once, as root, when it builds the autograder image; the
# autograder zip's files are in $AUTOGRADER_ROOT/source. Written by glint {version}.
# The package names are Debian 12's (choose a Debian 12 base image).
set -euo pipefail
AUTOGRADER_ROOT="${{AUTOGRADER_ROOT:-/autograder}}"
export DEBIAN_FRONTEND=noninteractive

# What glint needs at run time: the libraries it links, Mesa's EGL driver and
# llvmpipe (the renderer glint judges with).
packages=({packages})
apt-get update -qq
apt-get install -y -qq --no-install-recommends "${{packages[@]}}"

# glint itself: the Debian package built from a glint checkout with
#   cmake --preset release && cmake --build --preset release && (cd build/release && cpack -G DEB)
# put beside this script in the autograder zip.
deb=$(ls "$AUTOGRADER_ROOT"/source/{deb} 2>/dev/null | head -n 1 || true)
if [ -z "$deb" ]; then
  echo "setup.sh: no {deb} in $AUTOGRADER_ROOT/source; add glint's .deb to the autograder zip" >&2
  exit 1
fi
apt-get install -y -qq --no-install-recommends "$deb"
cp "$AUTOGRADER_ROOT/source/run_autograder" "$AUTOGRADER_ROOT/run_autograder"
chmod +x "$AUTOGRADER_ROOT/run_autograder"
{course}glint --version
)sh",
                       fmt::arg("version", spec.glint_version), fmt::arg("packages", spec.runtime_packages),
                       fmt::arg("deb", deb),
                       fmt::arg("course", spec.course ? "cp \"$AUTOGRADER_ROOT/source/course.toml\" \"$AUTOGRADER_ROOT/course.toml\"\n" : ""));
}

}  // namespace glint
