# bench/glint_bench.py's section 3 (CPU reference / GL render inside a check, --repeat 3) for two
# glint binaries, alternated ROUNDS times, so both see the same load; per size the median over
# rounds of each round's median over the phong cases. docs/performance.md (ref32) used it.
#   python3 bench/incheck_ab.py BEFORE_GLINT AFTER_GLINT ROUNDS [MESHES]
import json, os, statistics, subprocess, sys, tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from glint_bench import sized_case_tree  # noqa: E402  (the tree bench/run.sh section 3 times)
root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
meshes = sys.argv[4] if len(sys.argv) > 4 else os.path.join(root, "../shared/meshes")
task = "phong"
bins = {"before": sys.argv[1], "after": sys.argv[2]}
rounds = int(sys.argv[3])
work = tempfile.mkdtemp(prefix="ref32-incheck-")
ref_v, ref_f = f"{root}/shaders/{task}.vert", f"{root}/shaders/{task}.frag"
res = {}
for size in (128, 256, 512):
    tmp = sized_case_tree(root, work, task, size)
    for r in range(rounds):
        for name, b in bins.items():
            js = os.path.join(tmp, f"{name}.json")
            subprocess.run(["nice", b, "check", "--task", task, ref_v, ref_f, "--root", tmp, "--json", js, "--repeat", "3", "--meshes", meshes],
                           capture_output=True)
            cs = [c for c in json.load(open(js))["cases"] if c["verdict"] in ("pass", "FAIL")]
            t = [c["timings_ms"] for c in cs]
            res.setdefault((name, size), []).append((statistics.median(x["reference"] / x["render_readback"] for x in t if x["render_readback"] > 0),
                                                     statistics.median(x["reference"] for x in t), statistics.median(x["render_readback"] for x in t)))
print(f"load average {os.getloadavg()}")
for size in (128, 256, 512):
    for name in bins:
        v = res[(name, size)]
        print(f"{size}x{size} {name:6s}: ref/GL {statistics.median(a for a, _, _ in v):5.2f}x  ref {statistics.median(b for _, b, _ in v):6.2f} ms  GL {statistics.median(c for _, _, c in v):6.2f} ms  (rounds: {', '.join(f'{a:.2f}' for a, _, _ in v)})")
