#!/usr/bin/env python3
"""Moves nodes down within their column so no two node boxes overlap in the editor.

Usage: tools/pack_layout.py CLI GRAPH.kgraph...   (CLI: path to kinegraph-cli)
A column is the nodes at the same x. Box heights follow ui/canvas/node_geometry.cpp:
header 24 + type line 16 + 17 per port row (the larger of inputs and outputs) + 6.
Writes the files in place; run `kinegraph-cli format` on them afterwards for the
canonical form the editor saves.
"""
import json, subprocess, sys

GAP = 24


def port_rows(cli):
    out = subprocess.run([cli, "nodes", "--verbose"], capture_output=True, text=True, check=True).stdout
    rows, current, ins, outs = {}, None, 0, 0
    for line in out.splitlines():
        if not line.startswith(" "):
            if current:
                rows[current] = max(ins, outs)
            current, ins, outs = line.split()[0], 0, 0
        elif line.strip().startswith("in "):
            ins += 1
        elif line.strip().startswith("out "):
            outs += 1
    if current:
        rows[current] = max(ins, outs)
    return rows


def height(rows):
    return 24 + 16 + max(rows, 1) * 17 + 6


def pack(path, rows):
    with open(path) as f:
        g = json.load(f)
    types = {str(n["id"]): n["type"] for n in g["nodes"]}
    pos = g.get("layout", {}).get("nodes", {})
    columns = {}
    for nid, (x, y) in pos.items():
        columns.setdefault(x, []).append(nid)
    moved = 0
    for x, ids in columns.items():
        ids.sort(key=lambda i: pos[i][1])
        bottom = None
        for i in ids:
            y = pos[i][1]
            if bottom is not None and y < bottom + GAP:
                pos[i] = [x, bottom + GAP]
                moved += 1
            bottom = pos[i][1] + height(rows.get(types[i], 1))
    with open(path, "w") as f:
        json.dump(g, f, indent=2)
        f.write("\n")
    return moved


def main():
    cli, files = sys.argv[1], sys.argv[2:]
    rows = port_rows(cli)
    for p in files:
        print(f"{p}: {pack(p, rows)} nodes moved")


if __name__ == "__main__":
    main()
