#!/usr/bin/env python3
"""Writes the bundled scenes in data/. Deterministic: the same script gives the same files.

Run: python3 scripts/make_scenes.py   (from the repository root)
"""
import json
import math
import os
import random

DATA = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "data")


def ball(c, r=1.0, q=1.0, axis=None):
    b = {"center": [float(x) for x in c], "radius": float(r), "density": float(q)}
    if axis:
        b["axis"] = [float(x) for x in axis]
    return b


def element(c, r, q, kind, size, rotation):
    """One of Blender's other element types (scene format version 3): a size and a unit quaternion w, x, y, z."""
    b = ball(c, r, q)
    b.update({"type": kind, "size": [float(x) for x in size], "rotation": [float(x) for x in rotation]})
    return b


def turn(angle, axis):
    """The unit quaternion of a turn by angle (radians) about a unit axis, as w, x, y, z."""
    s = math.sin(angle / 2)
    return [math.cos(angle / 2)] + [s * a for a in axis]


def needs_version_3(balls, animation):
    keys = [k for t in (animation or {}).get("tracks", []) for k in t["keys"]]
    return any("type" in b or b["density"] < 0 for b in balls) or any("rotation" in k for k in keys)


def scene(name, balls, kernel="murakami", threshold=0.25, animation=None, preserve=None):
    # version 3: other element types, negative elements or turning keys; version 2: capsules
    version = 3 if needs_version_3(balls, animation) else (2 if any("axis" in b for b in balls) else 1)
    s = {"format": "metavol-scene", "version": version, "name": name, "kernel": kernel,
         "threshold": threshold, "balls": balls}
    if animation:
        s["animation"] = animation
    s["preserve"] = preserve or {"mode": "global", "coefficients": [4, 4, 2, 1], "tolerance": 1e-4}
    return s


def write(filename, s):
    indent = None if len(s["balls"]) > 200 else 2
    with open(os.path.join(DATA, filename), "w") as f:
        json.dump(s, f, indent=indent)
        f.write("\n")


def sheet38(r=1.2):
    """38 balls on the plane z = 0: a triangular lattice of spacing 1 in five rows of 8, 7, 8, 7, 8."""
    balls = []
    for row, count in enumerate([8, 7, 8, 7, 8]):
        x0 = 0.0 if count == 8 else 0.5
        for k in range(count):
            balls.append(ball([x0 + k, row * math.sqrt(3) / 2, 0.0], r=r, q=1.0))
    return balls


def fig3():
    """The five balls of Fig. 3: V1..V5 are balls 0..4; edges V1-V2, V2-V4, V3-V5 only."""
    return [ball([0.0, 0.0, 0.0]), ball([1.5, 0.0, 0.0]), ball([0.0, 4.0, 0.0]),
            ball([3.0, 0.0, 0.0]), ball([1.5, 4.0, 0.0])]


def blob1000():
    """1000 balls of radius 0.5 to 1.5 placed at random (seed 2002) in a sphere, sized so that
    a ball has about 5 to 15 neighbours."""
    rng = random.Random(2002)
    radius = 9.2
    balls = []
    while len(balls) < 1000:
        p = [rng.uniform(-radius, radius) for _ in range(3)]
        if sum(x * x for x in p) <= radius * radius:
            balls.append(ball([round(x, 6) for x in p], r=round(rng.uniform(0.5, 1.5), 6), q=1.0))
    return balls


def drops38():
    """Sect. 5's demo: three drops leave the sheet of 38 together and fall. R = 0.8 < sqrt(3) / 2 keeps
    Condition I to the six nearest neighbours, so hop distances run across the sheet; T0 = 0.05 makes the
    balls' spheres overlap so much that a drop alone holds more volume than it adds to the sheet: as in the
    paper, the sheet must shrink. The drops are balls 1, 16 and 31 (x = 1 in rows 0, 2 and 4), sqrt(3) apart,
    so they never touch one another; the balls from x = 5 on are more than 3 hops away from them."""
    balls = sheet38(r=0.8)
    tracks = []
    for b in [1, 16, 31]:
        c = balls[b]["center"]
        tracks.append({"ball": b, "keys": [{"frame": 0, "center": c},
                                           {"frame": 50, "center": [c[0], c[1], -5.0]}]})
    return balls, {"frames": 60, "tracks": tracks}


def moving_v4(keys, frames):
    """Fig. 3's five balls with V4 (ball 3) on a track of (frame, centre) keys; V1, V2, V3, V5 stay."""
    return {"frames": frames, "tracks": [{"ball": 3, "keys": [{"frame": f, "center": [float(x) for x in c]}
                                                             for f, c in keys]}]}


def fig3_animation():
    """Fig. 3 in motion: V4 swings round V2 and stays joined to it, so S1 = {V1, V2, V4} changes volume
    while S2 = {V3, V5} does not."""
    return moving_v4([(0, [3.0, 0, 0]), (12, [2.4, -0.9, 0]), (24, [2.4, 0.9, 0])], 25)


def fig6a():
    """Fig. 6a: V4 leaves V2 and is on its own from frame 6: P(t-1) = {1,2,4},{3,5} and P(t) = {1,2},{3,5},{4}
    unite to {1,2,4},{3,5} (the ball numbers of the paper are 1-based)."""
    return moving_v4([(0, [3.0, 0, 0]), (5, [3.45, 0, 0]), (6, [3.8, 0, 0]), (11, [4.5, 0, 0])], 12)


def fig6b():
    """Fig. 6b: between frames 5 and 6, V4 leaves V2 and joins V5: P(t-1) = {1,2,4},{3,5} and
    P(t) = {1,2},{3,4,5} unite to {1,2,3,4,5}."""
    return moving_v4([(0, [3.0, 0, 0]), (5, [2.9, 0.6, 0]), (6, [2.6, 2.6, 0]), (11, [2.4, 2.9, 0])], 12)


def ten_merge():
    """Ten separate balls on a circle of radius 5 move to its centre over 30 frames and stay there 10 more:
    the case of Sect. 2 where q alone cannot give the volume back."""
    balls, tracks = [], []
    for k in range(10):
        a = 2 * math.pi * k / 10
        c = [round(5 * math.cos(a), 6), round(5 * math.sin(a), 6), 0.0]
        balls.append(ball(c))
        tracks.append({"ball": k, "keys": [{"frame": 0, "center": c}, {"frame": 30, "center": [0.0, 0.0, 0.0]}]})
    return balls, {"frames": 40, "tracks": tracks}


def capsules():
    """A bar and a post (capsules) and a drop that falls away from the bar, with Blender's kernel."""
    balls = [ball([0, 0, 0], 1.0, 2.0, axis=[1.5, 0, 0]), ball([3.2, 0, 0.5], 0.8, 2.0, axis=[0, 0, 1.0]),
             ball([0.5, 0, -0.3], 0.7, 2.0)]
    keys = [{"frame": 0, "center": [0.5, 0.0, -0.3]}, {"frame": 39, "center": [0.5, 0.0, -3.0]}]
    return balls, {"frames": 40, "tracks": [{"ball": 2, "keys": keys}]}


def elements():
    """Every one of Blender's element types and a negative one, with Blender's kernel: a turned cube with an
    ellipsoid, a plane, a capsule and a ball on it, a negative ball carving the top; the cube turns 80 degrees
    over 24 frames, the ball leaves as a drop and the negative ball moves."""
    start = turn(math.radians(30), [0, 0, 1])
    balls = [element([0, 0, 0], 1.0, 2.0, "cube", [0.6, 0.4, 0.25], start),
             element([0.9, 0.6, 0.1], 0.8, 2.0, "ellipsoid", [1.4, 0.8, 0.7], turn(math.radians(45), [1, 0, 0])),
             element([-0.9, 0.3, 0], 0.7, 2.0, "plane", [0.5, 0.35, 0], turn(math.radians(60), [0, 1, 0])),
             element([0.2, -0.9, 0.2], 0.7, 2.0, "capsule", [0.45, 0, 0], turn(math.radians(90), [0, 0, 1])),
             ball([1.0, -0.5, 0.4], 0.7, 2.0), ball([0.1, 0.1, 0.55], 0.6, -1.6)]
    tracks = [{"ball": 0, "keys": [{"frame": 0, "center": [0, 0, 0], "rotation": start},
                                   {"frame": 23, "center": [0, 0, 0.1], "rotation": turn(math.radians(80), [0.1961161351381841, 0.9805806756909202, 0])}]},
              {"ball": 4, "keys": [{"frame": 0, "center": [1.0, -0.5, 0.4]}, {"frame": 23, "center": [2.6, -0.9, 0.6]}]},
              {"ball": 5, "keys": [{"frame": 0, "center": [0.1, 0.1, 0.55]}, {"frame": 23, "center": [-0.2, 0.2, 0.3]}]}]
    return balls, {"frames": 24, "tracks": tracks}


def cloud10k():
    """10,000 balls of radius 1 at random (seed 10000) in a cube of side 30: the window's big scene, about
    11 neighbours a ball and one set holding nearly all of them."""
    rng = random.Random(10000)
    return [ball([round(rng.uniform(0, 30), 3) for _ in range(3)]) for _ in range(10000)]


def main():
    os.makedirs(DATA, exist_ok=True)
    for kernel in ["murakami", "wyvill", "nishimura"]:
        write(f"sphere-{kernel}.json", scene(f"one {kernel} ball", [ball([0, 0, 0])], kernel=kernel))
    write("fig3-five-balls.json", scene("Fig. 3: five balls, two isolated surfaces", fig3()))
    write("sheet-38.json", scene("Sect. 5: a sheet of 38 balls, q = 1", sheet38(), threshold=0.6))
    write("ten-balls-one-point.json",
          scene("ten balls at one point", [ball([0, 0, 0]) for _ in range(10)]))
    write("blob-1000.json", scene("a blob of 1000 balls", blob1000()))
    write("cloud-10k.json", scene("a cloud of 10,000 balls", cloud10k()))
    balls, anim = drops38()
    drops = scene("Sect. 5: drops fall from a sheet of 38 balls", balls, threshold=0.05, animation=anim,
                  preserve={"mode": "global", "coefficients": [4, 4, 2, 0.2], "tolerance": 1e-4})
    write("drops-38.json", drops)
    write("default.json", drops)
    write("fig3-animation.json", scene("Fig. 3 in motion: V4 moves, S2 stays", fig3(), animation=fig3_animation()))
    write("fig6a.json", scene("Fig. 6a: V4 splits off; the union keeps {V1, V2, V4}", fig3(), animation=fig6a()))
    write("fig6b.json", scene("Fig. 6b: V4 jumps from S1 to S2; the union is all five", fig3(), animation=fig6b()))
    balls, anim = ten_merge()
    write("ten-merge.json", scene("ten separate balls move to one point", balls, animation=anim))
    balls, anim = capsules()
    write("capsules.json", scene("a bar and a post (capsules) and a falling drop", balls, kernel="blender",
                                 threshold=0.6, animation=anim))
    balls, anim = elements()
    write("elements.json", scene("every element type and a negative one", balls, kernel="blender", threshold=0.6,
                                 animation=anim))


if __name__ == "__main__":
    main()
