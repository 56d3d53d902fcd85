"""Builds the round trip's input: a metaball object "Drops" of twelve elements over frames 1..24. Eight form a
body, two of them capsules turned in the object; four drops start inside it and pull away in four directions,
so that Blender's own surface loses volume as they leave. The object is rotated, scaled uniformly and moved, so world space is not its own.
Beside OUT.blend it writes OUT.expected.json: every element's world centre at every frame, computed here in
plain arithmetic from the same numbers (linear keys, the object's rotation about z, scale and offset), to
check the export against something that does not read Blender's matrices, and each capsule's world half-axis
(null for a ball).

    blender -b --factory-startup --python tests/blender/make_drops.py -- OUT.blend
"""
import json
import math
import sys

import bpy

out = sys.argv[sys.argv.index("--") + 1]
FIRST, LAST = 1, 24
OFFSET, ANGLE, SCALE = (0.3, -0.2, 0.1), 0.7, 1.25

body = [(0.5 * math.cos(a * math.pi / 4), 0.5 * math.sin(a * math.pi / 4), 0.3 * (-1) ** a) for a in range(8)]
drops = [((0.4, 0.0, 0.2), (2.9, 0.0, 0.6)), ((-0.4, 0.0, -0.2), (-2.8, 0.3, -0.5)),
         ((0.0, 0.4, 0.0), (0.2, 2.9, 0.4)), ((0.0, -0.4, 0.1), (-0.3, -2.7, 0.9))]


# Body elements 0 and 5 are capsules of half-length 0.25: one turned by 0.4 about z, one by 0.6 about y.
# Blender's capsule lies along the element's local x, so its half-axis is the turned (0.25, 0, 0).
HALF = 0.25
CAPSULES = {0: ((math.cos(0.2), 0.0, 0.0, math.sin(0.2)), (HALF * math.cos(0.4), HALF * math.sin(0.4), 0.0)),
            5: ((math.cos(0.3), 0.0, math.sin(0.3), 0.0), (HALF * math.cos(0.6), 0.0, -HALF * math.sin(0.6)))}


def turned(p):
    c, s = math.cos(ANGLE), math.sin(ANGLE)
    x, y, z = (SCALE * v for v in p)
    return [c * x - s * y, s * x + c * y, z]


def world(p):
    return [a + b for a, b in zip(turned(p), OFFSET)]


bpy.ops.wm.read_factory_settings(use_empty=True)
scene = bpy.context.scene
scene.frame_start, scene.frame_end = FIRST, LAST
mball = bpy.data.metaballs.new("Drops")
mball.threshold = 0.6
mball.resolution = mball.render_resolution = 0.04  # the polygonizer's cell edge, in the object's units
obj = bpy.data.objects.new("Drops", mball)
scene.collection.objects.link(obj)
obj.location, obj.rotation_euler, obj.scale = OFFSET, (0.0, 0.0, ANGLE), (SCALE,) * 3

for i, p in enumerate(body):
    e = mball.elements.new()
    e.co, e.radius, e.stiffness = p, 0.8, 2.0
    if i in CAPSULES:
        e.type, e.size_x, e.rotation = "CAPSULE", HALF, CAPSULES[i][0]
for start, end in drops:
    e = mball.elements.new()
    e.radius, e.stiffness = 0.6, 2.0
    for frame, p in ((FIRST, start), (LAST, end)):
        e.co = p
        e.keyframe_insert("co", frame=frame)
for curve in mball.animation_data.action.fcurves:
    for key in curve.keyframe_points:
        key.interpolation = "LINEAR"

expected = []
for f in range(FIRST, LAST + 1):
    t = (f - FIRST) / (LAST - FIRST)
    moving = [[a + t * (b - a) for a, b in zip(s, e)] for s, e in drops]
    expected.append([world(p) for p in body + moving])
with open(out.replace(".blend", ".expected.json"), "w") as f:
    axes = [turned(CAPSULES[i][1]) if i in CAPSULES else None for i in range(12)]
    json.dump({"radius": [0.8 * SCALE] * 8 + [0.6 * SCALE] * 4, "stiffness": 2.0, "centres": expected,
               "axes": axes}, f)
bpy.ops.wm.save_as_mainfile(filepath=out)
