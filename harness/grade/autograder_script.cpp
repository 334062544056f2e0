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
# The glint that the autograder zip carries (setup.sh), unless told otherwise.
GLINT="${{GLINT:-$AUTOGRADER_ROOT/source/glint/bin/glint}}"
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
                                spec.course
                                    ? "# The course file (points, weights, visibility), bundled beside this script.\n"
                                      "COURSE=\"${GLINT_COURSE:-$(dirname \"$0\")/course.toml}\"\n"
                                    : ""));
}

std::string setup_script(const AutograderSpec& spec) {
    return fmt::format(R"sh(#!/usr/bin/env bash
# Gradescope runs this once, as root, when it builds the autograder image; the
# autograder zip's files are in $AUTOGRADER_ROOT/source. Written by glint {version}.
# It installs nothing: glint/ beside this script carries glint, its data and
# every shared library it loads except the C library (glibc), which must be
# glibc {glibc} or newer. Choose Gradescope's Ubuntu 24.04 base image (glibc
# 2.39); Ubuntu 22.04 has glibc 2.35, too old, and this script stops there.
set -euo pipefail
AUTOGRADER_ROOT="${{AUTOGRADER_ROOT:-/autograder}}"
source_dir="$AUTOGRADER_ROOT/source"
bundle="$source_dir/glint"
need={glibc}

if [ "${{HOSTTYPE:-}}" != {arch} ]; then
  echo "setup.sh: this image is ${{HOSTTYPE:-of unknown architecture}}; the bundled glint is built for {arch}" >&2
  exit 1
fi
# The image's glibc, asked of its own loader (every dynamic program has it),
# else getconf; shell builtins otherwise, so nothing needs installing first.
have=""
if out=$({loader} --version 2>/dev/null) && [[ $out =~ version\ ([0-9]+\.[0-9]+) ]]; then
  have=${{BASH_REMATCH[1]}}
elif out=$(getconf GNU_LIBC_VERSION 2>/dev/null) && [[ $out =~ ([0-9]+\.[0-9]+) ]]; then
  have=${{BASH_REMATCH[1]}}
fi
if [ -z "$have" ]; then
  echo "setup.sh: cannot tell this image's C library version ({loader} --version, getconf); glint needs glibc $need or newer" >&2
  exit 1
fi
if (( ${{have%%.*}} * 1000 + ${{have#*.}} < ${{need%%.*}} * 1000 + ${{need#*.}} )); then
  echo "setup.sh: this image's C library is glibc $have; the glint in this autograder and the libraries it" >&2
  echo "carries were built with glibc $need and need it or newer. Choose Gradescope's Ubuntu 24.04 base" >&2
  echo "image (glibc 2.39); Ubuntu 22.04 (glibc 2.35) cannot run this bundle." >&2
  exit 1
fi

# The zip records the executable bits; an unpacker that drops them would stop glint here.
chmod 755 "$bundle/bin/glint" "$bundle/libexec/glint" "$source_dir/run_autograder"
cp "$source_dir/run_autograder" "$AUTOGRADER_ROOT/run_autograder"
chmod 755 "$AUTOGRADER_ROOT/run_autograder"
{course}"$bundle/bin/glint" --version
# A GL stack that cannot start on this image fails the image build here, once,
# rather than every student's submission: the bundled Lambert solution must pass.
data="$bundle/share/glint"
if [ -f "$data/shaders/lambert.vert" ] && [ -d "$data/cases/lambert" ]; then
  "$bundle/bin/glint" check --task lambert "$data/shaders/lambert.vert" "$data/shaders/lambert.frag" --timeout 120
fi
echo "setup.sh: the bundled glint runs on this image (glibc $have); nothing was installed"
)sh",
                       fmt::arg("version", spec.glint_version), fmt::arg("glibc", spec.c_library_version),
                       fmt::arg("arch", spec.architecture), fmt::arg("loader", spec.loader),
                       fmt::arg("course", spec.course
                                              ? "cp \"$source_dir/course.toml\" \"$AUTOGRADER_ROOT/course.toml\"\n"
                                              : ""));
}

}  // namespace glint
