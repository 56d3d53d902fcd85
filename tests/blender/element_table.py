"""Prints every element's world radius and stiffness at every frame of the scene, one line each:
ELEMENT frame index radius stiffness (radius in world units: the element's times the object's scale).
With several objects, each line ends with the object's name.

    blender -b FILE.blend --python tests/blender/element_table.py -- OBJECT [OBJECT ...]
"""
import sys

import bpy

names = sys.argv[sys.argv.index("--") + 1:]
scene = bpy.context.scene
for frame in range(scene.frame_start, scene.frame_end + 1):
    scene.frame_set(frame)
    for name in names:
        obj = bpy.data.objects[name]
        scale = obj.matrix_world.to_scale()[0]
        tail = f" {name}" if len(names) > 1 else ""
        for i, e in enumerate(obj.data.elements):
            print(f"ELEMENT {frame} {i} {e.radius * scale!r} {e.stiffness!r}{tail}")
