"""Builds the version 3 round trip's input (tests/blender/round_trip_v3.sh): a family of two metaball objects
over frames 1..24 with every element type and a negative element, whose bodies split and merge.

"Mix" (the basis: rotated, scaled by 1.1 and moved) holds a body of a cube, a plane, an ellipsoid and a
capsule whose axis turns (its rotation keyed at every frame), a negative ball that carves a notch into the
body, three drops that start inside the body and leave it, and one that arrives from afar and merges with it.
"Mix.001" (turned, scaled by 0.9) holds an ellipsoid drop that leaves the body along -x. Blender draws the two
as one surface, on "Mix".

    blender -b --factory-startup --python tests/blender/make_mixed.py -- OUT.blend
"""
import sys

import bpy
import mathutils

out = sys.argv[sys.argv.index("--") + 1]
FIRST, LAST = 1, 24


def turn(axis, angle):
    return mathutils.Quaternion(mathutils.Vector(axis).normalized(), angle)


def new_object(name, location, angles, scale):
    mb = bpy.data.metaballs.new(name)
    mb.threshold = 0.6
    mb.resolution = mb.render_resolution = 0.04  # the polygonizer's cell edge, in the object's units
    obj = bpy.data.objects.new(name, mb)
    bpy.context.scene.collection.objects.link(obj)
    obj.location, obj.rotation_euler, obj.scale = location, angles, (scale,) * 3
    return obj


def element(obj, kind, co, radius, size=(0.0, 0.0, 0.0), rotation=None, negative=False):
    e = obj.data.elements.new()
    e.type, e.co, e.radius, e.stiffness = kind, co, radius, 2.0
    e.size_x, e.size_y, e.size_z = size
    if rotation is not None:
        e.rotation = rotation
    e.use_negative = negative
    return e


def move(e, start, end):
    for frame, p in ((FIRST, start), (LAST, end)):
        e.co = p
        e.keyframe_insert("co", frame=frame)


def linear(obj):
    for curve in obj.data.animation_data.action.fcurves:
        for key in curve.keyframe_points:
            key.interpolation = "LINEAR"


bpy.ops.wm.read_factory_settings(use_empty=True)
scene = bpy.context.scene
scene.frame_start, scene.frame_end = FIRST, LAST

mix = new_object("Mix", (0.3, -0.2, 0.1), (0.0, 0.0, 0.5), 1.1)
element(mix, "CUBE", (0.0, 0.0, 0.0), 0.8, (0.35, 0.25, 0.2), turn((0, 0, 1), 0.3))
element(mix, "PLANE", (0.0, 0.0, 0.3), 0.7, (0.4, 0.3, 0.0), turn((1, 0, 0), 0.2))
element(mix, "ELLIPSOID", (-0.3, 0.2, -0.1), 0.7, (1.3, 0.8, 0.7), turn((0, 1, 0), 0.4))
capsule = element(mix, "CAPSULE", (0.2, -0.3, 0.0), 0.7, (0.3, 0.0, 0.0))
for f in range(FIRST, LAST + 1):  # keyed at every frame: between keys Blender would draw it squashed
    capsule.rotation = turn((0.1, 0.2, 1.0), 1.2 * (f - FIRST) / (LAST - FIRST))
    capsule.keyframe_insert("rotation", frame=f)
element(mix, "BALL", (0.55, 0.45, 0.0), 0.6, negative=True)
for start, end in (((0.4, 0.0, 0.2), (2.9, 0.0, 0.6)), ((0.0, 0.4, 0.0), (0.2, 2.9, 0.4)),
                   ((0.0, -0.1, -0.4), (0.3, -0.2, -2.9)), ((0.2, -3.0, 0.3), (0.1, -0.4, 0.1))):
    move(element(mix, "BALL", start, 0.55), start, end)
linear(mix)

member = new_object("Mix.001", (0.0, 0.0, 0.0), (0.0, 0.0, 0.4), 0.9)
move(element(member, "ELLIPSOID", (-0.3, 0.0, 0.0), 0.6, (1.2, 0.8, 0.8)), (-0.3, 0.0, 0.0), (-3.2, 0.2, 0.0))
linear(member)

bpy.ops.wm.save_as_mainfile(filepath=out)
