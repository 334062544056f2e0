#!/usr/bin/env python3
"""The repair search's cost on a task's buggy corpus (issue 20's budget: <= 10 s extra wall for a
failing check, median over the corpus failures, on the 2-core machine). bench/glint_bench.py runs
it as section 4b; alone:

  python3 bench/repair_sample.py [--glint BIN] [--baseline BIN] [--meshes DIR] [--fix-budget N]
                                 [--sample N] TASK...

For each shader of an evenly spaced sample (N, default 12; 0: all), back to back: the check with
the search (its JSON gives the search's own wall and CPU, its renders and whether the budget or a
time cap stopped it) and the same check with --no-fix; the extra wall time is their difference.
--baseline BIN also runs a before binary's check with the search in the same round, so before and
now meet the same load. The load average is printed at the start and the end of each task."""
import argparse
import json
import os
import statistics
import subprocess
import sys
import tempfile
import time


def quantile(values, fraction):
    s = sorted(values)
    return s[min(len(s) - 1, int(fraction * len(s)))] if s else float("nan")


def median(values):
    return statistics.median(values) if values else float("nan")


def timed(cmd):
    t = time.perf_counter()
    code = subprocess.run(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, check=False).returncode
    if code not in (0, 1, 2, 5):
        sys.exit(f"repair_sample: {' '.join(cmd)} exited {code}")
    return time.perf_counter() - t


def load():
    return " ".join(f"{v:.1f}" for v in os.getloadavg())


def sample_task(glint, root, task, n, meshes, budget=None, baseline=None, say=print):
    """Measures one task's sample; returns a dict of the medians and p90s (seconds)."""
    buggy = os.path.join(root, "tests/corpus", task, "buggy")
    names = sorted(os.listdir(buggy))
    chosen = names if n <= 0 else names[::max(1, len(names) // n)][:n]
    common = ["--root", root, "--timeout", "60"] + (["--meshes", meshes] if meshes and os.path.isdir(meshes) else [])
    if budget:
        common += ["--fix-budget", str(budget)]
    work = tempfile.mkdtemp(prefix="glint-repair-sample-")
    report = os.path.join(work, "r.json")
    extra, search, cpu, before = [], [], [], []
    fixed = budget_spent = capped = 0
    say(f"{task}: {len(chosen)} of {len(names)} buggy shaders; load average at start {load()}")
    for name in chosen:
        d = os.path.join(buggy, name)
        args = []
        if os.path.exists(os.path.join(d, "args.txt")):
            with open(os.path.join(d, "args.txt"), encoding="utf-8") as f:
                args = [line.strip() for line in f if line.strip()]
        shader = ["check", "--task", task, os.path.join(d, "shader.vert"), os.path.join(d, "shader.frag")] + args + common
        if os.path.exists(report):
            os.remove(report)
        t_with = timed([glint] + shader + ["--json", report])
        t_without = timed([glint] + shader + ["--no-fix"])
        t_before = timed([baseline] + shader) if baseline else None
        with open(report, encoding="utf-8") as f:
            r = json.load(f)
        s = r.get("repair_search") or {}
        extra.append(t_with - t_without)
        if s:
            search.append(s.get("ms", 0) / 1000.0)
            cpu.append(s.get("cpu_ms", 0) / 1000.0)
            budget_spent += "--fix-budget" in s.get("stopped", "")
            capped += bool(s.get("capped"))
        if t_before is not None:
            before.append(t_before - t_without)
        fixed += isinstance(r.get("fix"), dict)
        verdict = "fix" if isinstance(r.get("fix"), dict) else ("closer" if r.get("closer") else "none")
        say(f"  {name:<48} extra {t_with - t_without:6.2f} s  search wall {s.get('ms', 0) / 1000:6.2f} s "
            f"cpu {s.get('cpu_ms', 0) / 1000:6.2f} s  renders {s.get('renders', 0):4}  {verdict}"
            + (f"  before's extra {t_before - t_without:6.2f} s" if t_before is not None else ""))
    out = {"task": task, "shaders": len(chosen), "fixed": fixed, "budget_spent": budget_spent, "capped": capped,
           "extra_median": median(extra), "extra_p90": quantile(extra, 0.9),
           "search_median": median(search), "search_p90": quantile(search, 0.9),
           "cpu_median": median(cpu), "cpu_p90": quantile(cpu, 0.9)}
    if before:
        out["before_extra_median"], out["before_extra_p90"] = median(before), quantile(before, 0.9)
    say(f"{task}: {fixed}/{len(chosen)} fixed, {budget_spent} spent the render budget, {capped} capped; extra wall "
        f"median {out['extra_median']:.2f} s p90 {out['extra_p90']:.2f} s; search wall median "
        f"{out['search_median']:.2f} s p90 {out['search_p90']:.2f} s; search CPU median {out['cpu_median']:.2f} s "
        f"p90 {out['cpu_p90']:.2f} s"
        + (f"; before's extra wall median {out['before_extra_median']:.2f} s p90 {out['before_extra_p90']:.2f} s"
           if before else "")
        + f"; load average at end {load()}")
    return out


def main():
    root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("tasks", nargs="+")
    ap.add_argument("--glint", default=os.path.join(root, "build/release/harness/glint"))
    ap.add_argument("--baseline", default=None, help="a before binary, its check with the search in the same rounds")
    ap.add_argument("--meshes", default=os.path.join(root, "../shared/meshes"))
    ap.add_argument("--fix-budget", type=int, default=None, help="case renders (default: glint's own, 150)")
    ap.add_argument("--sample", type=int, default=12, help="shaders per task, evenly spaced (0: all)")
    a = ap.parse_args()
    if not os.path.isdir(a.meshes):
        a.meshes = os.path.join(root, "../../shared/meshes")  # a worktree under /work/wt
    for task in a.tasks:
        sample_task(a.glint, root, task, a.sample, a.meshes, a.fix_budget, a.baseline)


if __name__ == "__main__":
    main()
