#!/usr/bin/env bash
# Lint: clang-format in check mode, then clang-tidy against the baseline of
# today's findings. scripts/test.sh runs it with no arguments.
#
#   bash scripts/lint.sh                  both checks (the tidy check on the files a change touches)
#   bash scripts/lint.sh --format-only    only clang-format
#   bash scripts/lint.sh --tidy-only      only clang-tidy
#
# clang-format (.clang-format) checks the files .clang-format-files names (git
# pathspecs, one a line): today the files that are already formatted, as the
# tree has not been reformatted yet. --format-all checks every C++ file of
# harness/ tests/ fuzz/ bench/ whatever the list says; once the tree has been
# reformatted, write those four directories into .clang-format-files to make
# that the default. Fix a file with: clang-format-14 -i FILE.
#
# clang-tidy (.clang-tidy) runs on the compile database's units under harness/
# and tests/ (build/release/compile_commands.json; configured if missing) and
# fails only on findings .clang-tidy-baseline does not hold, printing them; the
# entries that no longer occur are reported as "baseline can shrink"
# (scripts/lint_tidy.py says how findings are keyed). A whole run takes a
# quarter of an hour of CPU, so by default only the units changed since a base
# are analysed (with, for each changed header, one unit that includes it):
#   the base is --since REF; else the merge base with origin/main; on main
#   itself (or with no origin/main), the parent commit, so CI on main checks
#   the last commit; uncommitted and untracked files count as changed.
#   --all analyses every unit. --update-baseline writes the findings as the
#   baseline (with --all: the whole file; otherwise only the analysed files'
#   entries are replaced). --jobs N runs N clang-tidy processes (default 2).
#   --max-units N analyses at most N of the units a change selects, naming the
#   rest (scripts/test.sh: 12, to bound CI's time).
# --self-test also checks scripts/lint_tidy.py's keying and comparison (the
# ctest test lint runs --format-only --self-test: a few seconds).
set -euo pipefail
cd "$(dirname "$0")/.."

do_format=1 do_tidy=1 format_all=0 tidy_all=0 since="" update=0 jobs=2 self_test=0 max_units=0
while [ $# -gt 0 ]; do
  case "$1" in
    --format-only) do_tidy=0 ;;
    --tidy-only) do_format=0 ;;
    --format-all) format_all=1 ;;
    --all) tidy_all=1 ;;
    --since) since="${2:?--since needs a git revision}"; shift ;;
    --since=*) since="${1#--since=}" ;;
    --update-baseline) update=1 ;;
    --max-units) max_units="${2:?--max-units needs a number}"; shift ;;
    --self-test) self_test=1 ;;
    --jobs) jobs="${2:?--jobs needs a number}"; shift ;;
    --jobs=*|-j*) jobs="${1#--jobs=}"; jobs="${jobs#-j}" ;;
    -h|--help) sed -n '2,/^set -euo/p' "$0" | sed '$d; s/^# \{0,1\}//'; exit 0 ;;
    *) echo "lint: unknown argument $1 (see --help)" >&2; exit 3 ;;
  esac
  shift
done

tool() {
  local t
  for t in "$@"; do
    if command -v "$t" >/dev/null 2>&1; then echo "$t"; return; fi
  done
  echo "lint: none of $* on PATH (bash scripts/install-deps.sh)" >&2
  exit 3
}

status=0
if [ "$self_test" = 1 ]; then
  python3 scripts/lint_tidy.py --self-test || status=1
fi

if [ "$do_format" = 1 ]; then
  clang_format=$(tool clang-format-14 clang-format)
  case "$("$clang_format" --version)" in
    *" 14."*) ;;
    *) echo "lint: warning: .clang-format was measured with clang-format 14; this is $("$clang_format" --version)" >&2 ;;
  esac
  if [ "$format_all" = 1 ]; then
    specs=(harness tests fuzz bench)
  else
    mapfile -t specs < <(sed -e 's/#.*//' -e 's/[[:space:]]*$//' -e '/^$/d' .clang-format-files 2>/dev/null || true)
  fi
  files=()
  if [ ${#specs[@]} -gt 0 ]; then
    mapfile -t files < <(git ls-files -- "${specs[@]}" | grep -E '\.(cpp|cc|hpp|h)$' || true)
  fi
  if [ ${#files[@]} -eq 0 ]; then
    echo "lint: clang-format: no file to check (.clang-format-files names none that exists)"
  else
    unformatted=()
    for f in "${files[@]}"; do
      "$clang_format" --style=file --dry-run --Werror "$f" >/dev/null 2>&1 || unformatted+=("$f")
    done
    if [ ${#unformatted[@]} -eq 0 ]; then
      echo "lint: clang-format: ${#files[@]} files formatted"
    else
      for f in "${unformatted[@]}"; do
        echo "lint: not formatted: $f ($("$clang_format" --style=file "$f" | diff "$f" - | grep -c '^<' || true) lines differ)"
      done
      echo "lint: clang-format FAILED on ${#unformatted[@]} of ${#files[@]} files: $clang_format -i ${unformatted[*]}"
      status=1
    fi
  fi
fi

if [ "$do_tidy" = 1 ]; then
  if [ ! -f build/release/compile_commands.json ]; then
    echo "lint: configuring build/release for its compile database"
    cmake --preset release -DBUILD_TESTING=ON -DGLINT_DATA_TESTS_ONLY=OFF >/dev/null
  fi
  args=(--jobs "$jobs" --max-units "$max_units")
  [ "$update" = 1 ] && args+=(--update-baseline)
  if [ "$tidy_all" = 1 ]; then
    args+=(--all)
  else
    base=""
    if [ -n "$since" ]; then
      base=$(git rev-parse --verify --quiet "$since^{commit}") || { echo "lint: --since $since: no such commit" >&2; exit 3; }
    elif git rev-parse --verify --quiet origin/main >/dev/null; then
      base=$(git merge-base HEAD origin/main 2>/dev/null || true)
    fi
    if [ -z "$since" ] && { [ -z "$base" ] || [ "$base" = "$(git rev-parse HEAD)" ]; }; then
      base=$(git rev-parse --verify --quiet HEAD~1 || true)
    fi
    changed=$(mktemp)
    trap 'rm -f "$changed"' EXIT
    if [ -z "$base" ]; then
      echo "lint: warning: no base commit to compare with (a shallow clone?): clang-tidy checks only uncommitted" \
           "changes; run with --all or --since REF" >&2
      { git diff --name-only HEAD; git ls-files --others --exclude-standard; } > "$changed"
    else
      echo "lint: clang-tidy: files changed since $(git log -1 --format='%h %s' "$base" | cut -c1-72)"
      { git diff --name-only "$base"; git ls-files --others --exclude-standard; } > "$changed"
    fi
    args+=(--changed-from "$changed")
  fi
  python3 scripts/lint_tidy.py "${args[@]}" || status=1
fi

exit $status
