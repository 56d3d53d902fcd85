"""The metavol module's benchmarks (not run by ctest): prints a table of each measure against its goal.

    PYTHONPATH=build/python /usr/bin/python3 tests/bench/python_bench.py [--metavol build/bin/metavol] [--frames 100]

- a 10,000-ball Scene built from arrays (goal: <= 10 ms);
- Scene.volume() on blob-1000 against the command line's own "seconds" (goal: within 5 %);
- animate with positions of 10,000 balls x FRAMES frames: the peak memory it adds against the arrays' bytes
  (positions in, radii and densities out) plus the engine's working set, measured as the peak a 2-frame run
  adds (goal: <= 2 x arrays + working set);
- a 100-frame .npy of 100,000 balls named by a scene file: read by mapping it, with no anonymous memory per
  frame (goal: the anonymous memory grows by less than one frame's 2.4 MB after reading every frame).
"""
import argparse
import json
import os
import resource
import subprocess
import sys
import tempfile
import time

import numpy as np

import metavol

HERE = os.path.dirname(os.path.abspath(__file__))
DATA = os.path.normpath(os.path.join(HERE, "..", "..", "data"))
rows = []


def row(measure, value, goal, ok):
    rows.append((measure, value, goal, "yes" if ok else "NO"))


def status_kb(key):
    """A line of /proc/self/status in kB (RssAnon: private memory; VmHWM: peak resident)."""
    for line in open("/proc/self/status"):
        if line.startswith(key + ":"):
            return int(line.split()[1])
    return 0


def scene_from_arrays():
    rng = np.random.default_rng(10000)
    c, r = rng.uniform(0, 30, (10000, 3)), np.ones(10000)
    times = []
    for _ in range(20):
        start = time.perf_counter()
        metavol.Scene(centers=c, radii=r, densities=r, threshold=0.25)
        times.append(time.perf_counter() - start)
    best = 1e3 * min(times)
    row("Scene(centers, radii, densities) of 10,000 balls", f"{best:.2f} ms (median {1e3 * np.median(times):.2f})",
        "<= 10 ms", best <= 10)


def volume_against_cli(exe):
    path = os.path.join(DATA, "blob-1000.json")
    s = metavol.Scene.load(path)
    module, cli = [], []
    for _ in range(7):  # alternated, best of each: the machine's other load falls on both alike
        start = time.perf_counter()
        v = s.volume(rel_error=1e-4)
        module.append(time.perf_counter() - start)
        j = json.loads(subprocess.run([exe, "volume", path, "--json", "--quiet"], capture_output=True,
                                      text=True, check=True).stdout)
        cli.append(j["seconds"])
        assert j["volume"] == v.volume
    m, c = min(module), min(cli)
    row("blob-1000 volume(rel_error=1e-4), best of 7, wall time of the call",
        f"{m:.3f} s against the CLI's {c:.3f} s ({m / c - 1:+.1%})", "within 5 %", abs(m / c - 1) <= 0.05)


def drifting(scene, frames, seed=24):
    rng = np.random.default_rng(seed)
    p = np.repeat(scene.centers[None], frames, axis=0)
    p += np.cumsum(rng.normal(0, 0.02, p.shape), axis=0)
    return p


def peak_added(call):
    """What call returns, and the peak resident memory it added (kB): the kernel's peak is reset first."""
    with open("/proc/self/clear_refs", "w") as f:
        f.write("5")
    before = status_kb("VmRSS")
    result = call()
    return result, status_kb("VmHWM") - before


def animate_memory(frames):
    s = metavol.Scene.load(os.path.join(DATA, "cloud-10k.json"))
    small, big = drifting(s, 2), drifting(s, frames)
    _, working = peak_added(lambda: metavol.animate(s, positions=small, tolerance=1e-3))
    start = time.perf_counter()
    run, added = peak_added(lambda: metavol.animate(s, positions=big, tolerance=1e-3, term_budget=1e13))
    seconds = time.perf_counter() - start
    arrays = (big.nbytes + run.radii.nbytes + run.densities.nbytes) // 1024
    row(f"animate 10,000 balls x {frames} frames ({seconds:.0f} s): peak memory added",
        f"{added / 1024:.0f} MB; arrays {arrays / 1024:.0f} MB, working set {working / 1024:.0f} MB",
        "<= 2 x arrays + working set", added <= 2 * arrays + working)


def mapped_positions():
    with tempfile.TemporaryDirectory() as folder:
        balls, frames = 100_000, 100
        rng = np.random.default_rng(7)
        centers = rng.uniform(0, 200, (balls, 3))
        big = np.lib.format.open_memmap(os.path.join(folder, "p.npy"), mode="w+", dtype=np.float64,
                                        shape=(frames, balls, 3))
        for k in range(frames):
            big[k] = centers + 0.01 * k
        big.flush()
        del big
        doc = json.loads(metavol.Scene(centers=centers, radii=1.0, densities=1.0).to_json())
        doc["animation"] = {"positions": "p.npy"}
        with open(os.path.join(folder, "s.json"), "w") as f:
            json.dump(doc, f)
        anon = status_kb("RssAnon")
        start = time.perf_counter()
        s = metavol.Scene.load(os.path.join(folder, "s.json"))
        load = time.perf_counter() - start
        loaded = status_kb("RssAnon")
        for k in range(frames):
            s.centers_at(k)
        grown = status_kb("RssAnon") - loaded
        row("Scene.load naming a 100-frame .npy of 100,000 balls (240 MB)",
            f"{load:.2f} s; anonymous memory +{(loaded - anon) / 1024:.0f} MB to load, "
            f"+{grown / 1024:.1f} MB after reading every frame", "no copy per frame (< 2.4 MB)", grown < 2400)
        del s


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--metavol", default=os.path.join(HERE, "..", "..", "build", "bin", "metavol"))
    parser.add_argument("--frames", type=int, default=100)
    args = parser.parse_args()
    scene_from_arrays()
    volume_against_cli(args.metavol)
    animate_memory(args.frames)
    mapped_positions()
    width = [max(len(r[k]) for r in rows + [("measure", "measured", "goal", "met")]) for k in range(4)]
    for r in [("measure", "measured", "goal", "met")] + rows:
        print("  ".join(c.ljust(w) for c, w in zip(r, width)))
    sys.exit(0 if all(r[3] == "yes" for r in rows) else 1)


main()
