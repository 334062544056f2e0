#!/usr/bin/env python3
"""Writes tests/corpus/<task>/buggy/<name>/words.txt (issue 19) from a corpus batch's text output:
the `diagnosis:` and `change:` lines, for each buggy shader with a diagnosis.txt or whose answer
is a tie said with "or". Read every sentence it writes before committing: a wrong one is fixed at
its source (the catalogue entry or fit rule), never in the pin.

  python3 scripts/pin_words.py [RESULTS] [TASK...]
  RESULTS: a `glint batch --out` directory (default build/release/tests/corpus-results,
  which ctest -R '^corpus(-batch)?/TASK' fills)."""
import os
import sys

root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
results = sys.argv[1] if len(sys.argv) > 1 else os.path.join(root, "build/release/tests/corpus-results")
corpus = os.path.join(root, "tests/corpus")
written = 0
for task in sys.argv[2:] or sorted(os.listdir(corpus)):
    buggy = os.path.join(corpus, task, "buggy")
    for name in sorted(os.listdir(buggy)):
        out = os.path.join(results, task, "buggy", name + ".out")
        if not os.path.exists(out):
            print(f"no result for {task}/buggy/{name}", file=sys.stderr)
            continue
        with open(out, encoding="utf-8") as f:
            lines = [l.rstrip("\n") for l in f if l.startswith(("diagnosis: ", "change: "))]
        tie = any("these give the same image" in l for l in lines)
        if not os.path.exists(os.path.join(buggy, name, "diagnosis.txt")) and not tie:
            continue
        with open(os.path.join(buggy, name, "words.txt"), "w", encoding="utf-8") as f:
            f.write("\n".join(lines) + "\n")
        written += 1
print(f"{written} words.txt written")
