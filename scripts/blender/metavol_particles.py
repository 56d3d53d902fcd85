"""Particles from Blender as MetaVol positions: every particle's centre at every frame, one (frames, N, 3)
array (docs/blender.md, "Liquids from a simulation").

MetaVol's positions need the same particles in the same order in every frame. Blender's particle systems
keep their particles' order; Mantaflow's liquid (FLIP) particles keep it only when its cache is written in
its own .uni format (an OpenVDB cache stores points by voxel) and while no particle is seeded or deleted.
particle_frames reads what there is; persistent_window finds the frames where the particles persist.
"""
import numpy as np


def particle_locations(obj, depsgraph, system=0):
    """The world-space locations, (n, 3) float32, of an object's particle system at the current frame, from
    the evaluated object (a liquid domain's particles exist only there)."""
    evaluated = obj.evaluated_get(depsgraph)
    if len(evaluated.particle_systems) <= system:
        raise ValueError(f'object "{obj.name}" has no particle system {system}')
    particles = evaluated.particle_systems[system].particles
    flat = np.zeros(len(particles) * 3, dtype=np.float32)
    particles.foreach_get("location", flat)
    return flat.reshape(-1, 3)


def particle_frames(obj, scene, first, last, system=0):
    """The particles' locations at every frame from first to last (both included), as a list of arrays."""
    frames = []
    for frame in range(first, last + 1):
        scene.frame_set(frame)
        import bpy  # only inside Blender; the rest of this module is plain NumPy
        frames.append(particle_locations(obj, bpy.context.evaluated_depsgraph_get(), system))
    return frames


def persistent_window(frames, max_step):
    """The longest run of frames (start, stop), stop excluded, in which the particles persist: the count
    holds, and no particle moves more than max_step between frames when matched by its index (a reordered
    or reseeded system jumps). (0, 0) when no two frames qualify."""
    best, start = (0, 0), 0
    for k in range(1, len(frames) + 1):
        same = (k < len(frames) and len(frames[k]) == len(frames[k - 1]) and len(frames[k]) > 0
                and float(np.max(np.linalg.norm(frames[k] - frames[k - 1], axis=1))) <= max_step)
        if not same:
            if k - start > best[1] - best[0]:
                best = (start, k)
            start = k
    return best if best[1] - best[0] >= 2 else (0, 0)


def positions_array(frames, start, stop):
    """Frames start .. stop - 1 as one C-ordered (frames, N, 3) array: what metavol.animate(positions=) and
    metavol animate --positions (after numpy.save) take."""
    return np.ascontiguousarray(np.stack(frames[start:stop]))
