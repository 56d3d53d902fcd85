"""The field identity test's objects (tests/blender/field_identity.py), each built into an empty file: one
metaball family per case, under a rotated, scaled and moved object, so that world space is not the object's.

Each builder returns (object name, Blender frame to check). Frames are 1..5 in every case.
"""
import bpy
import mathutils

LOCATION, ANGLES, SCALE = (0.3, -0.2, 0.1), (0.3, -0.2, 0.7), 1.2


def turn(axis, angle):
    return mathutils.Quaternion(mathutils.Vector(axis).normalized(), angle)


def new_object(name, location=LOCATION, angles=ANGLES, scale=SCALE, threshold=0.6):
    mb = bpy.data.metaballs.new(name)
    mb.threshold = threshold
    obj = bpy.data.objects.new(name, mb)
    bpy.context.scene.collection.objects.link(obj)
    obj.location, obj.rotation_euler, obj.scale = location, angles, (scale,) * 3
    return obj


def element(obj, kind, co, radius, stiffness, size=(0.0, 0.0, 0.0), rotation=None, negative=False):
    e = obj.data.elements.new()
    e.type, e.co, e.radius, e.stiffness = kind, co, radius, stiffness
    e.size_x, e.size_y, e.size_z = size
    if rotation is not None:
        e.rotation = rotation
    e.use_negative = negative
    return e


def ball(_):
    obj = new_object("Balls")
    element(obj, "BALL", (0, 0, 0), 1.0, 2.0)
    element(obj, "BALL", (0.9, 0.2, 0.0), 0.8, 2.5)
    hidden = element(obj, "BALL", (0.4, 0.0, 0.0), 1.5, 5.0)  # hidden: Blender leaves it out, so must the export
    hidden.hide = True
    return obj.name, 1


def capsule(_):
    obj = new_object("Capsule")
    element(obj, "CAPSULE", (0, 0, 0), 0.9, 2.5, (0.6, 0.0, 0.0), turn((0.3, 0.5, 0.8), 0.7))
    element(obj, "BALL", (0.7, 0.6, 0.0), 0.7, 2.0)
    return obj.name, 1


def plane(_):
    obj = new_object("Plane")
    element(obj, "PLANE", (0, 0, 0), 0.8, 3.0, (0.7, 0.4, 0.0), turn((1.0, -0.4, 0.2), 0.9))
    return obj.name, 1


def ellipsoid(_):
    obj = new_object("Ellipsoid")
    element(obj, "ELLIPSOID", (0, 0, 0), 0.9, 2.0, (1.5, 1.0, 0.6), turn((0.2, 1.0, 0.3), 0.6))
    element(obj, "BALL", (0.8, -0.6, 0.2), 0.7, 2.0)
    return obj.name, 1


def cube(_):
    obj = new_object("Cube")
    element(obj, "CUBE", (0, 0, 0), 0.7, 3.0, (0.6, 0.4, 0.3), turn((0.5, 0.5, -0.2), 0.8))
    element(obj, "BALL", (0.0, 0.7, 0.5), 0.6, 2.0)
    return obj.name, 1


def negative(_):
    obj = new_object("Negative")
    element(obj, "BALL", (0, 0, 0), 1.2, 2.0)
    element(obj, "CUBE", (-0.5, 0.0, 0.0), 0.7, 2.0, (0.4, 0.3, 0.3), turn((0, 0, 1), 0.4))
    element(obj, "BALL", (0.8, 0.0, 0.2), 0.8, 3.0, negative=True)  # bites into the body
    return obj.name, 1


def rotated(_):
    """Elements that turn: a capsule's axis and a cube, keyed at every frame (Blender interpolates a
    quaternion's four numbers one by one, so keys between frames would draw them squashed), inside an object
    whose own rotation is keyed too. Checked at frame 4, part way."""
    scene = bpy.context.scene
    obj = new_object("Turning")
    cap = element(obj, "CAPSULE", (0, 0, 0), 0.8, 2.5, (0.5, 0.0, 0.0))
    box = element(obj, "CUBE", (0.9, 0.3, 0.0), 0.6, 3.0, (0.4, 0.25, 0.15))
    element(obj, "BALL", (0.3, -0.6, 0.1), 0.7, 2.0)
    for f in range(1, 6):
        t = (f - 1) / 4
        cap.rotation = turn((0.2, 0.3, 1.0), 1.4 * t)
        box.rotation = turn((1.0, 0.2, 0.1), 0.3 + 1.1 * t)
        cap.co = (0.0, 0.0, 0.3 * t)
        for e in (cap, box):
            e.keyframe_insert("rotation", frame=f)
        cap.keyframe_insert("co", frame=f)
    for f, z in ((1, 0.7), (5, 1.5)):
        obj.rotation_euler = (0.3, -0.2, z)
        obj.keyframe_insert("rotation_euler", frame=f)
    for action in (obj.animation_data.action, obj.data.animation_data.action):
        for curve in action.fcurves:
            for key in curve.keyframe_points:
                key.interpolation = "LINEAR"
    scene.frame_set(4)
    return obj.name, 4


def family(_):
    """Two objects Blender draws as one surface: "Fam" (the basis, whose threshold counts) and "Fam.001" (its
    own threshold ignored), each with its own transform; the export is asked for the member."""
    basis = new_object("Fam")
    element(basis, "BALL", (0, 0, 0), 1.0, 2.0)
    element(basis, "CUBE", (0.7, 0.0, 0.0), 0.6, 2.0, (0.3, 0.3, 0.2), turn((0, 1, 1), 0.5))
    member = new_object("Fam.001", location=(1.1, 0.6, 0.0), angles=(0.0, 0.5, -0.3), scale=0.8, threshold=0.3)
    element(member, "CAPSULE", (0, 0, 0), 0.9, 2.0, (0.5, 0.0, 0.0), turn((1, 0, 0), 0.6))
    element(member, "BALL", (0.0, -0.9, 0.0), 0.7, 2.0, negative=True)
    return member.name, 1


CASES = {f.__name__: f for f in (ball, capsule, plane, ellipsoid, cube, negative, rotated, family)}


def build(name):
    bpy.ops.wm.read_factory_settings(use_empty=True)
    scene = bpy.context.scene
    scene.frame_start, scene.frame_end = 1, 5
    return CASES[name](name)


def basis_of(obj_name):
    """The family's basis object (it holds the family's surface)."""
    base = obj_name.split(".")[0]
    return bpy.data.objects[base]

