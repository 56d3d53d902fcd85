"""Per frame of the scene, the volume of Blender's own surface of a family (its basis object's evaluated mesh,
world space, bmesh), and with --scene, the largest |F - T| / T of the exported scene's field at its vertices
(tests/blender/v3_field.py), one line each:

    VOLUME frame volume
    FIELD frame max_rel_error vertices

    blender -b FILE.blend --python tests/blender/frame_check.py -- OBJECT [--scene SCENE.json]
"""
import json
import os
import sys

sys.path.append("/usr/lib/python3/dist-packages")  # Debian's numpy, for Blender's Python
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))

import bmesh  # noqa: E402
import bpy  # noqa: E402
import numpy as np  # noqa: E402

import v3_field  # noqa: E402

args = sys.argv[sys.argv.index("--") + 1:]
obj = bpy.data.objects[args[0]]
document = json.load(open(args[2])) if len(args) > 2 and args[1] == "--scene" else None
scene = bpy.context.scene
for frame in range(scene.frame_start, scene.frame_end + 1):
    scene.frame_set(frame)
    evaluated = obj.evaluated_get(bpy.context.evaluated_depsgraph_get())
    mesh = evaluated.to_mesh()
    if document is not None:
        co = np.empty(3 * len(mesh.vertices))
        mesh.vertices.foreach_get("co", co)
        m = np.array(obj.matrix_world)
        vertices = co.reshape(-1, 3) @ m[:3, :3].T + m[:3, 3]
        t = document["threshold"]
        error = np.abs(v3_field.field(document, vertices, frame - scene.frame_start) - t) / t
        print(f"FIELD {frame} {error.max():.6g} {len(vertices)}")
    bm = bmesh.new()
    bm.from_mesh(mesh)
    bm.transform(obj.matrix_world)
    print(f"VOLUME {frame} {bm.calc_volume(signed=False):.9g}")
    bm.free()
    evaluated.to_mesh_clear()
