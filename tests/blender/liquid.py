"""Bakes a small dam break with Mantaflow's FLIP liquid, reads the simulator's own particles through
scripts/blender/metavol_particles.py and keeps the liquid's volume with the metavol module, in Blender's Python.

    blender -b --factory-startup --python tests/blender/liquid.py -- MODULE_DIR WORK_DIR

Writes WORK_DIR/positions.npy (the frames where the particles persist), scene.json (frame 0's balls), and
liquid.blend, in which both runs are imported as Blender metaballs keyed at every frame ("Kept", preserved;
"Lost", the positions alone) for an independent measure (tests/blender/liquid.sh), with WORK_DIR/liquid.json
saying what was done.
"""
import json
import os
import sys
import time

import bpy

module_dir, work = sys.argv[sys.argv.index("--") + 1:][:2]
sys.path.insert(0, module_dir)
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "scripts", "blender"))
import metavol  # noqa: E402
import metavol_particles as mvp  # noqa: E402

RESOLUTION = 16                        # cells along the domain's 2 m: cells of 0.125 m
CELL = 2.0 / RESOLUTION
FRAMES = 40                            # at 24 fps
RADIUS, DENSITY, THRESHOLD = 2.5 * CELL, 1.0, 4.0  # one ball per particle, Blender's kernel
TOLERANCE = 1e-3


def dam_break():
    """A 0.8 m block of liquid against a wall of a 2 m box, released at frame 1."""
    bpy.ops.wm.read_factory_settings(use_empty=True)
    scene = bpy.context.scene
    scene.frame_start, scene.frame_end = 1, FRAMES
    bpy.ops.mesh.primitive_cube_add(size=2.0)
    domain = bpy.context.active_object
    fluid = domain.modifiers.new("Fluid", "FLUID")
    fluid.fluid_type = "DOMAIN"
    d = fluid.domain_settings
    d.domain_type = "LIQUID"  # which gives the domain its FLIP particle system (use_flip_particles)
    d.resolution_max = RESOLUTION
    d.cache_directory = os.path.join(work, "cache")
    d.cache_type = "ALL"
    d.cache_frame_start, d.cache_frame_end = 1, FRAMES
    # Mantaflow's own format keeps the particles' order; no reseeding keeps their identity.
    d.cache_data_format = d.cache_particle_format = "UNI"
    d.particle_number, d.particle_min, d.particle_max, d.particle_randomness = 1, 0, 1000, 0.0
    bpy.ops.mesh.primitive_cube_add(size=0.8, location=(-0.55, 0.0, -0.55))
    block = bpy.context.active_object
    flow = block.modifiers.new("Fluid", "FLUID")
    flow.fluid_type = "FLOW"
    flow.flow_settings.flow_type = "LIQUID"
    flow.flow_settings.flow_behavior = "GEOMETRY"
    bpy.context.view_layer.update()
    scene.frame_set(1)
    with bpy.context.temp_override(object=domain, active_object=domain):
        bpy.ops.fluid.bake_all()
    return scene, domain, block


def main():
    start = time.monotonic()
    scene, domain, block = dam_break()
    baked = time.monotonic()
    frames = mvp.particle_frames(domain, scene, 1, FRAMES)
    first, stop = mvp.persistent_window(frames, max_step=2 * CELL)
    positions = mvp.positions_array(frames, first, stop).astype("float64")
    import numpy as np
    np.save(os.path.join(work, "positions.npy"), positions)
    s = metavol.Scene(centers=positions[0], radii=RADIUS, densities=DENSITY, kernel="blender", threshold=THRESHOLD)
    kept = metavol.animate(s, positions=positions, mode="global", tolerance=TOLERANCE)
    lost = metavol.animate(s, positions=positions, mode="none")
    animated = time.monotonic()
    # The run as Blender's own metaballs, keyed at every frame: the preserved one at a fine resolution, to
    # measure; the other coarser, since it only has to show the drift.
    for obj in (domain, block):
        bpy.data.objects.remove(obj)
    scene.frame_start, scene.frame_end = 1, len(positions)
    mvp.key_metaball("Kept", positions, kept.radii, kept.densities, THRESHOLD, 1, resolution=0.008)
    mvp.key_metaball("Lost", positions, lost.radii, lost.densities, THRESHOLD, 1, resolution=0.02)
    bpy.ops.wm.save_as_mainfile(filepath=os.path.join(work, "liquid.blend"))
    s.save(os.path.join(work, "scene.json"))
    report = {"counts": [len(f) for f in frames], "window": [first + 1, stop], "particles": positions.shape[1],
              "frames": positions.shape[0], "tolerance": TOLERANCE,
              "kept_volumes": kept.volumes.tolist(), "lost_volumes": lost.volumes.tolist(),
              "kept_drift_max": kept.drift_max, "lost_drift_max": lost.drift_max, "threshold": THRESHOLD,
              "seconds": {"bake": baked - start, "read_and_animate": animated - baked}}
    json.dump(report, open(os.path.join(work, "liquid.json"), "w"), indent=1)
    print(f"LIQUID {positions.shape[1]} particles persist over Blender frames {first + 1} to {stop}; "
          f"metavol drift {kept.drift_max:.2e} preserved, {lost.drift_max:.2e} with the positions alone; "
          f"bake {baked - start:.1f} s, read and animate {animated - baked:.1f} s")


main()
