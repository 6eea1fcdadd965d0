#!/usr/bin/env python3
"""Prints the leave-one-take-out section of docs/accuracy.md as markdown.

Usage: tools/cv_tables.py [--cli build/ci/app/kinegraph-cli] [--mocap ../shared/data/mocap]
Runs `kinegraph-cli eval --cv` over every take in the shared mocap folder for each
set-up below (three trackers with mocap and with pipeline effectors; five trackers,
foot sensors, with pipeline effectors) and prints, per set-up, the mean error per
take and pooled for elbows (two-handed frames), knees and ankles (all frames), the
pooled p95 and jitter, the issue's targets checked against the constant baseline,
and what the learned estimator chose in each fold. Every fit and choice is made on
the training folds (the other takes) only.
"""
import os, sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from cv_common import parse_args, run_cv

a = parse_args()
SETUPS = [
    ("Three trackers, mocap effectors (the swivel alone)", "sword.kgraph", "mocap",
     "constant,heuristic,paper,learned,smoothed", []),
    ("Three trackers, pipeline effectors (the grip and the foot lock place hands and feet)", "sword.kgraph", "pipeline",
     "constant,heuristic,paper,learned", []),
    ("Five trackers (foot sensors), pipeline effectors", "sword-foot-sensors.kgraph", "pipeline",
     "constant,heuristic,graph,learned", ["--learned", "foot_heading=frame"]),
]
NAMES = {"constant": "constant", "heuristic": "pole (heuristic)", "paper": "paper, refitted", "learned": "learned",
         "smoothed": "learned + One-Euro", "graph": "pole, foot frames"}

def run(graph, effectors, estimators, extra):
    return run_cv(a, graph, effectors, estimators, extra)

def cell(c, joint):
    v = c[joint]["mean_cm"]
    return "-" if v is None or c[joint]["frames"] == 0 else f"{v:.2f}"

def pair_table(d, ests, left, right, title):
    print(f"\n{title} (cells: left / right, mean cm; POOLED over every take's frames)\n")
    print("| take | " + " | ".join(NAMES[e] for e in ests) + " |")
    print("|---|" + "---:|" * len(ests))
    for t in d["takes"] + ["POOLED"]:
        cells = []
        for e in ests:
            c = d["estimators"][e]["pooled"] if t == "POOLED" else d["estimators"][e]["takes"][t]
            cells.append(f"{cell(c, left)} / {cell(c, right)}")
        if all(x == "- / -" for x in cells):
            continue
        print(f"| {t} | " + " | ".join(cells) + " |")

def pooled_table(d, ests, joints):
    print("\nPooled p95 (cm) and jitter (mm/frame², the reconstruction's minus the truth's):\n")
    print("| estimator | " + " | ".join(f"{j} p95 / jitter" for j in joints) + " |")
    print("|---|" + "---:|" * len(joints))
    for e in ests:
        p = d["estimators"][e]["pooled"]
        print(f"| {NAMES[e]} | " + " | ".join(
            "-" if p[j]["p95_cm"] is None else f"{p[j]['p95_cm']:.1f} / {p[j]['jitter_mm']:.2f}" for j in joints) + " |")

def targets(d, ests, joints, reference=None):
    ref = reference or d
    print("\nAgainst the constant baseline" + (" with mocap effectors" if reference else "")
          + ": worst take (ratio, take) and pooled ratio; the issue's bar is worst <= 1.10 and pooled <= 0.90:\n")
    print("| estimator | " + " | ".join(joints) + " |")
    print("|---|" + "---|" * len(joints))
    for e in ests:
        if e == "constant" and not reference:
            continue
        cells = []
        for j in joints:
            worst, where = 0.0, "-"
            for t in d["takes"]:
                v, b = d["estimators"][e]["takes"][t][j]["mean_cm"], ref["estimators"]["constant"]["takes"][t][j]["mean_cm"]
                if v is None or b is None or b <= 0:
                    continue
                if v / b > worst:
                    worst, where = v / b, t
            pv, pb = d["estimators"][e]["pooled"][j]["mean_cm"], ref["estimators"]["constant"]["pooled"][j]["mean_cm"]
            cells.append(f"worst {worst:.2f} ({where}), pooled {pv / pb:.2f}")
        print(f"| {NAMES[e]} | " + " | ".join(cells) + " |")

def chosen(rep):
    c = rep["chosen"]
    if "members" in rep:
        best = c.split("best alone: ", 1)[1].rstrip(")")
        c = f"mean of {len(rep['members'])} (best alone: {best})"
    rule = rep.get("rule", "")
    return f"{rule[6:]}: {c}" if rule.startswith("auto: ") else c

def choices(d):
    print("\nWhat the learned estimator chose per fold (on the other seven takes: the rule, then the candidate; "
          "`eval --cv --json` has every rule's and every candidate's inner-fold scores and the members of each "
          "mean):\n")
    print("| held out | arms | legs |")
    print("|---|---|---|")
    for f in d["folds"]:
        L = f["learned"]
        print(f"| {f['held_out']} | {chosen(L['left_arm'])} | {chosen(L['left_leg'])} |")

RULES = [("separate sides, best alone", ["--learned-rule", "separate-best"]),
         ("mirrored sides, best alone", ["--learned-rule", "mirrored-best"]),
         ("mirrored sides, mean of the close", ["--learned-rule", "mirrored-mean"]),
         ("auto: chosen per fold (default)", [])]

def rules_table():
    print("\n### How the learned model is fitted: the three rules, three trackers, mocap effectors\n")
    print("`kinegraph-cli eval --cv examples/graphs/sword.kgraph --effectors mocap --estimators constant,learned "
          "[--learned-rule separate-best|mirrored-best|mirrored-mean]` over the eight takes. "
          "Knees, all frames (cells: left / right, mean cm); the elbows are the constant under every rule "
          "(no rule lets an arm candidate through with two training takes holding the tool).\n")
    runs = [run("sword.kgraph", "mocap", "constant,learned", extra)[0] for _, extra in RULES]
    print("| take | constant | " + " | ".join(n for n, _ in RULES) + " |")
    print("|---|---:|" + "---:|" * len(RULES))
    for t in runs[0]["takes"] + ["POOLED"]:
        def pick(d, e):
            return d["estimators"][e]["pooled"] if t == "POOLED" else d["estimators"][e]["takes"][t]
        c = pick(runs[0], "constant")
        print(f"| {t} | {cell(c, 'left_knee')} / {cell(c, 'right_knee')} | "
              + " | ".join(f"{cell(pick(d, 'learned'), 'left_knee')} / {cell(pick(d, 'learned'), 'right_knee')}" for d in runs) + " |")
    cells = []
    for d in runs:
        parts = []
        for j in ("left_knee", "right_knee"):
            worst = max(d["estimators"]["learned"]["takes"][t][j]["mean_cm"] / d["estimators"]["constant"]["takes"][t][j]["mean_cm"]
                        for t in d["takes"])
            pooled = d["estimators"]["learned"]["pooled"][j]["mean_cm"] / d["estimators"]["constant"]["pooled"][j]["mean_cm"]
            parts.append(f"{worst:.2f} / {pooled:.2f}")
        cells.append(" ; ".join(parts))
    print("| worst / pooled ratio (L ; R) | | " + " | ".join(cells) + " |")

rules_table()
mocap_ref = None
for title, graph, eff, ests, extra in SETUPS:
    d, cmd = run(graph, eff, ests, extra)
    el = ests.split(",")
    print(f"\n### {title}\n")
    args = [x for i, x in enumerate(cmd[1:]) if x not in ("--quiet", "--json") and cmd[i] != "--json"]
    shown = " ".join(os.path.basename(x) if x.startswith(a.mocap) else x for x in args)
    print(f"`kinegraph-cli {shown}`")
    if eff == "mocap" or graph == "sword.kgraph":
        pair_table(d, el, "left_elbow", "right_elbow", "Elbows, two-handed frames")
    pair_table(d, el, "left_knee", "right_knee", "Knees, all frames")
    if eff == "pipeline":
        pair_table(d, el, "left_ankle", "right_ankle", "Ankles, all frames")
    joints = ["left_elbow", "right_elbow", "left_knee", "right_knee"] + (["left_ankle", "right_ankle"] if eff == "pipeline" else [])
    pooled_table(d, el, joints)
    targets(d, el, ["left_elbow", "right_elbow", "left_knee", "right_knee"] if graph == "sword.kgraph" else ["left_knee", "right_knee"])
    if eff == "mocap":
        mocap_ref = d
    if graph != "sword.kgraph" and mocap_ref:
        targets(d, el, ["left_knee", "right_knee"], reference=mocap_ref)
    if "learned" in el:
        choices(d)
