#!/usr/bin/env python3
"""Prints the shoe-sensor table of docs/accuracy.md as markdown.

Usage: tools/shoe_sensor_table.py [--cli build/ci/app/kinegraph-cli] [--mocap ../shared/data/mocap]
Five trackers (a foot sensor per shoe), pipeline effectors, leave-one-take-out over
the eight shared takes (`eval --cv`, estimators: the graph's own pole on the foot
frames, and the learned one refitted per fold), for each way the foot sensor is worn
and its offset set (body.foot_lock's sensor_calibration and sensor_offset; the virtual
sensors put on the shoes by --shoe-sensor). Pooled mean error, cm, left / right.
"""
import os, sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from cv_common import parse_args, run_cv

a = parse_args()

MOUNT = "0,0.04,0.10"   # on the laces: 10 cm toward the toe, 4 cm up from the ankle joint
ROWS = [
    ("on the ankle joint (the virtual default)", "none", "0", []),
    ("on the shoe", "none", "0 (not measured)", ["--shoe-sensor", MOUNT]),
    ("on the shoe", "none", "0,-0.04,-0.10 (all of it measured)", ["--shoe-sensor", MOUNT, "--set", "feet.sensor_offset=0,-0.04,-0.10"]),
    ("on the shoe", "floor", "0", ["--shoe-sensor", MOUNT, "--set", "feet.sensor_calibration=floor"]),
    ("on the shoe", "floor", "0,0,-0.10 (the forward lever measured)",
     ["--shoe-sensor", MOUNT, "--set", "feet.sensor_calibration=floor", "--set", "feet.sensor_offset=0,0,-0.10"]),
    ("on the shoe", "floor", "0,0,-0.08 (the lever 2 cm short)",
     ["--shoe-sensor", MOUNT, "--set", "feet.sensor_calibration=floor", "--set", "feet.sensor_offset=0,0,-0.08"]),
    ("on the shoe", "stance", "- (the body's stance; here the take's own, measured from the truth)",
     ["--shoe-sensor", MOUNT, "--set", "feet.sensor_calibration=stance"]),
]

def run(extra):
    return run_cv(a, "sword-foot-sensors.kgraph", "pipeline", "graph,learned",
                  ["--trackers", "shoulder,waist,tool,left_ankle,right_ankle", "--learned", "foot_heading=frame"] + extra)[0]

def pair(p, l, r):
    return f"{p[l]['mean_cm']:.2f} / {p[r]['mean_cm']:.2f}"

print(f"\n`kinegraph-cli eval --cv examples/graphs/sword-foot-sensors.kgraph --effectors pipeline --trackers "
      f"shoulder,waist,tool,left_ankle,right_ankle --estimators graph,learned --learned foot_heading=frame "
      f"[--shoe-sensor {MOUNT}] [--set feet.sensor_calibration=MODE] [--set feet.sensor_offset=X,Y,Z] --mocap ...` "
      f"(the eight takes; pooled mean, cm, left / right):\n")
print("| sensor | sensor_calibration | sensor_offset (m) | ankles | knees, pole on foot frames | knees, learned |")
print("|---|---|---|---:|---:|---:|")
for where, mode, offset, extra in ROWS:
    d = run(extra)
    g, l = d["estimators"]["graph"]["pooled"], d["estimators"]["learned"]["pooled"]
    print(f"| {where} | {mode} | {offset} | {pair(g, 'left_ankle', 'right_ankle')} | "
          f"{pair(g, 'left_knee', 'right_knee')} | {pair(l, 'left_knee', 'right_knee')} |")
