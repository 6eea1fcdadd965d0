#!/usr/bin/env python3
"""Prints the held-out accuracy tables of docs/accuracy.md as markdown.

Usage: tools/eval_tables.py [--cli build/ci/app/kinegraph-cli] [--mocap ../shared/data/mocap]
Runs `kinegraph-cli eval` for every (graph, take, frames, baseline, effectors) row
below and prints mean position errors in cm. The splits (which takes trained which
set) are in docs/accuracy.md; nothing here is tuned to the held-out takes.
"""
import argparse, json, os, subprocess, sys, tempfile

ap = argparse.ArgumentParser()
ap.add_argument("--cli", default="build/ci/app/kinegraph-cli")
ap.add_argument("--mocap", default="../shared/data/mocap")
a = ap.parse_args()

JOINTS = ["left_elbow", "right_elbow", "left_knee", "right_knee", "left_wrist", "right_wrist", "left_ankle", "right_ankle"]
SHORT = ["L elbow", "R elbow", "L knee", "R knee", "L wrist", "R wrist", "L ankle", "R ankle"]

def ev(graph, take, baseline, effectors, extra):
    with tempfile.TemporaryDirectory() as d:
        out = os.path.join(d, "e.json")
        cmd = [a.cli, "eval", f"examples/graphs/{graph}", "--mocap", os.path.join(a.mocap, take),
               "--baseline", baseline, "--effectors", effectors, "--json", out, "--quiet"] + extra
        r = subprocess.run(cmd, capture_output=True, text=True)
        if r.returncode != 0:
            sys.exit(f"failed: {' '.join(cmd)}\n{r.stderr}")
        with open(out) as f:
            return json.load(f)

def table(title, take, extra, rows):
    print(f"\n### {title}\n")
    print(f"`kinegraph-cli eval examples/graphs/GRAPH --mocap {take} {' '.join(extra)} --baseline B --effectors E`"
          " (cells: mean error, cm)\n")
    print("| graph | effectors | swivel | " + " | ".join(SHORT) + " | frames |")
    print("|---|---|---|" + "---:|" * (len(SHORT) + 1))
    for graph, eff, base in rows:
        d = ev(graph, take, base, eff, extra)
        j = d["joints"]
        label = base if base != "none" else ("paper Table 3" if graph in ("sword-paper.kgraph", "bat-paper.kgraph") else "fitted set")
        print(f"| {graph} | {eff} | {label} | " + " | ".join(f"{j[k]['mean_cm']:.1f}" for k in JOINTS)
              + f" | {d['frames']} |")

def rows(fitted, paper, effectors=("mocap", "pipeline"), baselines=("none", "constant", "heuristic", "oracle")):
    out = []
    for eff in effectors:
        out.append((paper, eff, "none"))
        out += [(fitted, eff, b) for b in baselines]
    return out

table("Sword set on 02_08 (held out: neither group trained on it)", "02_08_iclone.bvh", [],
      rows("sword-fitted.kgraph", "sword-paper.kgraph"))
table("Sword set on 02_07 (arms trained on it; legs held out)", "02_07_iclone.bvh", [],
      rows("sword-fitted.kgraph", "sword-paper.kgraph", effectors=("mocap",), baselines=("none", "constant", "heuristic")))
table("Bat set on 124_08 frames 393-785 (held out: the arms trained on frames 0-392)", "124_08.amc",
      ["--frames-from", "393"], rows("bat-fitted.kgraph", "bat-paper.kgraph"))
for take in ["07_02_iclone.bvh", "13_32.bvh", "13_42.bvh"]:
    table(f"The sword set's legs on {take} (held out, all frames)", take, ["--frames", "all"],
          rows("sword-fitted.kgraph", "sword-paper.kgraph", effectors=("mocap",), baselines=("none", "constant", "heuristic")))
