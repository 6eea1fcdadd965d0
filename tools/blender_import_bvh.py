"""Imports a BVH file with Blender's own importer and reports what Blender made.

Usage: blender -b --factory-startup --python tools/blender_import_bvh.py -- IN.bvh OUT.json [FRAME ...]

OUT.json: {"bones": [names in armature order], "frame_range": [first, last],
"frames": {"F": {"bone": [x, y, z], ...}}} with each pose bone's head in world
space for the requested Blender frames (1-based; default: the first and the last),
converted back to the file's axes (BVH y up: Blender imports with forward -Z, up
Y, so file (x, y, z) = Blender (x, z, -y)). Exits non-zero when the import fails.
Used by tests/tst_blender_import.cpp; also a quick check for any BVH we write.
"""
import builtins
import json
import sys

import bpy
import io_anim_bvh.import_bvh as importer

argv = sys.argv[sys.argv.index("--") + 1:]
path, out = argv[0], argv[1]
wanted = [int(f) for f in argv[2:]]

# Debian 12's Blender 3.4.1 runs on Python 3.11, which removed open(..., 'rU'), and
# its importer still asks for it (a packaging bug): map that mode to 'r'. The
# importer's parsing is untouched.
importer.open = lambda file, mode="r", *a, **k: builtins.open(file, mode.replace("U", ""), *a, **k)

try:
    result = bpy.ops.import_anim.bvh(filepath=path, global_scale=1.0, frame_start=1, use_fps_scale=False,
                                     rotate_mode="NATIVE", axis_forward="-Z", axis_up="Y")
except Exception as e:  # the importer raises on a file it cannot parse
    print(f"blender_import_bvh: {path}: {e}", file=sys.stderr)
    sys.exit(2)
if "FINISHED" not in result:
    print(f"blender_import_bvh: {path}: import returned {result}", file=sys.stderr)
    sys.exit(2)

obj = bpy.context.selected_objects[0]
action = obj.animation_data.action
first, last = (int(round(v)) for v in action.frame_range)
report = {"bones": [b.name for b in obj.data.bones], "frame_range": [first, last], "frames": {}}
scene = bpy.context.scene
for f in wanted or [first, last]:
    scene.frame_set(f)
    m = obj.matrix_world
    heads = {}
    for pb in obj.pose.bones:
        h = m @ pb.head
        heads[pb.name] = [h.x, h.z, -h.y]
    report["frames"][str(f)] = heads
with open(out, "w") as fh:
    json.dump(report, fh)
