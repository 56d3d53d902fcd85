"""Prints the volume of Blender's own polygonized surface of a metaball object at every STEP-th frame of the
scene's range (and its last): the evaluated mesh, measured by bmesh. Blender's polygonizer and bmesh share no
code with MetaVol.

    blender -b liquid.blend --python tests/blender/liquid_volumes.py -- OBJECT STEP

Prints "VOLUME K V", K counted from 0 at the first frame.
"""
import sys

import bmesh
import bpy

name, step = sys.argv[sys.argv.index("--") + 1:][:2]
scene = bpy.context.scene
obj = bpy.data.objects[name]
frames = sorted(set(range(scene.frame_start, scene.frame_end + 1, int(step))) | {scene.frame_end})
for frame in frames:
    scene.frame_set(frame)
    evaluated = obj.evaluated_get(bpy.context.evaluated_depsgraph_get())
    bm = bmesh.new()
    bm.from_mesh(evaluated.to_mesh())
    print(f"VOLUME {frame - scene.frame_start} {bm.calc_volume(signed=False):.9g}")
    bm.free()
    evaluated.to_mesh_clear()
