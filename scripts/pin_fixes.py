#!/usr/bin/env python3
"""Writes tests/corpus/<task>/buggy/<name>/fix.txt (issue 20) from corpus batch results: the
verified fix's changes (`FILE:LINE: BEFORE → AFTER`, one per line) or `none`, and prints per
task the fixes found, the searches the budget or the time stopped, and the search's CPU and
wall medians. Read every fix it writes before committing: a fix that deletes the lighting or
that no student would write is fixed at its source (the candidate generator), never in the pin.

  python3 scripts/pin_fixes.py [RESULTS] [TASK...]
  RESULTS: a `glint batch --out` directory (default build/release/tests/corpus-results,
  which ctest -R '^corpus-batch/TASK' fills)."""
import json
import os
import statistics
import sys

root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
results = sys.argv[1] if len(sys.argv) > 1 else os.path.join(root, "build/release/tests/corpus-results")
corpus = os.path.join(root, "tests/corpus")


def quantile(values, fraction):
    return values[min(len(values) - 1, int(fraction * len(values)))] if values else 0


for task in sys.argv[2:] or sorted(os.listdir(corpus)):
    buggy = os.path.join(corpus, task, "buggy")
    n = fixed = capped = 0
    cpu, wall = [], []
    for name in sorted(os.listdir(buggy)):
        path = os.path.join(results, task, "buggy", name + ".json")
        if not os.path.exists(path):
            print(f"no result for {task}/buggy/{name}", file=sys.stderr)
            continue
        with open(path, encoding="utf-8") as f:
            report = json.load(f)
        search = report.get("repair_search")
        n += 1
        if search is None:
            print(f"no search for {task}/buggy/{name}", file=sys.stderr)
            continue
        if search.get("capped"):
            capped += 1
            print(f"capped {task}/buggy/{name}: {search.get('stopped')}")
        cpu.append(search.get("cpu_ms", 0))
        wall.append(search.get("ms", 0))
        fix = report.get("fix")
        if isinstance(fix, dict):
            fixed += 1
            lines = [f"{os.path.basename(c['file'])}:{c['line']}: {c['before']} → {c['after']}" for c in fix["changes"]]
        else:
            lines = ["none"]
        with open(os.path.join(buggy, name, "fix.txt"), "w", encoding="utf-8") as f:
            f.write("\n".join(lines) + "\n")
    cpu.sort()
    wall.sort()
    print(f"{task}: {fixed}/{n} fixed, {capped} capped, search CPU median {statistics.median(cpu) if cpu else 0:.0f} ms "
          f"p90 {quantile(cpu, .9):.0f}, wall median {statistics.median(wall) if wall else 0:.0f} ms p90 {quantile(wall, .9):.0f}")
