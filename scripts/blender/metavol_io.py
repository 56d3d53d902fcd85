"""MetaVol's round trip with Blender, the steps: export a metaball family as a scene, key back R and q
(docs/blender.md). metavol_export.py and metavol_import.py run them from the command line, and the add-on
(metavol_blender.py) from its button.

Blender's field (mball_tessellate.cc, init_meta and densfunc) is MetaVol's kernel "blender": each visible
element adds s (1 - |x|^2 / r^2)^3 (0 outside r), with x the point in the element's frame clamped to its
skeleton (a capsule's segment along local x, a plane's rectangle, a cube's box) or, for an ellipsoid, divided
by its sizes; s is the stiffness, at most 10, negated for a Negative element. The surface is where the sum
reaches the basis object's threshold, and every metaball object whose name has the basis's base name (the part
before a ".NNN" suffix) adds its elements to the basis's surface. A scene written here holds that whole family
in world space, one ball per visible element: the basis object's elements first, then each member's, the
members sorted by name; the scene's "blender" key records which ball is which object's element.
"""
import argparse
import csv
import json
import math
import os
import sys
import tempfile

import bpy

PARAMS_HEADER = ["frame", "ball", "x", "y", "z", "radius", "density", "weight", "set"]
TYPES = {"BALL": "ball", "CAPSULE": "capsule", "PLANE": "plane", "ELLIPSOID": "ellipsoid", "CUBE": "cube"}
# The components of size_x, size_y, size_z each type uses (densfunc's clamps), and whether they are lengths
# (scaled by the object) or an ellipsoid's unitless stretch.
SIZES_USED = {"BALL": 0, "CAPSULE": 1, "PLANE": 2, "CUBE": 3, "ELLIPSOID": 3}
STIFFNESS_MAX = 10.0  # init_meta clamps a larger stiffness to 10


class MetaVolError(Exception):
    """Bad input, with a message that names what is wrong; nothing has been written."""


# --- the family -----------------------------------------------------------------------------------------


def split_name_num(name):
    """Blender's BLI_split_name_num(name, '.'): "Drops.001" is ("Drops", 1), "Drops" and "Drops.x1" are
    themselves with number 0."""
    if len(name) > 1 and name.endswith("."):
        return name, 0
    for i in range(len(name) - 1, -1, -1):
        if name[i] == ".":
            digits = name[i + 1:]
            return name[:i], int(digits) if digits else 0
        if name[i] not in "0123456789":
            break
    return name, 0


def family(obj, scene):
    """[basis, members sorted by name]: the metaball objects of the scene that Blender draws as one surface
    with obj. The basis (BKE_mball_basis_find) has the smallest number; its field, threshold and mesh are
    the family's."""
    base = split_name_num(obj.name)[0]
    objects = [o for o in scene.objects if o.type == "META" and split_name_num(o.name)[0] == base]
    if obj not in objects:
        objects.append(obj)
    basis = min(objects, key=lambda o: (split_name_num(o.name)[1], o.name))
    return [basis] + sorted((o for o in objects if o != basis), key=lambda o: o.name)


def layout(objects):
    """[(object, element index)] per scene ball: every visible element of every object, in order."""
    return [(o, i) for o in objects for i, e in enumerate(o.data.elements) if not e.hide]


def metaball_object(name):
    obj = bpy.data.objects.get(name)
    if obj is None:
        known = ", ".join(o.name for o in bpy.data.objects if o.type == "META") or "none"
        raise MetaVolError(f'no object named "{name}" (metaball objects here: {known})')
    if obj.type != "META":
        raise MetaVolError(f'object "{name}" is a {obj.type.lower()}, not a metaball')
    return obj


# --- world space ----------------------------------------------------------------------------------------


def uniform_scale(obj, frame):
    """The object's matrix as (A, t, k, R): A its 3x3 part, t its translation, k its one scale factor and R
    the rotation A / k (times -1 for a mirroring matrix: densfunc is even in the local point, so -R draws the
    same). A non-uniform scale, which would draw balls as ellipsoids, is refused."""
    m = obj.matrix_world
    a = [[float(m[i][j]) for j in range(3)] for i in range(3)]
    gram = [[sum(a[k][i] * a[k][j] for k in range(3)) for j in range(3)] for i in range(3)]
    s2 = gram[0][0]
    if not s2 > 0 or any(abs(gram[i][j] - (s2 if i == j else 0.0)) > 1e-6 * s2 for i in range(3) for j in range(3)):
        scale = tuple(round(v, 6) for v in m.to_scale())
        raise MetaVolError(f'object "{obj.name}" at frame {frame}: its transform is not a rotation times one '
                           f"uniform scale (scale {scale}), so its balls would be ellipsoids; apply the scale first")
    k = math.sqrt(s2)
    det = (a[0][0] * (a[1][1] * a[2][2] - a[1][2] * a[2][1]) - a[0][1] * (a[1][0] * a[2][2] - a[1][2] * a[2][0])
           + a[0][2] * (a[1][0] * a[2][1] - a[1][1] * a[2][0]))
    sign = 1.0 if det > 0 else -1.0
    rotation = [[sign * a[i][j] / k for j in range(3)] for i in range(3)]
    return a, [float(m[i][3]) for i in range(3)], k, rotation


def matrix_quaternion(r):
    """The unit quaternion [w, x, y, z] of a rotation matrix (Shepperd's method)."""
    trace = r[0][0] + r[1][1] + r[2][2]
    if trace > 0:
        s = 2 * math.sqrt(1 + trace)
        q = [s / 4, (r[2][1] - r[1][2]) / s, (r[0][2] - r[2][0]) / s, (r[1][0] - r[0][1]) / s]
    elif r[0][0] >= r[1][1] and r[0][0] >= r[2][2]:
        s = 2 * math.sqrt(1 + r[0][0] - r[1][1] - r[2][2])
        q = [(r[2][1] - r[1][2]) / s, s / 4, (r[0][1] + r[1][0]) / s, (r[0][2] + r[2][0]) / s]
    elif r[1][1] >= r[2][2]:
        s = 2 * math.sqrt(1 + r[1][1] - r[0][0] - r[2][2])
        q = [(r[0][2] - r[2][0]) / s, (r[0][1] + r[1][0]) / s, s / 4, (r[1][2] + r[2][1]) / s]
    else:
        s = 2 * math.sqrt(1 + r[2][2] - r[0][0] - r[1][1])
        q = [(r[1][0] - r[0][1]) / s, (r[0][2] + r[2][0]) / s, (r[1][2] + r[2][1]) / s, s / 4]
    return normalised(q)


def normalised(q):
    n = math.sqrt(sum(v * v for v in q))
    return [v / n for v in q]


def multiply(p, q):
    """The Hamilton product p q of quaternions [w, x, y, z]: the rotation q, then p."""
    a, b, c, d = p
    e, f, g, h = q
    return [a * e - b * f - c * g - d * h, a * f + b * e + c * h - d * g,
            a * g - b * h + c * e + d * f, a * h + b * g - c * f + d * e]


def rotate(q, v):
    """The vector v turned by the unit quaternion q."""
    w, x, y, z = q
    r = [[1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
         [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
         [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)]]
    return [sum(r[i][j] * v[j] for j in range(3)) for i in range(3)]


def element_quaternion(obj, i, e, frame):
    """The element's rotation, which Blender turns into a matrix without normalising it: a quaternion whose norm
    is not 1 draws the element squashed, as between two keys of a rotation (Blender interpolates its four
    numbers one by one), and MetaVol has no such element."""
    q = [float(v) for v in e.rotation]
    n = math.sqrt(sum(v * v for v in q))
    if not abs(n - 1) < 1e-5:
        raise MetaVolError(f'object "{obj.name}": element {i}\'s rotation at frame {frame} '
                           f"{tuple(round(v, 6) for v in q)} is not a unit quaternion (norm {n:.6f}), so Blender "
                           "draws the element squashed; key the rotation at every frame (Blender interpolates a "
                           "quaternion's four numbers one by one) or turn the object instead")
    return [v / n for v in q]


def world_element(obj, i, e, transform, frame):
    """One element in world space: (centre, R, q, type, size, rotation). The centre is the matrix applied to
    co, R the radius times the object's scale k, q the stiffness Blender uses (at most 10, negative for a
    Negative element), the size the used components of size_x, size_y, size_z (times k, except an
    ellipsoid's stretch, which has no unit) and the rotation the object's rotation after the element's."""
    a, t, k, r = transform
    co = [float(v) for v in e.co]
    centre = [sum(a[j][m] * co[m] for m in range(3)) + t[j] for j in range(3)]
    q = min(float(e.stiffness), STIFFNESS_MAX) * (-1.0 if e.use_negative else 1.0)
    used = SIZES_USED[e.type]
    size = [float(v) for v in (e.size_x, e.size_y, e.size_z)][:used] + [0.0] * (3 - used)
    if e.type != "ELLIPSOID":
        size = [k * v for v in size]
    rotation = multiply(matrix_quaternion(r), element_quaternion(obj, i, e, frame))
    return centre, float(e.radius) * k, q, e.type, size, rotation


# --- export ---------------------------------------------------------------------------------------------


def check_elements(objects, balls):
    """Every problem of every object in one message."""
    problems = []
    for obj in objects:
        if not obj.data.elements:
            problems.append(f'object "{obj.name}" has no elements')
    for obj, i in balls:
        e = obj.data.elements[i]
        if e.type not in TYPES:
            problems.append(f'object "{obj.name}" element {i} is of the unknown type {e.type}')
        elif not e.stiffness > 0:
            problems.append(f'object "{obj.name}" element {i} has stiffness {e.stiffness:g}; it adds nothing, '
                            "and MetaVol needs it > 0 (delete or hide it)")
        elif not e.radius > 0:
            problems.append(f'object "{obj.name}" element {i} has radius {e.radius:g}; MetaVol needs it > 0')
        elif e.type == "ELLIPSOID" and not min(e.size_x, e.size_y, e.size_z) > 0:
            problems.append(f'object "{obj.name}" element {i} is an ellipsoid with a size of 0')
    if not balls and not problems:
        problems.append(f'object "{objects[0].name}" and its family have no visible elements')
    if problems:
        raise MetaVolError("; ".join(problems))


def sample(objects, balls, scene, first, last):
    """Per frame: (threshold of the basis, [world_element per ball], hidden flags per object)."""
    frames = []
    for f in range(first, last + 1):
        scene.frame_set(f)
        transforms = {o.name: uniform_scale(o, f) for o in objects}
        elements = [world_element(o, i, o.data.elements[i], transforms[o.name], f) for o, i in balls]
        hidden = [[e.hide for e in o.data.elements] for o in objects]
        frames.append((f, float(objects[0].data.threshold), elements, hidden))
    return frames


def close(a, b, scale):
    return abs(a - b) <= 1e-6 * scale


def check_constant(objects, balls, frames):
    """MetaVol animates centres and rotations only: R, q, the sizes and the threshold are what it keeps or
    adjusts, so they must hold still in the input."""
    f0, t0, elements0, hidden0 = frames[0]
    basis = objects[0].name
    if not t0 > 0:
        raise MetaVolError(f'object "{basis}": threshold {t0:g}; MetaVol needs it > 0')
    for f, t, elements, hidden in frames[1:]:
        if t != t0:
            raise MetaVolError(f'object "{basis}": the threshold is animated ({t0:g} at frame {f0}, {t:g} at {f})')
        if hidden != hidden0:
            raise MetaVolError(f'the family of "{basis}": an element is hidden or shown at frame {f}; every '
                               "frame must have the same elements")
        for (obj, i), now, start in zip(balls, elements, elements0):
            what = f'object "{obj.name}" element {i}'
            if not close(now[1], start[1], start[1]) or now[2] != start[2]:
                raise MetaVolError(f"{what}: its radius or stiffness changes at frame {f} (the radius in world units, "
                                   "so also an animated object scale); MetaVol keeps them itself, so they must hold "
                                   "still in the input")
            if now[3] != start[3]:
                raise MetaVolError(f"{what}: its type changes at frame {f}")
            if any(not close(a, b, 1 + max(start[4])) for a, b in zip(now[4], start[4])):
                raise MetaVolError(f"{what}: its size changes at frame {f} (in world units, so also an animated "
                                   "object scale); a MetaVol element keeps its size (it may move and turn)")


def same_rotation(p, q):
    return abs(sum(a * b for a, b in zip(p, q))) > 1 - 1e-10


def scene_document(objects, balls, frames, source):
    """The scene: version 1 for balls alone, 2 when capsules also stand still (the capsule's world half-axis),
    else 3 (each element with its type, size and rotation). Frame 0 is Blender's first frame, and an element
    that moves or turns gets a key at every frame, so MetaVol's interpolation gives every sampled frame."""
    first, threshold, elements0, _ = frames[0]
    per_ball = list(zip(*(elements for _, _, elements, _ in frames)))  # per ball, its elements at every frame
    turns = [e0[3] != "BALL" and any(not same_rotation(e[5], e0[5]) for e in track)
             for track, e0 in zip(per_ball, elements0)]
    v3 = any(e[3] in ("PLANE", "ELLIPSOID", "CUBE") or e[2] < 0 for e in elements0) or any(turns)
    version = 3 if v3 else 2 if any(e[3] == "CAPSULE" for e in elements0) else 1
    members, tracks = [], []
    for b, (c, r, q, kind, size, rotation) in enumerate(elements0):
        member = {"center": c, "radius": r, "density": q}
        if kind != "BALL" and version == 3:
            member.update(type=TYPES[kind], size=size, rotation=rotation)
        elif kind == "CAPSULE":
            member["axis"] = rotate(rotation, size)
        members.append(member)
        keys, previous = [], rotation
        for k, e in enumerate(per_ball[b]):
            key = {"frame": k, "center": e[0]}
            if turns[b]:
                # q and -q are one rotation; the nearer one makes the slerp between keys the short way round
                previous = e[5] if sum(x * y for x, y in zip(e[5], previous)) >= 0 else [-x for x in e[5]]
                key["rotation"] = previous
            keys.append(key)
        if turns[b] or any(key["center"] != c for key in keys):
            tracks.append({"ball": b, "keys": keys})
    basis = objects[0].name
    return {
        "format": "metavol-scene",
        "version": version,
        "name": f"{basis} from {os.path.basename(source) or 'an unsaved file'}",
        "kernel": "blender",
        "threshold": threshold,
        "balls": members,
        "animation": {"frames": len(frames), "tracks": tracks},
        # Not part of the format (readers ignore it): where the frames and each ball came from.
        "blender": {"object": basis, "objects": [o.name for o in objects], "frame_start": first,
                    "frame_end": frames[-1][0], "elements": [[o.name, i] for o, i in balls]},
    }


def write_atomically(path, text):
    """Through a temporary file beside the target, renamed over it: never a half-written file."""
    folder = os.path.dirname(os.path.abspath(path))
    fd, temporary = tempfile.mkstemp(prefix=".metavol-blender-", dir=folder)
    try:
        with os.fdopen(fd, "w") as out:
            out.write(text)
        umask = os.umask(0)
        os.umask(umask)
        os.chmod(temporary, 0o666 & ~umask)
        os.replace(temporary, path)
    except BaseException:
        os.unlink(temporary)
        raise


def export_scene(obj, scene, first, last, path):
    """Checks obj's family and writes its scene to path; returns (objects, balls, frames)."""
    objects = family(obj, scene)
    balls = layout(objects)
    check_elements(objects, balls)
    frames = sample(objects, balls, scene, first, last)
    check_constant(objects, balls, frames)
    write_atomically(path, json.dumps(scene_document(objects, balls, frames, bpy.data.filepath), indent=1) + "\n")
    return objects, balls, len(frames)


# --- import ---------------------------------------------------------------------------------------------


def read_params(path, balls, frames):
    """{(frame, ball): (radius, density)} from `metavol animate --params`, every row checked: one row per
    ball and frame, nothing else. Columns past the nine of every scene (a capsule's axis) are not keyed."""
    table = {}
    with open(path, newline="") as f:
        rows = csv.reader(f)
        header = next(rows, None)
        if header is None or header[:len(PARAMS_HEADER)] != PARAMS_HEADER:
            raise MetaVolError(f"{path}: line 1: expected a header that starts {','.join(PARAMS_HEADER)}")
        for line, row in enumerate(rows, start=2):
            if len(row) != len(header):
                raise MetaVolError(f"{path}: line {line}: {len(row)} fields, expected {len(header)}")
            try:
                k, i = int(row[0]), int(row[1])
                radius, density = float(row[5]), float(row[6])
            except ValueError:
                raise MetaVolError(f"{path}: line {line}: frame and ball must be integers, radius and density numbers")
            if not 0 <= k < frames:
                raise MetaVolError(f"{path}: line {line}: frame {k}, but the range has {frames} frames "
                                   f"(0 to {frames - 1})")
            if not 0 <= i < balls:
                raise MetaVolError(f"{path}: line {line}: ball {i}, but the family has {balls} elements")
            if not (math.isfinite(radius) and radius > 0 and math.isfinite(density) and density != 0):
                raise MetaVolError(f"{path}: line {line}: radius must be finite and > 0, density finite and not 0")
            if (k, i) in table:
                raise MetaVolError(f"{path}: line {line}: frame {k}, ball {i} appears twice")
            table[(k, i)] = (radius, density)
    if len(table) != balls * frames:
        k, i = next((k, i) for k in range(frames) for i in range(balls) if (k, i) not in table)
        raise MetaVolError(f"{path}: {len(table)} rows for {balls} elements x {frames} frames; the first missing "
                           f"is frame {k}, ball {i}")
    return table


def check_table(balls, table, first):
    """Before anything is keyed: each density's sign is its element's (a negative element stays negative),
    and no stiffness is past Blender's maximum, which Blender would clamp without a word."""
    for (k, b), (_, density) in sorted(table.items()):
        obj, i = balls[b]
        e = obj.data.elements[i]
        if (density < 0) != e.use_negative:
            raise MetaVolError(f'frame {first + k}, object "{obj.name}" element {i}: density {density:g}, but the '
                               f"element is {'negative' if e.use_negative else 'positive'}; the table is for "
                               "another scene")
        if abs(density) > STIFFNESS_MAX:
            raise MetaVolError(f'frame {first + k}, object "{obj.name}" element {i}: stiffness {abs(density):g} is '
                               f"past Blender's maximum {STIFFNESS_MAX:g}")


def key_elements(balls, scene, table, first, frames):
    """Keys each element's radius (R over its object's scale at that frame) and stiffness (|q|; the
    Negative flag stays), and nothing else."""
    check_table(balls, table, first)
    objects = list(dict.fromkeys(o for o, _ in balls))
    for k in range(frames):
        scene.frame_set(first + k)
        scales = {o.name: uniform_scale(o, first + k)[2] for o in objects}
        for b, (obj, i) in enumerate(balls):
            e = obj.data.elements[i]
            radius, density = table[(k, b)]
            e.radius = radius / scales[obj.name]
            e.stiffness = abs(density)
            e.keyframe_insert("radius", frame=first + k)
            e.keyframe_insert("stiffness", frame=first + k)


def check_scene_layout(path, balls):
    """The exported scene's record of its balls must be this family's, element for element."""
    with open(path) as f:
        recorded = json.load(f).get("blender", {}).get("elements")
    if recorded != [[o.name, i] for o, i in balls]:
        raise MetaVolError(f"{path}: its elements are not this family's ({len(balls)} visible elements); "
                           "export again")


def clear_previous_keys(objects, first):
    """A second run starts from the first frame's R and q: the radius and stiffness curves of an earlier run
    are removed, with each element left at its value at the first frame."""
    for obj in objects:
        action = obj.data.animation_data.action if obj.data.animation_data else None
        if action is None:
            continue
        curves = [c for c in action.fcurves if c.data_path.startswith("elements[")
                  and c.data_path.endswith(("].radius", "].stiffness"))]
        for c in curves:
            value = c.evaluate(first)
            element = obj.data.path_resolve(c.data_path.rsplit(".", 1)[0])
            action.fcurves.remove(c)
            setattr(element, c.data_path.rsplit(".", 1)[1], value)


# --- command line ---------------------------------------------------------------------------------------


def frame_range(text, scene):
    """A:B (both included) from text, or the scene's range when text is None."""
    if text is None:
        return scene.frame_start, scene.frame_end
    try:
        first, last = (int(part) for part in text.split(":"))
    except ValueError:
        raise MetaVolError(f'--frames: expected A:B with integers A <= B, got "{text}"')
    if first > last:
        raise MetaVolError(f"--frames: {first} comes after {last}")
    return first, last


def check_output(path):
    if not path.endswith(".blend"):
        raise MetaVolError(f"--out {path}: must end in .blend")
    if bpy.data.filepath and os.path.realpath(path) == os.path.realpath(bpy.data.filepath):
        raise MetaVolError(f"--out {path} is the input file; MetaVol writes a new file and never overwrites it")


def save_new_file(path):
    """Through a temporary name beside the target: a failed save leaves no half-written .blend."""
    temporary = os.path.join(os.path.dirname(os.path.abspath(path)), f".metavol-import-{os.getpid()}.blend")
    try:
        bpy.ops.wm.save_as_mainfile(filepath=temporary, copy=True, check_existing=False)
        os.replace(temporary, path)
    finally:
        if os.path.exists(temporary):
            os.unlink(temporary)


def argument_parser(prog, description, object_help, out_help):
    """The options both scripts take: the object, the file written and the frame range."""
    parser = argparse.ArgumentParser(prog=prog, description=description)
    parser.add_argument("--object", required=True, help=object_help)
    parser.add_argument("--out", required=True, help=out_help)
    parser.add_argument("--frames", help="A:B, both included (default: the scene's frame range)")
    return parser


def script_arguments():
    """The arguments after Blender's own "--"."""
    return sys.argv[sys.argv.index("--") + 1:] if "--" in sys.argv else []


def run_script(name, main):
    """Runs main, turning bad input into one line on stderr and exit code 2 (as metavol does)."""
    try:
        main()
    except (MetaVolError, OSError) as e:
        print(f"{name}: error: {e}", file=sys.stderr)
        sys.exit(2)
