# The repair search's extra wall time and fix rate on a sample of one task's buggy corpus (bench/glint_bench.py section 4b, run alone):
#   python3 bench/repair_sample.py TASK N   (from any directory; paths are this worktree's)
import json, os, statistics, subprocess, sys, time
root=os.path.dirname(os.path.dirname(os.path.abspath(__file__))); glint=f"{root}/build/release/harness/glint"; task=sys.argv[1]; n=int(sys.argv[2])
common=["--root",root,"--meshes",os.path.join(root,"../../shared/meshes")]
bd=f"{root}/tests/corpus/{task}/buggy"; names=sorted(os.listdir(bd)); step=max(1,len(names)//n)
extra=[]; search=[]; fixed=0; runs=0
def run(cmd):
    t=time.perf_counter(); subprocess.run(cmd,stdout=subprocess.DEVNULL,stderr=subprocess.DEVNULL); return time.perf_counter()-t
for name in names[::step][:n]:
    d=f"{bd}/{name}"; args=[l.strip() for l in open(f"{d}/args.txt")] if os.path.exists(f"{d}/args.txt") else []
    cmd=[glint,"check","--task",task,f"{d}/shader.vert",f"{d}/shader.frag"]+args+common+["--timeout","60"]
    tw=run(cmd+["--json","/tmp/fix_m.json"]); tn=run(cmd+["--no-fix"])
    r=json.load(open("/tmp/fix_m.json")); runs+=1
    extra.append(tw-tn)
    if r.get("repair_search"): search.append(r["repair_search"]["ms"]/1000)
    fixed+= r.get("fix") is not None
    print(name, f"extra {tw-tn:.2f}s", "search", r.get("repair_search",{}) and f'{r["repair_search"]["ms"]/1000:.2f}s', "FIX" if r.get("fix") else ("closer" if r.get("closer") else "none"), flush=True)
q=lambda xs,f: sorted(xs)[min(len(xs)-1,int(f*len(xs)))]
print(f"{task}: {fixed}/{runs} fixed; extra wall median {statistics.median(extra):.2f}s p90 {q(extra,.9):.2f}s; search median {statistics.median(search):.2f}s p90 {q(search,.9):.2f}s")
