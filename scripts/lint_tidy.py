#!/usr/bin/env python3
"""clang-tidy against a baseline of tolerated findings (scripts/lint.sh runs it).

Runs clang-tidy (.clang-tidy) on the translation units of the compile database
under harness/ and tests/, each finding in a header once however many units
include it, and compares the findings with the baseline (.clang-tidy-baseline).
It fails on a finding the baseline does not hold and reports the baseline
entries that no longer occur ("baseline can shrink").

A finding is keyed so that the key survives code moving around, within a file
or to another directory:

    check | file basename | enclosing symbol | message | count

"enclosing symbol" is the function (Class::method where it is defined inside
its class; Suite.Name for a gtest TEST) around the finding, else the class,
else "(file)"; "message" is clang-tidy's with every number replaced by N
(except for readability-magic-numbers, where the number is the finding);
"count" is how many findings share the key. Renaming a file or a function turns
its entries into new findings: regenerate the baseline with --update-baseline.
"""

import argparse
import concurrent.futures
import json
import os
import re
import shutil
import subprocess
import sys
import time
from collections import Counter, defaultdict

SOURCE_DIRS = ("harness/", "tests/")
SOURCE_EXTENSIONS = (".cpp", ".cc", ".hpp", ".h")
FINDING = re.compile(r"^(?P<path>/[^:]+):(?P<line>\d+):(?P<col>\d+): (?P<level>warning|error): (?P<msg>.*?)"
                     r"(?: \[(?P<check>[A-Za-z0-9.,_-]+)\])?$")
KEYWORDS = {"if", "for", "while", "switch", "catch", "return", "sizeof", "alignof", "decltype", "static_assert",
            "noexcept", "requires", "defined", "__attribute__", "alignas", "throw", "co_return", "co_await"}
HEADER = ("# clang-tidy findings of today's code that scripts/lint.sh tolerates (.clang-tidy), one line a key:\n"
          "#   check | file basename | enclosing symbol | message (numbers as N) | count\n"
          "# A new finding fails the lint; an entry that no longer occurs can go. Regenerate after fixing or\n"
          "# renaming: bash scripts/lint.sh --tidy-only --all --update-baseline\n")


# ---- enclosing symbols ------------------------------------------------------

def blank_literals(text):
    """The text with comments, string and character literals and preprocessor lines blanked, newlines kept."""
    out = []
    i, n = 0, len(text)
    at_line_start = True
    while i < n:
        c = text[i]
        if at_line_start and c == "#":
            # A directive, with its continuation lines.
            j = i
            while j < n and text[j] != "\n":
                if text[j] == "\\" and j + 1 < n and text[j + 1] == "\n":
                    j += 1
                j += 1
            out.append("".join(ch if ch == "\n" else " " for ch in text[i:j]))
            i = j
            continue
        if c == "/" and text.startswith("//", i):
            j = text.find("\n", i)
            j = n if j < 0 else j
            out.append(" " * (j - i))
            i = j
            continue
        if c == "/" and text.startswith("/*", i):
            j = text.find("*/", i + 2)
            j = n if j < 0 else j + 2
            out.append("".join(ch if ch == "\n" else " " for ch in text[i:j]))
            i = j
            continue
        raw = re.match(r'(?:u8|u|U|L)?R"([^(\s]{0,16})\(', text[i:i + 24]) if c in 'uULR' else None
        if raw and (i == 0 or not (text[i - 1].isalnum() or text[i - 1] == "_")):
            end = text.find(")" + raw.group(1) + '"', i + raw.end())
            j = n if end < 0 else end + len(raw.group(1)) + 2
            out.append('""' + "".join(ch if ch == "\n" else " " for ch in text[i + 2:j]))
            i = j
            continue
        if c in "\"'":
            if c == "'" and i > 0 and text[i - 1].isalnum():  # a digit separator: 1'000
                out.append(" ")
                i += 1
                continue
            j = i + 1
            while j < n and text[j] != c and text[j] != "\n":
                j += 2 if text[j] == "\\" else 1
            j = min(j + 1, n)
            out.append(c + " " * max(0, j - i - 2) + c)
            i = j
            continue
        out.append(c)
        at_line_start = c == "\n" or (at_line_start and c in " \t")
        i += 1
    return "".join(out)


def classify(head):
    """(kind, name) of the block a `{` opens, from the text before it (literals blanked)."""
    h = " ".join(head.split())
    if not h:
        return ("block", None)
    depth = 0
    for ch in h:
        depth += ch == "("
        depth -= ch == ")"
    if depth > 0:  # inside a call's arguments: a lambda or a braced list
        return ("block", None)
    m = re.search(r"\bnamespace\b\s*([\w:]*)\s*$", h)
    if m:
        return ("namespace", m.group(1) or None)
    m = re.search(r"\b(?:class|struct|union|enum(?:\s+class|\s+struct)?)\s+(?:\[\[[^\]]*\]\]\s*)?(?:alignas\([^)]*\)\s*)?"
                  r"(\w+)(?:\s+final)?\s*(?::[^{]*)?$", h)
    if m and "(" not in h[:m.start()]:
        return ("class", m.group(1))
    if re.search(r"(?:^|[^\w])(?:else|do|try)$", h) or h.endswith("=") or h.endswith(",") or h.endswith("return"):
        return ("block", None)
    if re.search(r"\]\s*(?:\([^()]*(?:\([^()]*\)[^()]*)*\))?\s*(?:mutable\s*)?(?:constexpr\s*)?(?:noexcept\s*)?"
                 r"(?:->\s*[\w:<>,\s*&]+)?$", h):
        return ("block", None)  # a lambda: its lines belong to the function around it
    if not re.search(r"\)", h):
        return ("block", None)  # `Type name{`, `= {`, `extern "C" {`
    # A function: the first `name(` outside parentheses that is not a keyword or an attribute.
    depth = 0
    for m in re.finditer(r"[()]|((?:[A-Za-z_]\w*\s*::\s*)*operator\s*(?:\(\)|[^\s\w(]+|\s\w[\w\s:<>*&]*?)"
                         r"|~?[A-Za-z_]\w*(?:\s*::\s*~?[A-Za-z_]\w*)*(?:\s*<[^()]*?>)?)\s*(?=\()", h):
        tok = m.group(0)
        if tok == "(":
            depth += 1
            continue
        if tok == ")":
            depth -= 1
            continue
        if depth:
            continue
        name = re.sub(r"\s+", "", m.group(1))
        name = re.sub(r"<.*>$", "", name) if "operator" not in name else name
        if name.split("::")[-1] in KEYWORDS:
            return ("block", None)
        if name.isupper() or re.fullmatch(r"[A-Z][A-Z0-9_]+", name):  # TEST(Suite, Name), TEST_F, ...
            inner = h[m.end():]
            args = re.match(r"\(\s*([^()]*)", inner)
            parts = [p.strip() for p in args.group(1).split(",") if p.strip()][:2] if args else []
            return ("function", ".".join(parts) if parts else name)
        return ("function", name)
    return ("block", None)


def symbols_by_line(path):
    """For each line (1-based) of the file, the symbol enclosing it."""
    try:
        with open(path, encoding="utf-8", errors="replace") as f:
            text = blank_literals(f.read())
    except OSError:
        return []
    lines = text.count("\n") + 2
    result = ["(file)"] * (lines + 1)
    stack = []  # (kind, name, start_line)
    spans = []  # (start_line, end_line, kind, name, depth)
    line = 1
    seg_start = 0  # where the text before the next `{` starts
    parens = 0  # open parentheses: a `{` inside them (a lambda, a braced list, a default argument) opens no symbol
    for i, c in enumerate(text):
        if c == "\n":
            line += 1
        elif c == "(":
            parens += 1
        elif c == ")":
            parens = max(0, parens - 1)
        elif c == "{":
            kind, name = classify(text[seg_start:i]) if parens == 0 else ("block", None)
            start = line
            if kind in ("class", "function"):  # from the declaration's first line, the parameters' lines included
                head = text[seg_start:i]
                start = line - head.count("\n") + head[:len(head) - len(head.lstrip())].count("\n")
            stack.append((kind, name, start, parens))
            if parens == 0:
                seg_start = i + 1
        elif c == "}":
            if stack:
                kind, name, start, opened_at = stack.pop()
                spans.append((start, line, kind, name, len(stack)))
                parens = opened_at
            if parens == 0:
                seg_start = i + 1
        elif c == ";" and parens == 0:
            seg_start = i + 1
    for kind, name, start, _ in stack:
        spans.append((start, line, kind, name, 0))
    # Outer spans first, so inner ones overwrite; a function inside a class is Class::function.
    spans.sort(key=lambda s: s[4])
    owner = [None] * (lines + 1)  # (kind, qualified name) per line
    for start, end, kind, name, _ in spans:
        if kind not in ("class", "function") or not name:
            continue
        for ln in range(start, min(end, lines) + 1):
            outer = owner[ln]
            if outer and outer[0] == "function":
                continue  # a local class or lambda: the function names it
            q = name
            if outer and outer[0] == "class" and "::" not in name and "." not in name:
                q = outer[1] + "::" + name
            owner[ln] = (kind, q)
    for ln in range(1, lines + 1):
        if owner[ln]:
            result[ln] = owner[ln][1]
    return result


# ---- running clang-tidy -----------------------------------------------------

def find_tool(names):
    for n in names:
        p = shutil.which(n)
        if p:
            return p
    sys.exit("lint: none of %s on PATH (bash scripts/install-deps.sh)" % ", ".join(names))


def run_one(tidy, build_dir, unit):
    t = time.monotonic()
    p = subprocess.run(["nice", "-n", str(os.environ.get("GLINT_LINT_NICE", "10")), tidy, "-p", build_dir, "--quiet",
                        unit], capture_output=True, text=True)
    return unit, p.returncode, p.stdout, p.stderr, time.monotonic() - t


def parse(output, root):
    """The findings of one clang-tidy run: (relpath, line, col, check, message)."""
    out = []
    for raw in output.splitlines():
        m = FINDING.match(raw)
        if not m:
            continue
        path = os.path.realpath(m.group("path"))
        rel = os.path.relpath(path, root)
        if rel.startswith(".."):
            continue
        check = m.group("check") or ("clang-diagnostic-error" if m.group("level") == "error" else "unknown")
        out.append((rel, int(m.group("line")), int(m.group("col")), check, m.group("msg")))
    return out


def normalise(check, msg):
    msg = msg.replace("|", "/")
    if check == "readability-magic-numbers":
        return msg
    return re.sub(r"\b\d+(\.\d+)?\b", "N", msg)


def key_findings(findings, root):
    cache = {}
    keyed = defaultdict(list)
    for rel, line, col, check, msg in findings:
        if rel not in cache:
            cache[rel] = symbols_by_line(os.path.join(root, rel))
        syms = cache[rel]
        sym = syms[line] if line < len(syms) else "(file)"
        keyed[(check, os.path.basename(rel), sym, normalise(check, msg))].append((rel, line, col, msg))
    return keyed


def read_baseline(path):
    base = Counter()
    if not os.path.exists(path):
        return base
    with open(path, encoding="utf-8") as f:
        for raw in f:
            raw = raw.rstrip("\n")
            if not raw.strip() or raw.startswith("#"):
                continue
            parts = [p.strip() for p in raw.split(" | ")]
            if len(parts) != 5:
                sys.exit("lint: malformed baseline line: %r" % raw)
            base[tuple(parts[:4])] += int(parts[4])
    return base


def write_baseline(path, counts):
    with open(path, "w", encoding="utf-8") as f:
        f.write(HEADER)
        for key in sorted(counts):
            if counts[key] > 0:
                f.write(" | ".join(key) + " | %d\n" % counts[key])


def compare(counts, baseline, in_scope):
    """(new, gone): the keys found more often than the baseline holds them, and the baseline's keys (of files
    in scope) found less often, each with the difference."""
    new = {k: counts[k] - baseline.get(k, 0) for k in counts if counts[k] > baseline.get(k, 0)}
    gone = {k: baseline[k] - counts.get(k, 0) for k in baseline if in_scope(k[1]) and baseline[k] > counts.get(k, 0)}
    return new, gone


def self_test():
    """The keying and the comparison on a synthetic file (ctest: lint.self_test)."""
    import tempfile
    src = """#include <vector>
namespace glint {
namespace {
constexpr double kLimit = 0.25;
struct Clipper {
    int k = 3;
    std::vector<int> clip(std::vector<int> poly) {
        return {7};
    }
};
}  // namespace
std::vector<int> failing(const std::vector<int>& a, double lsb,
                         std::vector<int> mask = {}) {
    const auto fails = [&](size_t p) { return a[p] > 42; };
    for (size_t p = 0; p < a.size(); ++p) {
        if (fails(p)) mask.push_back(int(p * 17));
    }
    call(a, [&](int i) {
        if (i) { mask.push_back(9); }
    }, 5);
    return mask;
}
bool Foo::operator==(const Foo& o) const { return x == o.x * 3; }
TEST(SuiteName, CaseName) {
    EXPECT_EQ(f("a { (", '{'), 12);
}
}  // namespace glint
"""
    expect = {4: "(file)", 6: "Clipper", 8: "Clipper::clip", 12: "failing", 13: "failing", 14: "failing",
              16: "failing", 19: "failing", 20: "failing", 23: "Foo::operator==", 25: "SuiteName.CaseName",
              27: "(file)"}
    with tempfile.TemporaryDirectory() as d:
        path = os.path.join(d, "a.cpp")
        with open(path, "w") as f:
            f.write(src)
        got = symbols_by_line(path)
        bad = {ln: (want, got[ln]) for ln, want in expect.items() if got[ln] != want}
        assert not bad, "symbols_by_line: line: (expected, got): %r" % bad
        # The same findings after code moved down two lines: the same keys.
        m = "42 is a magic number; consider replacing it with a named constant"
        before = key_findings([("a.cpp", 14, 60, "readability-magic-numbers", m)], d)
        with open(path, "w") as f:
            f.write("\n\n" + src)
        after = key_findings([("a.cpp", 16, 60, "readability-magic-numbers", m)], d)
        assert set(before) == set(after), (before, after)
    assert normalise("bugprone-easily-swappable-parameters", "2 adjacent parameters of 'f'") == \
        "N adjacent parameters of 'f'"
    assert normalise("readability-magic-numbers", m) == m
    k1 = ("readability-magic-numbers", "a.cpp", "failing", m)
    k2 = ("readability-function-size", "b.cpp", "g", "function 'g' exceeds recommended size/complexity thresholds")
    new, gone = compare(Counter({k1: 2}), Counter({k1: 1, k2: 1}), lambda b: True)
    assert new == {k1: 1} and gone == {k2: 1}, (new, gone)
    new, gone = compare(Counter({k1: 1}), Counter({k1: 1, k2: 1}), lambda b: b == "a.cpp")
    assert not new and not gone, (new, gone)
    print("lint_tidy self-test: ok")
    return 0


UNITY_INCLUDE = re.compile(r'^#include "(?P<path>[^"]+)"', re.M)


def unity_members(path):
    """The sources a CMake unity file (UNITY_BUILD: build/.../Unity/unity_*.cxx) compiles: clang-tidy analyses
    each of them (it infers their flags from the database), so the unity build leaves no unit unlinted."""
    if not re.search(r"/Unity/unity_[^/]*\.cxx$", path) or not os.path.exists(path):
        return [path]
    with open(path, encoding="utf-8") as f:
        return [os.path.realpath(m.group("path")) for m in UNITY_INCLUDE.finditer(f.read())]


def units_of(db, root):
    units = []
    for e in db:
        for path in unity_members(os.path.realpath(os.path.join(e.get("directory", ""), e["file"]))):
            rel = os.path.relpath(path, root)
            if rel.startswith(SOURCE_DIRS) and rel.endswith(SOURCE_EXTENSIONS):
                units.append(rel)
    return sorted(set(units))


def select_units(units, changed, root):
    """The units to analyse for a change, each with the changed files it speaks for: the changed units, then
    for each changed header one unit that includes it (its own .cpp where there is one): a header's findings
    show in any unit that includes it."""
    own_units, header_units = {}, {}
    unit_set = set(units)
    texts = {}
    for rel in changed:
        if not rel.startswith(SOURCE_DIRS) or not rel.endswith(SOURCE_EXTENSIONS):
            continue
        if not os.path.exists(os.path.join(root, rel)):
            continue  # deleted
        if rel in unit_set:
            own_units.setdefault(rel, set()).add(rel)
            continue
        if not rel.endswith((".hpp", ".h")):
            continue
        stem = os.path.splitext(rel)[0]
        own = [u for u in units if os.path.splitext(u)[0] == stem]
        if own:
            header_units.setdefault(own[0], set()).add(rel)
            continue
        # harness/ is the include root of harness headers; tests include theirs by a relative name.
        pattern = re.compile(r'#\s*include\s*"([^"]*/)?%s"' % re.escape(os.path.basename(rel)))
        for u in units:
            if u not in texts:
                with open(os.path.join(root, u), encoding="utf-8", errors="replace") as f:
                    texts[u] = f.read()
            if pattern.search(texts[u]):
                header_units.setdefault(u, set()).add(rel)
                break
        else:
            print("lint: no unit of the compile database includes %s: not analysed" % rel, file=sys.stderr)
    out = [(u, own_units[u] | header_units.pop(u, set())) for u in sorted(own_units)]
    out += sorted(header_units.items())
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--root", default=os.path.realpath(os.path.join(os.path.dirname(__file__), "..")))
    ap.add_argument("--build-dir", default="build/release")
    ap.add_argument("--baseline", default=".clang-tidy-baseline")
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--all", action="store_true", help="every unit, not only those a change touches")
    ap.add_argument("--changed-from", help="file listing the changed paths (one a line), relative to the root")
    ap.add_argument("--update-baseline", action="store_true",
                    help="write the findings as the baseline (with --changed-from: only the analysed files' entries)")
    ap.add_argument("--max-units", type=int, default=0,
                    help="analyse at most this many of the units a change selects (0: all); the rest are named")
    ap.add_argument("--self-test", action="store_true", help="check the keying and the comparison, run nothing")
    a = ap.parse_args()
    if a.self_test:
        return self_test()

    root = os.path.realpath(a.root)
    build_dir = os.path.join(root, a.build_dir)
    baseline_path = os.path.join(root, a.baseline)
    db_path = os.path.join(build_dir, "compile_commands.json")
    if not os.path.exists(db_path):
        sys.exit("lint: no %s (configure first: cmake --preset release)" % os.path.relpath(db_path, root))
    with open(db_path, encoding="utf-8") as f:
        units = units_of(json.load(f), root)
    if a.all:
        chosen, covered = units, None
    else:
        with open(a.changed_from, encoding="utf-8") as f:
            changed = [ln.strip() for ln in f if ln.strip()]
        selected = select_units(units, changed, root)
        if a.max_units and len(selected) > a.max_units:
            left = [u for u, _ in selected[a.max_units:]]
            selected = selected[:a.max_units]
            print("lint: warning: the change selects %d units; --max-units %d leaves out %s: check them with "
                  "bash scripts/lint.sh --tidy-only" % (len(selected) + len(left), a.max_units, " ".join(left)),
                  file=sys.stderr)
        chosen = [u for u, _ in selected]
        covered = set().union(*(c for _, c in selected)) if selected else set()
    if not chosen:
        print("lint: clang-tidy: no C++ file of harness/ or tests/ changed: nothing to analyse")
        return 0

    tidy = find_tool(["clang-tidy-14", "clang-tidy"])
    print("lint: clang-tidy on %d of %d units, %d jobs%s" % (len(chosen), len(units), a.jobs,
                                                            "" if a.all else " (" + ", ".join(chosen) + ")"),
          flush=True)
    t0 = time.monotonic()
    findings, errors, times = set(), [], []
    with concurrent.futures.ThreadPoolExecutor(max(1, a.jobs)) as ex:
        for unit, rc, out, err, secs in ex.map(lambda u: run_one(tidy, build_dir, u), chosen):
            times.append((secs, unit))
            got = parse(out, root)
            findings.update(got)
            if rc != 0 and not any(f[3] == "clang-diagnostic-error" for f in got):
                errors.append("%s: clang-tidy exited %d\n%s" % (unit, rc, err.strip()[-2000:]))
    elapsed = time.monotonic() - t0
    times.sort(reverse=True)
    print("lint: clang-tidy: %.0f s, %.0f s of it in units (slowest: %s)" % (
        elapsed, sum(t for t, _ in times), ", ".join("%s %.0f s" % (os.path.basename(u), t) for t, u in times[:3])))
    keyed = key_findings(sorted(findings), root)
    counts = Counter({k: len(v) for k, v in keyed.items()})
    baseline = read_baseline(baseline_path)

    # The files whose entries this run can speak for.
    if covered is None:
        in_scope = lambda base: True
    else:
        seen = {os.path.basename(u) for u in chosen} | {os.path.basename(c) for c in covered}
        seen |= {k[1] for k in counts}
        in_scope = lambda base: base in seen

    if a.update_baseline:
        merged = Counter({k: v for k, v in baseline.items() if not in_scope(k[1])})
        merged.update(counts)
        write_baseline(baseline_path, merged)
        per_check = Counter()
        for k, v in merged.items():
            per_check[k[0]] += v
        print("lint: wrote %s: %d findings under %d keys (%.0f s)" % (a.baseline, sum(merged.values()), len(merged),
                                                                      elapsed))
        for check, n in per_check.most_common():
            print("  %5d %s" % (n, check))
        return 0

    new, gone = compare(counts, baseline, in_scope)
    for k in sorted(gone):
        print("lint: baseline can shrink: %s | %s | %s | %s: %d fewer" % (k + (gone[k],)))
    for k in sorted(new):
        check, base, sym, msg = k
        was = baseline.get(k, 0)
        print("lint: NEW %s in %s (%s): %d now, %d in the baseline" % (check, base, sym, counts[k], was))
        for rel, line, col, text in keyed[k]:
            print("  %s:%d:%d: %s [%s]" % (rel, line, col, text, check))
    for e in errors:
        print("lint: " + e)
    total_new = sum(new.values())
    print("lint: clang-tidy: %d findings, %d tolerated by the baseline, %d new; %d baseline entries can shrink "
          "(%.0f s)" % (sum(counts.values()), sum(counts.values()) - total_new, total_new, sum(gone.values()), elapsed))
    if total_new or errors:
        print("lint: clang-tidy FAILED: fix the new findings (or, where a finding is right to keep, add a NOLINT "
              "with a reason, or regenerate the baseline: bash scripts/lint.sh --tidy-only --all --update-baseline)")
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
