"""Prints every element's world radius and stiffness at every frame of the scene, one line each:
ELEMENT frame index radius stiffness (radius in world units: the element's times the object's scale).

    blender -b FILE.blend --python tests/blender/element_table.py -- OBJECT
"""
import sys

import bpy

obj = bpy.data.objects[sys.argv[sys.argv.index("--") + 1]]
scene = bpy.context.scene
for frame in range(scene.frame_start, scene.frame_end + 1):
    scene.frame_set(frame)
    scale = obj.matrix_world.to_scale()[0]
    for i, e in enumerate(obj.data.elements):
        print(f"ELEMENT {frame} {i} {e.radius * scale!r} {e.stiffness!r}")
