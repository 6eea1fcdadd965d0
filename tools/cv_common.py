"""Shared by the leave-one-take-out table scripts (cv_tables.py, shoe_sensor_table.py):
their command line (--cli, --mocap), the eight shared takes, and one `eval --cv` run."""
import argparse, json, os, subprocess, sys, tempfile

TAKES = ["02_06_iclone.bvh", "02_07_iclone.bvh", "02_08_iclone.bvh", "06_10_iclone.bvh", "07_02_iclone.bvh",
         "13_32.bvh", "13_42.bvh", "124_08.amc"]

def parse_args():
    ap = argparse.ArgumentParser()
    ap.add_argument("--cli", default="build/ci/app/kinegraph-cli")
    ap.add_argument("--mocap", default="../shared/data/mocap")
    return ap.parse_args()

def run_cv(a, graph, effectors, estimators, extra):
    """kinegraph-cli eval --cv examples/graphs/GRAPH over the eight takes; (the JSON, the command)."""
    with tempfile.TemporaryDirectory() as d:
        out = os.path.join(d, "cv.json")
        cmd = [a.cli, "eval", "--cv", f"examples/graphs/{graph}", "--effectors", effectors, "--estimators", estimators,
               "--json", out, "--quiet"] + extra
        for t in TAKES:
            cmd += ["--mocap", os.path.join(a.mocap, t)]
        r = subprocess.run(cmd, capture_output=True, text=True)
        if r.returncode != 0:
            sys.exit(f"failed: {' '.join(cmd)}\n{r.stderr}")
        with open(out) as f:
            return json.load(f), cmd
