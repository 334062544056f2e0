"""The measurements behind bench/run.sh; see that file. Every number is a median
over --repeats runs of whole processes (wall time), taken in this run."""
import argparse, json, os, platform, shutil, statistics, subprocess, sys, tempfile, time

RUNNER_DIR = "/usr/lib/x86_64-linux-gnu/piglit/bin"

# Issue 23's before values (its measurements on a fresh 2-core machine), printed
# beside each ratio this run measures; --baseline BIN also measures a before
# binary side by side, in this run.
BEFORE = {
    "ref/gl 128": "1.61x in a check (median); 2.36x bench",
    "ref/gl 256": "1.90x bench",
    "ref/gl 512": "1.69x bench",
    "fail/pass": "1.7-1.9x; 1.96x CPU --no-fix at stop 27",
    "cross/plain": "20x (8.0 s / 0.4 s), 5 of 27 phong cases flagged",
    "ctest/check": "612x (245 s idle)",
    "grade": "2.8x",
}


def run(cmd, env=None, cwd=None, ok=(0,)):
    """Runs cmd; returns (wall seconds, peak RSS in MiB of it or any child it waited for,
    user + system CPU seconds of it and the children it waited for: glint's GL child included)."""
    t = time.perf_counter()
    p = subprocess.Popen(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, env=env, cwd=cwd)
    _, status, usage = os.wait4(p.pid, 0)
    wall = time.perf_counter() - t
    code = os.waitstatus_to_exitcode(status)
    err = p.stderr.read().decode(errors="replace")
    p.stderr.close()
    if code not in ok:
        sys.exit(f"bench: {' '.join(cmd)} exited {code}\n{err[-2000:]}")
    return wall, usage.ru_maxrss / 1024.0, usage.ru_utime + usage.ru_stime


def median_wall(cmd, repeats, **kw):
    return statistics.median(run(cmd, **kw)[0] for _ in range(repeats))


def sized_case_tree(root, work, task, size):
    """A copy of the task's cases under WORK/size<SIZE> with every case's image SIZE x SIZE (the
    [image] table dropped and written anew), beside the shaders and meshes they read."""
    tmp = os.path.join(work, f"size{size}")
    os.makedirs(f"{tmp}/cases/{task}", exist_ok=True)
    shutil.copytree(f"{root}/shaders", f"{tmp}/shaders", dirs_exist_ok=True)
    if os.path.isdir(f"{root}/cases/meshes"):
        shutil.copytree(f"{root}/cases/meshes", f"{tmp}/cases/meshes", dirs_exist_ok=True)
    for f in os.listdir(f"{root}/cases/{task}"):
        if not f.endswith(".toml"):
            continue
        kept, in_image = [], False
        for line in open(f"{root}/cases/{task}/{f}").read().splitlines():
            if line.strip().startswith("["):
                in_image = line.strip() == "[image]"
            if not in_image:
                kept.append(line)
        kept += ["", "[image]", f"width = {size}", f"height = {size}"]
        open(f"{tmp}/cases/{task}/{f}", "w").write("\n".join(kept) + "\n")
    return tmp


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--root", required=True)
    ap.add_argument("--glint", default=None)
    ap.add_argument("--reference-bench", default=None, help="bench/reference_bench.cpp's binary (default: the release build's)")
    ap.add_argument("--repeats", type=int, default=5)
    ap.add_argument("--submissions", type=int, default=20)
    ap.add_argument("--task", default="phong")
    ap.add_argument("--buggy", default="light-reversed", help="tests/corpus/TASK/buggy/NAME for the failing check")
    ap.add_argument("--repair-sample", type=int, default=12,
                    help="buggy corpus shaders of TASK (evenly spaced) for the repair search's extra time (0: skip)")
    ap.add_argument("--meshes", default=None, help="the OBJ meshes' directory (default: ROOT/../shared/meshes)")
    ap.add_argument("--baseline", default=None, help="a glint binary to measure side by side as 'before'")
    ap.add_argument("--cross-check", action="store_true", help="also time --cross-check browser (needs Chromium)")
    ap.add_argument("--cross-check-only", action="store_true",
                    help="only the cross-check's rounds (with --baseline, the before binary's beside)")
    ap.add_argument("--ctest", action="store_true", help="also time `ctest --preset release` against one check")
    a = ap.parse_args()
    root = a.root
    glint = a.glint or os.path.join(root, "build/release/harness/glint")
    task, R = a.task, a.repeats
    meshes = a.meshes or os.path.join(root, "../shared/meshes")
    common = ["--root", root] + (["--meshes", meshes] if os.path.isdir(meshes) else [])
    ref_v, ref_f = f"{root}/shaders/{task}.vert", f"{root}/shaders/{task}.frag"
    bug = f"{root}/tests/corpus/{task}/buggy/{a.buggy}"
    work = tempfile.mkdtemp(prefix="glint-bench-")
    rows = []

    def say(name, value, unit="", note=""):
        rows.append((name, value, unit, note))
        v = f"{value:.3f}" if isinstance(value, float) else str(value)
        print(f"{name:<52} {v:>10} {unit:<6} {note}", flush=True)

    # Machine.
    cpu = "?"
    for line in open("/proc/cpuinfo"):
        if line.startswith("model name"):
            cpu = line.split(":", 1)[1].strip()
            break
    report = os.path.join(work, "check.json")
    run([glint, "check", "--task", task, ref_v, ref_f, "--json", report] + common)
    rep = json.load(open(report))
    cases = [c for c in rep["cases"] if c["verdict"] in ("pass", "FAIL")]
    print(f"machine: {platform.node()} {platform.machine()}, {cpu}, {os.cpu_count()} cores")
    print(f"GL: {rep['gl']['renderer']} / {rep['gl']['version']}")
    load = os.getloadavg()
    print(f"load average at start: {load[0]:.2f} {load[1]:.2f} {load[2]:.2f} (other work on the machine skews walls)")
    print(f"task {task}: {len(cases)} rendered cases; medians of {R} runs\n")

    # 4b. The cross-check against a plain check, alternated in the same rounds
    #     (with --baseline, the before binary's cross-check too); and how many
    #     cases it flags.
    def cross_check_rounds():
        pass_cmd = lambda g: [g, "check", "--task", task, ref_v, ref_f] + common
        binaries = [("now", glint)] + ([("before", a.baseline)] if a.baseline else [])
        cross = lambda g, js: [g, "check", "--task", task, ref_v, ref_f, "--cross-check", "browser", "--json", js] + common
        xwalls = {n: [] for n, _ in binaries}
        plain = []
        for _ in range(max(1, R // 2)):
            plain.append(run(pass_cmd(glint))[0])
            for n, g in binaries:
                xwalls[n].append(run(cross(g, os.path.join(work, f"cross-{n}.json")))[0])
        t_plain = statistics.median(plain)
        say("glint check, solution, wall (beside the cross-checks)", t_plain, "s")
        for n, _ in binaries:
            cs = json.load(open(os.path.join(work, f"cross-{n}.json")))["cases"]
            flagged = sum(1 for c in cs if (c.get("cross_check") or {}).get("implementation_dependent"))
            checked = sum(1 for c in cs if "cross_check" in c)
            t_cross = statistics.median(xwalls[n])
            say(f"glint check --cross-check browser, wall ({n})", t_cross, "s", f"{flagged} of {checked} cases flagged")
            say(f"cross-checked / plain check ({n})", t_cross / t_plain, "x", f"before {BEFORE['cross/plain']} (issue)")

    if a.cross_check_only:  # the cross-check's rounds alone: minutes instead of the whole bench
        cross_check_rounds()
        shutil.rmtree(work, ignore_errors=True)
        return

    # 1. glint check vs piglit.
    check = [glint, "check", "--task", task, ref_v, ref_f] + common
    t_check = median_wall(check, R)
    say("glint check (solution), wall", t_check, "s")
    runner = shutil.which("shader_runner_gles3") or os.path.join(RUNNER_DIR, "shader_runner_gles3")
    exported = os.path.join(work, "piglit")
    run([glint, "export", "--piglit", "--task", task, "--out", exported] + common)
    files = sorted(os.path.join(d, f) for d, _, fs in os.walk(exported) for f in fs if f.endswith(".shader_test"))
    env = dict(os.environ, PIGLIT_PLATFORM="surfaceless_egl")
    have_piglit = os.path.exists(runner)
    if have_piglit and files:
        one_each = statistics.median(sum(run([runner, f, "-auto", "-fbo"], env=env)[0] for f in files) for _ in range(R))
        batch = median_wall([runner] + files + ["-auto", "-fbo"], R, env=env)
        batch1 = median_wall([runner, files[0], "-auto", "-fbo"], R, env=env)
        say(f"piglit, {len(files)} files one process each, wall", one_each, "s")
        say(f"piglit, {len(files)} files batch mode, wall", batch, "s")
        say("glint check / piglit one-per-process", t_check / one_each, "x")
        say("glint check / piglit batch", t_check / batch, "x")
        per_file = (batch - batch1) / max(1, len(files) - 1)
    else:
        print("piglit's shader_runner_gles3 not found: apt-get install piglit (scripts/install-deps.sh)")
        per_file = None

    # 2. Marginal cost per case: a task's cases in one run against one of them.
    one_case = f"{root}/cases/{task}/sphere-fine.toml"
    t_all = median_wall([glint, "run", "--no-reference-check", f"{root}/cases/{task}"] + common, R, ok=(0, 1))
    t_one = median_wall([glint, "run", "--no-reference-check", one_case] + common, R, ok=(0, 1))
    n_run = len([c for c in os.listdir(f"{root}/cases/{task}") if c.endswith(".toml")])
    n_run += len([c for c in os.listdir(f"{root}/cases/{task}/stiff")]) if os.path.isdir(f"{root}/cases/{task}/stiff") else 0
    marginal = (t_all - t_one) / max(1, n_run - 1)
    say("glint run, one case (fixed cost + 1 case), wall", t_one, "s")
    say(f"glint marginal cost per case ({n_run} cases)", marginal * 1000, "ms")
    if per_file is not None:
        say("piglit batch marginal cost per file", per_file * 1000, "ms")
        say("glint per case / piglit per file", marginal / per_file if per_file > 0 else float("nan"), "x")

    # 3. CPU reference vs GL render by size (glint's own per-case accounting).
    for size in (128, 256, 512):
        tmp = sized_case_tree(root, work, task, size)
        # The sizes differ from references/, which check does not read.
        # --repeat 3: the render's time is a median of three, and the cases are
        # judged one at a time, so neither half is timed beside the other.
        js = os.path.join(tmp, "r.json")
        run([glint, "check", "--task", task, ref_v, ref_f, "--root", tmp, "--json", js, "--repeat", "3"]
            + (["--meshes", meshes] if os.path.isdir(meshes) else []), ok=(0, 1))
        cs = [c for c in json.load(open(js))["cases"] if c["verdict"] in ("pass", "FAIL")]
        ratios = [c["timings_ms"]["reference"] / c["timings_ms"]["render_readback"] for c in cs if c["timings_ms"]["render_readback"] > 0]
        ref_ms = statistics.median(c["timings_ms"]["reference"] for c in cs)
        gl_ms = statistics.median(c["timings_ms"]["render_readback"] for c in cs)
        say(f"{size}x{size}: CPU reference / GL render per case (median)", statistics.median(ratios), "x",
            f"ref {ref_ms:.1f} ms, GL {gl_ms:.1f} ms; before {BEFORE['ref/gl ' + str(size)]}")

    # 3b. The reference's stages in one process (Google Benchmark, bench/reference_bench.cpp):
    #     the same top-level cases, hot, on one thread and on two.
    gbench = a.reference_bench or os.path.join(root, "build/release/bench/glint_reference_bench")
    if os.path.exists(gbench):
        out = os.path.join(work, "stages.json")
        run([gbench, "--task", task, "--root", root] + (["--meshes", meshes] if os.path.isdir(meshes) else []) + [f"--benchmark_out={out}",
             "--benchmark_out_format=json", "--benchmark_min_time=0.2",
             f"--benchmark_filter=^(rasterise|shade|shade32|reference)/{task}/[a-z-]+/"])
        stages = {}
        for b in json.load(open(out))["benchmarks"]:
            stage, *_, size, threads = b["name"].split("/")
            stages.setdefault((stage, size, threads), []).append(b["real_time"])
        for size in ("128", "256", "512"):
            for threads in ("threads:1", "threads:2"):
                # shade32: the same shading in fp32, the most an fp32 path could save (not what glint judges by).
                cells = [f"{st} {statistics.median(stages[(st, size, threads)]):.2f}" for st in ("rasterise", "shade", "shade32", "reference")
                         if (st, size, threads) in stages]
                say(f"{size}x{size} reference stages, {threads}, median ms", statistics.median(stages[("reference", size, threads)]),
                    "ms", ", ".join(cells))
    else:
        print(f"(no {gbench}: libbenchmark-dev missing, stage timings skipped)")

    # 4. Failing vs passing check: alternated, so both see the same load; with
    #    --baseline, the before binary's pair in the same rounds. --no-fix: the
    #    repair search is timed on its own (4b below); the ratio is user + system
    #    CPU (glint and its GL child), which the machine's load moves less than wall.
    fail_cmd = lambda g: [g, "check", "--task", task, f"{bug}/shader.vert", f"{bug}/shader.frag", "--no-fix"] + common
    pass_cmd = lambda g: [g, "check", "--task", task, ref_v, ref_f, "--no-fix"] + common
    binaries = [("now", glint)] + ([("before", a.baseline)] if a.baseline else [])
    walls = {(n, k): [] for n, _ in binaries for k in ("fail", "pass")}
    cpus = {(n, k): [] for n, _ in binaries for k in ("fail", "pass")}
    for _ in range(R):
        for n, g in binaries:
            for k, cmd, ok in (("fail", fail_cmd(g), (1,)), ("pass", pass_cmd(g), (0,))):
                wall, _, cpu_s = run(cmd, ok=ok)
                walls[(n, k)].append(wall)
                cpus[(n, k)].append(cpu_s)
    for n, _ in binaries:
        t_fail, t_pass = statistics.median(walls[(n, "fail")]), statistics.median(walls[(n, "pass")])
        c_fail, c_pass = statistics.median(cpus[(n, "fail")]), statistics.median(cpus[(n, "pass")])
        say(f"glint check --no-fix, buggy {a.buggy}, wall ({n})", t_fail, "s", f"CPU {c_fail:.3f} s")
        say(f"glint check --no-fix, solution, wall ({n})", t_pass, "s", f"CPU {c_pass:.3f} s")
        say(f"failing check / passing check, CPU ({n})", c_fail / c_pass, "x", f"before {BEFORE['fail/pass']} (issue)")
        say(f"failing check / passing check, wall ({n})", t_fail / t_pass, "x")
    if a.baseline:
        say("failing check CPU, before / now", statistics.median(cpus[("before", "fail")]) /
            statistics.median(cpus[("now", "fail")]), "x")

    # 4b. The cross-check against a plain check (defined above).
    if a.cross_check:
        cross_check_rounds()

    # 4c. The release suite against one check (minutes: opt in with --ctest).
    if a.ctest:
        t = time.perf_counter()
        subprocess.run(["ctest", "--preset", "release"], cwd=root, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        t_suite = time.perf_counter() - t
        say("ctest --preset release, wall", t_suite, "s")
        say("ctest release / one check", t_suite / t_check, "x", f"before {BEFORE['ctest/check']}")

    # 4b. The repair search: a failing check's extra wall time over the same
    #     check with --no-fix, and the search's own wall and CPU time from its
    #     JSON, over a sample of the task's buggy corpus (bench/repair_sample.py;
    #     with --baseline, the before binary's search in the same rounds).
    if a.repair_sample > 0:
        sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
        import repair_sample  # pylint: disable=import-outside-toplevel
        r = repair_sample.sample_task(glint, root, task, a.repair_sample, meshes, baseline=a.baseline,
                                      say=lambda line: None)
        note = (f"p90 {r['extra_p90']:.2f} s; search CPU median {r['cpu_median']:.2f} s, p90 {r['cpu_p90']:.2f} s; "
                f"{r['fixed']} of {r['shaders']} fixed; target <= 10 s (issue 20)")
        say(f"repair search, {r['shaders']} buggy {task}, extra wall median", r["extra_median"], "s", note)
        if "before_extra_median" in r:
            say("repair search's extra wall, before", r["before_extra_median"], "s",
                f"p90 {r['before_extra_p90']:.2f} s")

    # 5. grade throughput.
    subs = os.path.join(work, "subs")
    for i in range(a.submissions):
        d = os.path.join(subs, f"s{i:03}")
        os.makedirs(d)
        src = (ref_v, ref_f) if i % 4 else (f"{bug}/shader.vert", f"{bug}/shader.frag")
        shutil.copy(src[0], f"{d}/shader.vert")
        shutil.copy(src[1], f"{d}/shader.frag")
    modes = [("before: --per-process --images all", ["--per-process", "--images", "all"]),
             ("workers --images all", ["--images", "all"]),
             ("after: workers --images failing", ["--images", "failing"])]
    rates = {}
    for name, extra in modes:
        w = median_wall([glint, "grade", subs, "--task", task, "--jobs", "2", "--out", os.path.join(work, "graded")]
                        + common + extra, max(1, R // 2 + 1))
        rates[name] = a.submissions / w
        say(f"grade {a.submissions} submissions, {name}", rates[name], "sub/s", f"{w:.2f} s")
    say("grade throughput after / before", rates[modes[2][0]] / rates[modes[0][0]], "x", f"before {BEFORE['grade']}")

    # 6. Peak RSS (the largest of glint and its GL child).
    rss = max(run(check)[1] for _ in range(3))
    say("peak RSS of a check (GL child), MiB", rss, "MiB", "target < 150")
    shutil.rmtree(work, ignore_errors=True)


if __name__ == "__main__":
    main()
