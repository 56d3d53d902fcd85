"""Prints, one per line, the volume of Blender's own polygonized surface of an object at every frame of the
scene: the evaluated mesh, measured by bmesh (signed tetrahedra from the origin, exact for a closed mesh).

    blender -b FILE.blend --python tests/blender/mesh_volumes.py -- OBJECT
"""
import sys

import bmesh
import bpy

name = sys.argv[sys.argv.index("--") + 1]
scene = bpy.context.scene
obj = bpy.data.objects[name]
for frame in range(scene.frame_start, scene.frame_end + 1):
    scene.frame_set(frame)
    evaluated = obj.evaluated_get(bpy.context.evaluated_depsgraph_get())
    mesh = evaluated.to_mesh()
    bm = bmesh.new()
    bm.from_mesh(mesh)
    bm.transform(obj.matrix_world)
    print(f"VOLUME {frame} {bm.calc_volume(signed=False):.9g}")
    bm.free()
    evaluated.to_mesh_clear()
