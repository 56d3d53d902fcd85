"""Field identity: Blender's own surface of each case (tests/blender/field_cases.py: every element type, a
negative element, turning elements, a family of two objects) lies where the exported scene's field equals
its threshold, and has the volume MetaVol measures.

For each case it builds the objects, exports them with metavol_io.export_scene, and tessellates the family's
basis object (the evaluated mesh) at resolutions 0.05, 0.025 and 0.0125. Then:
- F, the field of the exported scene by tests/blender/v3_field.py (NumPy, written from the format's page), at
  every vertex of the finest mesh: max and median |F - T| / T must stay below --field-tolerance;
- the mesh volumes (bmesh, world space) extrapolated to a zero cell edge (Richardson from the three);
- with --metavol: `metavol volume SCENE --rel-error 1e-4 --json --frame K` must agree with the extrapolated
  volume within --volume-tolerance (relative), and the time of Blender's tessellation at 0.0125 is compared
  with metavol's.
A line per case (FIELD ...), a summary, and exit code 1 when a check fails.

    blender -b --factory-startup --python-exit-code 1 --python tests/blender/field_identity.py -- \
        --work DIR [--metavol build/bin/metavol] [--cases ball,cube]
"""
import argparse
import json
import math
import os
import subprocess
import sys
import time

sys.path.append("/usr/lib/python3/dist-packages")  # Debian's numpy, for Blender's Python
here = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, here)
sys.path.insert(0, os.path.join(here, "..", "..", "scripts", "blender"))

import bmesh  # noqa: E402
import bpy  # noqa: E402
import numpy as np  # noqa: E402

import field_cases  # noqa: E402
import metavol_io  # noqa: E402
import v3_field  # noqa: E402

RESOLUTIONS = (0.05, 0.025, 0.0125)


def tessellate(obj, resolution):
    """(world vertices, world volume, seconds) of Blender's surface of obj at a resolution."""
    obj.data.resolution = obj.data.render_resolution = resolution
    start = time.perf_counter()
    depsgraph = bpy.context.evaluated_depsgraph_get()
    evaluated = obj.evaluated_get(depsgraph)
    mesh = evaluated.to_mesh()
    seconds = time.perf_counter() - start
    co = np.empty(3 * len(mesh.vertices))
    mesh.vertices.foreach_get("co", co)
    m = np.array(obj.matrix_world)
    vertices = co.reshape(-1, 3) @ m[:3, :3].T + m[:3, 3]
    bm = bmesh.new()
    bm.from_mesh(mesh)
    bm.transform(obj.matrix_world)
    volume = bm.calc_volume(signed=False)
    bm.free()
    evaluated.to_mesh_clear()
    return vertices, volume, seconds


def richardson(v):
    """The volume at a zero cell edge from volumes at edges h, h/2, h/4: the observed order p when the
    differences agree in sign and give 1 <= p <= 4, else p = 2 (a linear surface's chord error)."""
    d1, d2 = v[0] - v[1], v[1] - v[2]
    p = math.log2(d1 / d2) if d1 * d2 > 0 else float("nan")
    if not 1 <= p <= 4:
        p = 2.0
    return v[2] + (v[2] - v[1]) / (2 ** p - 1), p


def metavol_volume(metavol, path, frame):
    command = [metavol, "volume", path, "--rel-error", "1e-4", "--json", "--quiet", "--frame", str(frame)]
    start = time.perf_counter()
    run = subprocess.run(command, capture_output=True, text=True)
    seconds = time.perf_counter() - start
    if run.returncode != 0:
        raise RuntimeError(f"{' '.join(command)}: exit {run.returncode}: {run.stderr.strip()}")
    return json.loads(run.stdout), seconds


def check_case(name, args):
    obj_name, frame = field_cases.build(name)
    scene = bpy.context.scene
    scene.frame_set(frame)
    path = os.path.join(args.work, f"{name}.json")
    objects, balls, _ = metavol_io.export_scene(bpy.data.objects[obj_name], scene, scene.frame_start,
                                                scene.frame_end, path)
    scene.frame_set(frame)
    with open(path) as f:
        document = json.load(f)
    k = frame - scene.frame_start
    basis = field_cases.basis_of(obj_name)
    threshold = document["threshold"]
    result = {"case": name, "version": document["version"], "balls": len(document["balls"]),
              "objects": len(objects), "frame": k}
    volumes = []
    for h in RESOLUTIONS:
        vertices, volume, seconds = tessellate(basis, h)
        if len(vertices) == 0:
            raise AssertionError(f"{name}: Blender drew no surface at resolution {h}")
        volumes.append(volume)
        error = np.abs(v3_field.field(document, vertices, k) - threshold) / threshold
        result[f"field_{h}"] = {"max": float(error.max()), "median": float(np.median(error)),
                                "p99": float(np.quantile(error, 0.99)), "vertices": len(vertices)}
    result["blender_seconds"] = seconds  # at the finest resolution
    result["volumes"] = volumes
    result["extrapolated"], result["order"] = richardson(volumes)
    if args.metavol:
        answer, wall = metavol_volume(args.metavol, path, k)
        result["metavol"], result["metavol_seconds"] = answer["volume"], wall
        result["metavol_engine_seconds"] = answer.get("seconds")
        result["volume_rel"] = answer["volume"] / result["extrapolated"] - 1
        result["speed_ratio"] = seconds / wall  # the whole process, start and JSON included
        result["engine_ratio"] = seconds / answer["seconds"] if answer.get("seconds") else float("nan")
    return result


def failures(r, args):
    out = []
    fine = r[f"field_{RESOLUTIONS[-1]}"]
    if not fine["max"] <= args.field_tolerance:
        out.append(f"max |F - T| / T = {fine['max']:.3g} at Blender's vertices, past {args.field_tolerance:g}")
    if not fine["median"] <= args.field_tolerance / 10:
        out.append(f"median |F - T| / T = {fine['median']:.3g}, past {args.field_tolerance / 10:g}")
    if "volume_rel" in r and not abs(r["volume_rel"]) <= args.volume_tolerance:
        out.append(f"metavol's volume {r['metavol']:.9g} is {r['volume_rel']:+.3g} from Blender's extrapolated "
                   f"{r['extrapolated']:.9g}, past {args.volume_tolerance:g}")
    return out


def main():
    parser = argparse.ArgumentParser(prog="field_identity.py")
    parser.add_argument("--work", required=True, help="folder for the exported scenes and results.json")
    parser.add_argument("--metavol", help="the metavol executable; without it, the volume checks are left out")
    parser.add_argument("--cases", default=",".join(field_cases.CASES))
    parser.add_argument("--field-tolerance", type=float, default=1e-3)
    parser.add_argument("--volume-tolerance", type=float, default=3e-4)
    args = parser.parse_args(sys.argv[sys.argv.index("--") + 1:] if "--" in sys.argv else [])
    os.makedirs(args.work, exist_ok=True)
    results, failed = [], []
    for name in args.cases.split(","):
        r = check_case(name, args)
        results.append(r)
        fine = r[f"field_{RESOLUTIONS[-1]}"]
        line = (f"FIELD {name:9s} v{r['version']} {r['balls']} balls/{r['objects']} obj: |F-T|/T max "
                f"{fine['max']:.2e} median {fine['median']:.2e} ({fine['vertices']} vertices); Blender V "
                + " ".join(f"{v:.7f}" for v in r["volumes"]) + f" -> {r['extrapolated']:.7f} (p {r['order']:.2f})")
        if "metavol" in r:
            line += (f"; metavol V {r['metavol']:.7f} ({r['volume_rel']:+.2e}); Blender {r['blender_seconds']:.3f} s "
                     f"vs metavol {r['metavol_seconds']:.3f} s wall: {r['speed_ratio']:.1f}x, its engine "
                     f"{r['metavol_engine_seconds']:.4f} s: {r['engine_ratio']:.1f}x")
        print(line, flush=True)
        failed += [f"{name}: {problem}" for problem in failures(r, args)]
    with open(os.path.join(args.work, "results.json"), "w") as f:
        json.dump(results, f, indent=1)
    if args.metavol:
        for key, what in (("speed_ratio", "the whole metavol process"), ("engine_ratio", "metavol's own seconds")):
            ratios = [r[key] for r in results]
            print(f"FIELD speed, {what}: metavol volume --rel-error 1e-4 is {min(ratios):.1f}x to "
                  f"{max(ratios):.1f}x faster than Blender's tessellation at 0.0125")
    if failed:
        for problem in failed:
            print(f"field_identity: FAILED: {problem}", file=sys.stderr)
        sys.exit(1)
    print(f"field_identity: passed ({len(results)} cases{'' if args.metavol else ', export only: no --metavol'})")


main()
