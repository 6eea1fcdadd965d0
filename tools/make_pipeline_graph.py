#!/usr/bin/env python3
"""Writes a complete paper pipeline graph (.kgraph) for a take.

Usage: tools/make_pipeline_graph.py OUT.kgraph --take REL.csv [--body REL.json]
       [--regressions REL.json | --paper] [--golf] [--training] [--truth] [--bvh REL.bvh] [--comment TEXT]
       [--foot-sensors] [--swivel regression|pole|learned] [--swivel-param NAME=VALUE ...]
--foot-sensors feeds the take's left_ankle / right_ankle trackers (a tracker on
each shoe; converted mocap takes have them at the ankle joints) to body.foot_lock's
foot sensor inputs. The foot lock's left/right_foot_frame outputs always drive the
swivel node's frame inputs (body.pole_swivel reads them with foot_heading=frame).
--swivel pole makes the swivel node a body.pole_swivel (no regressions), --swivel
learned a body.learned_swivel (its model: --swivel-param model=REL.json), instead of
a body.regression_swivel; --swivel-param sets one of its parameters (repeatable;
numbers are written as numbers, true/false as booleans).
--truth adds body.truth_pose on the take's joint trackers, drawn by the viewport as
the translucent ghost (converted mocap takes have them; the synthetic golf swing not).
--bvh adds a body.bvh_writer on the pose, disabled: enable it with
--set bvh.enabled=true (and --set bvh.file=OUT.bvh) to record the run.
--training adds what a fitting session watches (a take with elbow and knee
trackers): the measured UA of each limb (body.swivel_measure on the elbow/knee
trackers, against the grip point / planted foot as kinegraph-cli fit does: the
targets), the regression variables (body.regression_inputs), and saved probes on
the targets, the set's prediction (the fit), the variables and the states.
Paths are relative to the graph's folder (Kinegraph resolves file parameters so).
The swivel node gets the IK's effector targets and the body besides its states
and segments: every swivel estimator has the same ports (body.pole_swivel reads
those), so the editor's Replace with... swaps them with all wires kept.
The file is written in the canonical form the editor saves (graphToJson, as
`kinegraph-cli format` writes it), so opening and saving it changes nothing.
The example graphs in examples/graphs/ were written with it, then spaced with
tools/pack_layout.py (no two boxes overlap in the editor); edit them in the
editor or by hand as you like afterwards.
"""
import argparse, json

ap = argparse.ArgumentParser()
ap.add_argument("out")
ap.add_argument("--take", required=True)
ap.add_argument("--body", default="")
ap.add_argument("--regressions", default="")
ap.add_argument("--golf", action="store_true", help="swing-phase (acceleration) classifier for the arms")
ap.add_argument("--training", action="store_true", help="add fitting targets, variables and probes")
ap.add_argument("--bvh", default="", help="add a disabled body.bvh_writer writing this file")
ap.add_argument("--comment", default="")
ap.add_argument("--truth", action="store_true", help="add body.truth_pose (the viewport's ghost): the take has all joint trackers")
ap.add_argument("--foot-sensors", action="store_true", help="the take's left_ankle / right_ankle trackers feed the foot lock")
ap.add_argument("--swivel", choices=["regression", "pole", "learned"], default="regression", help="the swivel estimator")
ap.add_argument("--swivel-param", action="append", default=[], metavar="NAME=VALUE", help="a swivel node parameter")
a = ap.parse_args()

def param_value(text):
    if text in ("true", "false"):
        return text == "true"
    for conv in (int, float):
        try:
            return conv(text)
        except ValueError:
            pass
    return text

nodes, links, pos = [], [], {}
def node(name, type_, x, y, **params):
    nid = len(nodes) + 1
    n = {"id": nid, "type": type_, "name": name}
    if params:
        n["params"] = params
    nodes.append(n)
    pos[str(nid)] = [x, y]
    return nid
def link(a_, ap_, b_, bp_):
    links.append({"from": {"node": a_, "port": ap_}, "to": {"node": b_, "port": bp_}})

take = node("take", "source.take", 0, 0, file=a.take)
body = node("performer", "body.performer", 0, 320, **({"file": a.body} if a.body else {}))
seg = {}
for i, s in enumerate(["shoulder", "waist", "tool"]):
    seg[s] = node(s, "body.segment", 240, i * 110, segment=s)
    link(take, s, seg[s], "tracker"); link(body, "body", seg[s], "body")
grip = node("grip", "body.tool_grip", 480, 220); link(seg["tool"], "segment", grip, "tool"); link(body, "body", grip, "body")
feet = node("feet", "body.foot_lock", 480, 340); link(seg["waist"], "segment", feet, "waist"); link(body, "body", feet, "body")
if a.foot_sensors:
    for t in ["left_ankle", "right_ankle"]:
        link(take, t, feet, t)
if a.golf:
    upper = node("swing_phase", "body.swing_phase", 480, -120)
    link(seg["tool"], "segment", upper, "tool"); link(body, "body", upper, "body")
else:
    upper = node("upper_state", "body.yaw_state", 480, -120); link(seg["shoulder"], "segment", upper, "segment")
if a.golf:
    lower = upper   # golf: one swing phase drives arms and legs (METHOD.md, golf)
else:
    lower = node("lower_state", "body.yaw_state", 480, 0); link(seg["waist"], "segment", lower, "segment")
if a.swivel == "pole":
    rp, sw_type = {}, "body.pole_swivel"
elif a.swivel == "learned":
    rp, sw_type = {}, "body.learned_swivel"   # its model: --swivel-param model=REL.json
else:
    rp, sw_type = ({"source": "file", "file": a.regressions} if a.regressions else {"source": "paper"}), "body.regression_swivel"
for kv in a.swivel_param:
    k, _, v = kv.partition("=")
    rp[k] = param_value(v)
sw = node("swivel", sw_type, 720, -60, **rp)
link(upper, "state", sw, "upper_state"); link(upper, "travel", sw, "upper_travel")
link(lower, "state", sw, "lower_state"); link(lower, "travel", sw, "lower_travel")
for s in ["shoulder", "waist", "tool"]:
    link(seg[s], "segment", sw, s)
# The IK's targets and the body (below), which the other swivel estimators read.
for t in ["left_hand", "right_hand"]:
    link(grip, t, sw, t)
for t in ["left_foot", "right_foot", "left_foot_frame", "right_foot_frame"]:
    link(feet, t, sw, t)
link(body, "body", sw, "body")
ik = {}
for i, limb in enumerate(["left_arm", "right_arm", "left_leg", "right_leg"]):
    ik[limb] = node("ik_" + limb, "body.two_bone_ik", 960, i * 120, limb=limb)
    link(seg["shoulder" if "arm" in limb else "waist"], "segment", ik[limb], "segment")
    target = {"left_arm": (grip, "left_hand"), "right_arm": (grip, "right_hand"),
              "left_leg": (feet, "left_foot"), "right_leg": (feet, "right_foot")}[limb]
    link(target[0], target[1], ik[limb], "target"); link(sw, limb, ik[limb], "ua"); link(body, "body", ik[limb], "body")
pose = node("pose", "body.pose", 1200, 120)
link(seg["waist"], "segment", pose, "waist"); link(seg["shoulder"], "segment", pose, "chest"); link(seg["tool"], "segment", pose, "tool")
for limb, (m, e) in {"left_arm": ("left_elbow", "left_wrist"), "right_arm": ("right_elbow", "right_wrist"),
                     "left_leg": ("left_knee", "left_ankle"), "right_leg": ("right_knee", "right_ankle")}.items():
    link(ik[limb], "mid", pose, m); link(ik[limb], "end", pose, e)
link(body, "body", pose, "body")
render = node("render", "body.skeleton_render", 1440, 120); link(pose, "pose", render, "pose")
# What the viewport draws besides the pose: trackers, planted feet, IK targets and
# their reached flags, the states; and the mocap truth (the ghost) when the take has
# joint trackers on every joint (converted mocap; not the synthetic golf swing).
for t in ["shoulder", "waist", "tool"]:
    link(take, t, render, t + "_tracker")
link(feet, "left_planted", render, "left_planted"); link(feet, "right_planted", render, "right_planted")
for limb, (src, port) in {"left_arm": (grip, "left_hand"), "right_arm": (grip, "right_hand"),
                          "left_leg": (feet, "left_foot"), "right_leg": (feet, "right_foot")}.items():
    link(src, port, render, limb + "_target"); link(ik[limb], "reached", render, limb + "_reached")
if a.golf:
    link(upper, "state", render, "phase")
else:
    link(upper, "state", render, "upper_state"); link(lower, "state", render, "lower_state")
if a.truth:
    truth = node("truth", "body.truth_pose", 1200, 540)
    link(seg["waist"], "segment", truth, "waist"); link(seg["shoulder"], "segment", truth, "chest")
    link(seg["tool"], "segment", truth, "tool"); link(body, "body", truth, "body")
    for j in ["left_shoulder", "left_elbow", "left_wrist", "right_shoulder", "right_elbow", "right_wrist",
              "left_hip", "left_knee", "left_ankle", "right_hip", "right_knee", "right_ankle"]:
        link(take, j, truth, j)
    link(truth, "pose", render, "ghost")
if a.bvh:
    bvh = node("bvh", "body.bvh_writer", 1440, 240, file=a.bvh, enabled=False)
    link(pose, "pose", bvh, "pose"); link(body, "body", bvh, "body")

probes = []
if a.training:
    inputs = node("inputs", "body.regression_inputs", 720, -300)
    for s_ in ["shoulder", "waist", "tool"]:
        link(seg[s_], "segment", inputs, s_)
    mids = {"left_arm": "left_elbow", "right_arm": "right_elbow", "left_leg": "left_knee", "right_leg": "right_knee"}
    ends = {"left_arm": (grip, "left_hand"), "right_arm": (grip, "right_hand"),
            "left_leg": (feet, "left_foot"), "right_leg": (feet, "right_foot")}
    for i, (limb, mid) in enumerate(mids.items()):
        sp = node("mid_" + limb, "tracker.split", 960, 520 + i * 110)
        link(take, mid, sp, "sample")
        m = node("target_" + limb, "body.swivel_measure", 1200, 520 + i * 110, limb=limb)
        link(seg["shoulder" if "arm" in limb else "waist"], "segment", m, "segment")
        link(sp, "position", m, "mid"); link(ends[limb][0], ends[limb][1], m, "end"); link(body, "body", m, "body")
        probes += [{"node": m, "port": "ua"}, {"node": sw, "port": limb}]
    for v in (["tool_ty", "waist_ry"] if a.golf else ["tool_ty", "shoulder_ry", "waist_ty", "waist_ry"]):
        probes.append({"node": inputs, "port": v})
    probes += [{"node": upper, "port": "state"}, {"node": upper, "port": "travel"}]
    if lower != upper:
        probes += [{"node": lower, "port": "state"}, {"node": lower, "port": "travel"}]

comments = [{"text": a.comment, "rect": [-20, -220, 1500, 60]}] if a.comment else []
doc = {"format": "kinegraph-graph", "version": 1, "nodes": nodes, "links": links,
       "layout": {"nodes": pos, "comments": comments, **({"probes": probes} if probes else {})}}

def qt_json(v, level=0):
    """v as Qt's QJsonDocument::Indented writes it (graphToJson): 4 spaces a level,
    object keys sorted, an empty array or object over two lines, integral numbers
    without a fraction, text as UTF-8 with only quotes, backslashes and control
    characters escaped."""
    pad, inner = "    " * level, "    " * (level + 1)
    if isinstance(v, dict):
        items = [inner + json.dumps(k, ensure_ascii=False) + ": " + qt_json(v[k], level + 1) for k in sorted(v)]
        return "{\n" + "".join(i + ",\n" for i in items[:-1]) + (items[-1] + "\n" if items else "") + pad + "}"
    if isinstance(v, (list, tuple)):
        items = [inner + qt_json(x, level + 1) for x in v]
        return "[\n" + "".join(i + ",\n" for i in items[:-1]) + (items[-1] + "\n" if items else "") + pad + "]"
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, float) and v.is_integer() and abs(v) < 2**53:
        return str(int(v))
    if isinstance(v, (int, float)):
        return repr(v)
    return json.dumps(v, ensure_ascii=False)

with open(a.out, "w", encoding="utf-8") as f:
    f.write(qt_json(doc) + "\n")
