#!/usr/bin/env python3
"""Leave-one-take-out choice of one parameter of a graph (no fitting: a rule's
setting), over the shared mocap takes.

Usage: tools/loo_param.py GRAPH NODE.PARAM V1 V2 ... [--baseline B] [--effectors E]
       [--joints left_knee,right_knee] [--cli build/ci/app/kinegraph-cli] [--mocap DIR]
For every value and take, runs `kinegraph-cli eval GRAPH --mocap TAKE --frames all
--set NODE.PARAM=V`; then, for each held-out take, picks the value with the lowest
pooled (frame-weighted) mean error of JOINTS on the other takes and reports the
held-out take's error with it, beside every value's. Nothing is chosen on the take
it is scored on.
"""
import argparse, json, os, subprocess, sys, tempfile

ap = argparse.ArgumentParser()
ap.add_argument("graph")
ap.add_argument("param")
ap.add_argument("values", nargs="+")
ap.add_argument("--baseline", default="none")
ap.add_argument("--effectors", default="mocap")
ap.add_argument("--joints", default="left_knee,right_knee")
ap.add_argument("--cli", default="build/ci/app/kinegraph-cli")
ap.add_argument("--mocap", default="../shared/data/mocap")
a = ap.parse_args()
TAKES = ["02_06_iclone.bvh", "02_07_iclone.bvh", "02_08_iclone.bvh", "06_10_iclone.bvh", "07_02_iclone.bvh",
         "13_32.bvh", "13_42.bvh", "124_08.amc"]
joints = a.joints.split(",")

def ev(take, value):
    with tempfile.TemporaryDirectory() as d:
        out = os.path.join(d, "e.json")
        cmd = [a.cli, "eval", a.graph, "--mocap", os.path.join(a.mocap, take), "--frames", "all", "--baseline", a.baseline,
               "--effectors", a.effectors, "--set", f"{a.param}={value}", "--json", out, "--quiet"]
        r = subprocess.run(cmd, capture_output=True, text=True)
        if r.returncode != 0:
            sys.exit(f"failed: {' '.join(cmd)}\n{r.stderr}")
        j = json.load(open(out))
        return [(j["joints"][k]["mean_cm"], j["frames"]) for k in joints]

res = {v: {t: ev(t, v) for t in TAKES} for v in a.values}
def pooled(v, takes):
    s = n = 0
    for t in takes:
        for m, f in res[v][t]:
            s += m * f
            n += f
    return s / n
print(f"{a.param} by leave-one-take-out ({a.graph}, baseline {a.baseline}, effectors {a.effectors}; "
      f"cells: mean of {', '.join(joints)}, cm)\n")
print("| held out | " + " | ".join(a.values) + " | chosen on the others | held-out error |")
print("|---|" + "---:|" * (len(a.values) + 2))
tot = n = 0
for t in TAKES:
    others = [o for o in TAKES if o != t]
    best = min(a.values, key=lambda v: pooled(v, others))
    e = pooled(best, [t])
    frames = sum(f for _, f in res[best][t])
    tot += e * frames
    n += frames
    print(f"| {t} | " + " | ".join(f"{pooled(v, [t]):.2f}" for v in a.values) + f" | {best} | {e:.2f} |")
print(f"| POOLED | " + " | ".join(f"{pooled(v, TAKES):.2f}" for v in a.values) + f" | | {tot / n:.2f} |")
