# Two glint_reference_bench binaries side by side: alternated for ROUNDS rounds, each stage's
# median CPU time per size and thread count (the median over the phong cases of each case's
# median over the rounds), and before / after. docs/performance.md (ref32) used it.
#   python3 bench/reference_stages_ab.py BEFORE_BENCH AFTER_BENCH ROUNDS [FILTER] [MESHES]
# A stage the before binary lacks (shade32 is new) prints nan there.
import json, os, subprocess, statistics, sys
root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
before, after, rounds = sys.argv[1], sys.argv[2], int(sys.argv[3])
filt = sys.argv[4] if len(sys.argv) > 4 else '^(rasterise|shade|shade32|reference)/phong/[a-z-]+/(128|256|512)/threads:1'
meshes = sys.argv[5] if len(sys.argv) > 5 else os.path.join(root, "../shared/meshes")
res = {}
for r in range(rounds):
    for name, b in (("before", before), ("after", after)):
        out = subprocess.run(["nice", b, "--task", "phong", "--root", root, "--meshes", meshes,
                              "--benchmark_filter=" + filt, "--benchmark_min_time=0.05", "--benchmark_format=json"],
                             capture_output=True, text=True, check=True).stdout
        for bm in json.loads(out)["benchmarks"]:
            st, task, case, size, th = bm["name"].split("/")
            res.setdefault((name, st, size, th, case), []).append(bm["cpu_time"])
keys = sorted({(st, size, th) for (_, st, size, th, _) in res})
for st, size, th in keys:
    row = []
    for name in ("before", "after"):
        per_case = [statistics.median(v) for (n, s, z, t, c), v in res.items() if (n, s, z, t) == (name, st, size, th)]
        row.append(statistics.median(per_case) if per_case else float('nan'))
    print(f"{st:10s} {size:4s} {th:10s} before {row[0]:7.3f} ms  after {row[1]:7.3f} ms  ratio {row[0] / row[1] if row[1] else float('nan'):5.2f}")
