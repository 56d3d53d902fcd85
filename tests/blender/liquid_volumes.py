"""Measures, with Blender's own metaball surface, the liquid scenes that tests/blender/liquid.py wrote: for
each sampled frame, a metaball object with one element per ball (radius R, stiffness q, the scene's threshold),
polygonized at RESOLUTION and measured by bmesh. Blender's polygonizer and bmesh share no code with MetaVol.

    blender -b --factory-startup --python tests/blender/liquid_volumes.py -- WORK_DIR KIND RESOLUTION

Prints "VOLUME K V" per sampled frame K of WORK_DIR/KIND_K.json.
"""
import json
import os
import sys

import bmesh
import bpy

work, kind, resolution = sys.argv[sys.argv.index("--") + 1:][:3]
report = json.load(open(os.path.join(work, "liquid.json")))
bpy.ops.wm.read_factory_settings(use_empty=True)
data = bpy.data.metaballs.new("Liquid")
data.threshold = report["threshold"]
data.resolution = data.render_resolution = float(resolution)
obj = bpy.data.objects.new("Liquid", data)
bpy.context.scene.collection.objects.link(obj)
for _ in range(report["particles"]):
    data.elements.new(type="BALL")
for k in report["sampled"]:
    scene = json.load(open(os.path.join(work, f"{kind}_{k}.json")))
    for element, ball in zip(data.elements, scene["balls"]):
        element.co, element.radius, element.stiffness = ball["center"], ball["radius"], ball["density"]
    evaluated = obj.evaluated_get(bpy.context.evaluated_depsgraph_get())
    bm = bmesh.new()
    bm.from_mesh(evaluated.to_mesh())
    print(f"VOLUME {k} {bm.calc_volume(signed=False):.9g}")
    bm.free()
    evaluated.to_mesh_clear()
