"""The field of a metavol-scene (versions 1 to 3, kernel "blender") in plain NumPy, from the format's page
alone (docs/scene-format.md): the tests' own reading of a scene, sharing no code with MetaVol's reader or
with the exporter that wrote it.

    F(p) = sum_i q_i (1 - D_i(p)^2 / R_i^2)^3   (0 where D_i >= R_i)

with D_i from the element's type in its frame p' = rotation^T (p - c). A frame's centres and rotations come
from the tracks: linear (spherical-linear) between keys, held before the first and after the last.
"""
import numpy as np


def quaternion_matrix(q):
    w, x, y, z = np.asarray(q, dtype=float) / np.linalg.norm(q)
    return np.array([[1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
                     [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
                     [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)]])


def slerp(p, q, t):
    p, q = np.asarray(p, float), np.asarray(q, float)
    d = float(np.dot(p, q))
    if d < 0:
        q, d = -q, -d
    if d > 1 - 1e-12:
        r = p + t * (q - p)
    else:
        a = np.arccos(d)
        r = (np.sin((1 - t) * a) * p + np.sin(t * a) * q) / np.sin(a)
    return r / np.linalg.norm(r)


def at_frame(keys, frame, member):
    """(centre, rotation or None) of a track's keys at a frame."""
    if frame <= keys[0]["frame"]:
        k = keys[0]
        return np.array(k["center"], float), k.get("rotation")
    if frame >= keys[-1]["frame"]:
        k = keys[-1]
        return np.array(k["center"], float), k.get("rotation")
    for a, b in zip(keys, keys[1:]):
        if a["frame"] <= frame <= b["frame"]:
            t = (frame - a["frame"]) / (b["frame"] - a["frame"])
            c = (1 - t) * np.array(a["center"], float) + t * np.array(b["center"], float)
            r = slerp(a["rotation"], b["rotation"], t) if "rotation" in a else None
            return c, r
    raise AssertionError("unreachable")


def elements(scene, frame=0):
    """Per ball: dict(type, c, R, q, size, M) at a frame, M the rotation matrix (local axis k = M e_k)."""
    if scene["kernel"] != "blender":
        raise ValueError(f"kernel {scene['kernel']}: this evaluator knows only the kernel blender")
    tracks = {t["ball"]: t["keys"] for t in scene.get("animation", {}).get("tracks", [])}
    out = []
    for i, b in enumerate(scene["balls"]):
        kind = b.get("type", "capsule" if any(b.get("axis", [0, 0, 0])) else "ball")
        c, rotation = np.array(b["center"], float), b.get("rotation", [1, 0, 0, 0])
        if i in tracks:
            c, turned = at_frame(tracks[i], frame, b)
            if turned is not None:
                rotation = turned
        m = quaternion_matrix(rotation)
        size = np.array(b.get("size", [0, 0, 0]), float)
        if kind == "capsule" and "axis" in b:
            # A world half-axis (version 2): the segment c -+ axis; later keys' rotations turn it.
            a = np.array(b["axis"], float)
            a = m @ quaternion_matrix(b.get("rotation", [1, 0, 0, 0])).T @ a
            n = np.linalg.norm(a)
            size = np.array([n, 0, 0])
            m = frame_with_x(a / n) if n > 0 else np.eye(3)
        out.append(dict(type=kind, c=c, R=float(b["radius"]), q=float(b["density"]), size=size, M=m))
    return out


def frame_with_x(x):
    """A rotation matrix whose first column is the unit vector x."""
    helper = np.array([0.0, 0.0, 1.0]) if abs(x[2]) < 0.9 else np.array([1.0, 0.0, 0.0])
    y = np.cross(helper, x)
    y /= np.linalg.norm(y)
    return np.column_stack([x, y, np.cross(x, y)])


def clamp(v, half):
    """Each coordinate's distance past [-half, half] (0 inside)."""
    return np.sign(v) * np.maximum(np.abs(v) - half, 0.0)


def distance2(e, p):
    """D^2 of every point (rows of p) from element e."""
    local = (p - e["c"]) @ e["M"]  # rows of M^T (p - c)
    sx, sy, sz = e["size"]
    kind = e["type"]
    if kind == "ball":
        d = local
    elif kind == "capsule":
        d = np.column_stack([clamp(local[:, 0], sx), local[:, 1], local[:, 2]])
    elif kind == "plane":
        d = np.column_stack([clamp(local[:, 0], sx), clamp(local[:, 1], sy), local[:, 2]])
    elif kind == "cube":
        d = np.column_stack([clamp(local[:, 0], sx), clamp(local[:, 1], sy), clamp(local[:, 2], sz)])
    elif kind == "ellipsoid":
        d = local / e["size"]
    else:
        raise ValueError(f"unknown type {kind}")
    return np.einsum("ij,ij->i", d, d)


def field(scene, points, frame=0):
    """The sum of the elements' densities at each point (rows of points), before the threshold."""
    p = np.asarray(points, float)
    total = np.zeros(len(p))
    for e in elements(scene, frame):
        s = 1.0 - distance2(e, p) / (e["R"] * e["R"])
        total += e["q"] * np.where(s > 0, s, 0.0) ** 3
    return total
