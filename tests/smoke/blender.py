# SPDX-License-Identifier: GPL-3.0-or-later
# Copyright froth authors
# Run inside Blender by tests/smoke/blender: imports a froth PLY frame with
# Blender's own PLY importer and with tutorials/common/blender.py, renders
# it with Cycles on the CPU, and prints one JSON line of what it found.
#
# usage: blender -b --factory-startup -P blender.py -- FILE.ply OUT.png
import json
import os
import sys

import bpy
import numpy as np

here = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(here, "..", "..", "tutorials", "common"))
import blender as froth  # noqa: E402

ply, out = sys.argv[sys.argv.index("--") + 1:][:2]
result = {}

# Blender's importer (io_mesh_ply): faces, and which attributes it kept.
bpy.ops.wm.read_factory_settings(use_empty=True)
bpy.ops.import_mesh.ply(filepath=ply)
mesh = bpy.context.selected_objects[0].data
result["stock_faces"] = len(mesh.polygons)
result["stock_points"] = len(mesh.vertices)
result["stock_attributes"] = sorted(a.name for a in mesh.attributes if not a.name.startswith("."))

# froth's importer: the faces with their bubble ids and film flags.
bpy.ops.wm.read_factory_settings(use_empty=True)
obj = froth.importFrothPly(ply)
mesh = obj.data
values = {}
for name in ("bubble", "other", "film"):
    v = np.empty(len(mesh.polygons), dtype=np.int32)
    mesh.attributes[name].data.foreach_get("value", v)
    values[name] = v
result["faces"] = len(mesh.polygons)
result["films"] = int(values["film"].sum())
result["outer"] = int((values["film"] == 0).sum())
result["bubbles"] = len(set(values["bubble"].tolist()) | set(values["other"][values["other"] >= 0].tolist()))
result["films_have_two_bubbles"] = bool(np.all((values["other"] >= 0) == (values["film"] == 1)))
result["materials"] = [m.name for m in mesh.materials]

# A small Cycles picture on the CPU.
froth.frame(obj, (200, 150), 8)
bpy.context.scene.render.filepath = os.path.abspath(out)
bpy.ops.render.render(write_still=True)
result["render"] = out
print("froth-blender " + json.dumps(result))
