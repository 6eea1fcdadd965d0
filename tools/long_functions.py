#!/usr/bin/env python3
"""Lists the longest function definitions in the product's C++ sources (ctags'
start and end lines), longest first: `tools/long_functions.py [N] [DIR...]`.
Default: the top 15 of app/ graph/ nodes/ devices/ body/ fitting/ io/ take/ capture/
mocap/ net/ synthetic/ ui/ runs/ (tests, benches and fuzz targets excluded)."""
import subprocess, sys, os

args = sys.argv[1:]
n = int(args.pop(0)) if args and args[0].isdigit() else 15
dirs = args or [d for d in ["app", "graph", "nodes", "devices", "body", "fitting", "io", "take", "capture",
                            "mocap", "net", "synthetic", "ui", "runs"] if os.path.isdir(d)]
out = subprocess.run(["ctags", "-R", "--languages=C++", "--kinds-C++=f", "--fields=+ne", "-o", "-"] + dirs,
                     capture_output=True, text=True, check=True).stdout
rows = []
for line in out.splitlines():
    parts = line.split("\t")
    name, path = parts[0], parts[1]
    fields = dict(p.split(":", 1) for p in parts[3:] if ":" in p)
    if "line" in fields and "end" in fields:
        scope = fields.get("class", fields.get("namespace", ""))
        rows.append((int(fields["end"]) - int(fields["line"]) + 1, f"{path}:{fields['line']}", (scope + "::" if scope else "") + name))
rows.sort(reverse=True)
for length, where, name in rows[:n]:
    print(f"{length:5d}  {where}  {name}")
