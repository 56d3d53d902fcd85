#!/usr/bin/env python3
"""Writes the bundled scenes in data/. Deterministic: the same script gives the same files.

Run: python3 scripts/make_scenes.py   (from the repository root)
"""
import json
import math
import os
import random

DATA = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "data")


def ball(c, r=1.0, q=1.0):
    return {"center": [float(x) for x in c], "radius": float(r), "density": float(q)}


def scene(name, balls, kernel="murakami", threshold=0.25, animation=None, preserve=None):
    s = {"format": "metavol-scene", "version": 1, "name": name, "kernel": kernel,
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


def sheet38():
    """38 balls on the plane z = 0: a triangular lattice of spacing 1 in five rows of 8, 7, 8, 7, 8."""
    balls = []
    for row, count in enumerate([8, 7, 8, 7, 8]):
        x0 = 0.0 if count == 8 else 0.5
        for k in range(count):
            balls.append(ball([x0 + k, row * math.sqrt(3) / 2, 0.0], r=1.2, q=1.0))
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
    """Sect. 5's demo: three drops leave the sheet of 38 and fall, one after another."""
    balls = sheet38()
    tracks = []
    for k, (b, start) in enumerate([(0, 0), (8, 10), (16, 20)]):
        c = balls[b]["center"]
        tracks.append({"ball": b, "keys": [{"frame": start, "center": c},
                                           {"frame": start + 30, "center": [c[0] - 0.6, c[1], -3.5]}]})
    return balls, {"frames": 60, "tracks": tracks}


def main():
    os.makedirs(DATA, exist_ok=True)
    for kernel in ["murakami", "wyvill", "nishimura"]:
        write(f"sphere-{kernel}.json", scene(f"one {kernel} ball", [ball([0, 0, 0])], kernel=kernel))
    write("fig3-five-balls.json", scene("Fig. 3: five balls, two isolated surfaces", fig3()))
    write("sheet-38.json", scene("Sect. 5: a sheet of 38 balls, q = 1", sheet38(), threshold=0.6))
    write("ten-balls-one-point.json",
          scene("ten balls at one point", [ball([0, 0, 0]) for _ in range(10)]))
    write("blob-1000.json", scene("a blob of 1000 balls", blob1000()))
    balls, anim = drops38()
    drops = scene("Sect. 5: drops fall from a sheet of 38 balls", balls, threshold=0.6, animation=anim,
                  preserve={"mode": "global", "coefficients": [4, 4, 2, 0.2], "tolerance": 1e-4})
    write("drops-38.json", drops)
    write("default.json", drops)


if __name__ == "__main__":
    main()
