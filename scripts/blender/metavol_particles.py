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


def key_metaball(name, positions, radii, densities, threshold, first_frame, resolution):
    """A new metaball object with one ball element per particle, whose centre (positions (frames, N, 3)),
    radius and stiffness (radii and densities (frames, N), as metavol.animate returns them) are keyed at
    every frame from first_frame on: a preserved particle run, drawn by Blender's own metaballs (field
    stiffness * (1 - r^2 / R^2)^3, MetaVol's kernel "blender"). Refuses stiffnesses past Blender's maximum,
    which Blender would clamp without a word."""
    import bpy
    data = bpy.data.metaballs.new(name)
    stiffness_max = bpy.types.MetaElement.bl_rna.properties["stiffness"].hard_max
    if float(np.max(densities)) > stiffness_max:
        raise ValueError(f"a density of {float(np.max(densities)):g} is past Blender's maximum stiffness "
                         f"{stiffness_max:g}")
    data.threshold = threshold
    data.resolution = data.render_resolution = resolution
    obj = bpy.data.objects.new(name, data)
    bpy.context.scene.collection.objects.link(obj)
    elements = [data.elements.new(type="BALL") for _ in range(positions.shape[1])]
    for k in range(positions.shape[0]):
        for i, e in enumerate(elements):
            e.co, e.radius, e.stiffness = positions[k, i], radii[k, i], densities[k, i]
            for member in ("co", "radius", "stiffness"):
                e.keyframe_insert(member, frame=first_frame + k)
    return obj
