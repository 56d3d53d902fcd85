"""Renders docs/screenshots/blender-round-trip.png with Blender's own renderer (Cycles, headless): the input
(top row) and MetaVol's output (bottom row) of the round trip at three frames, each stamped with the volume
of Blender's surface at that frame.

    blender -b --factory-startup --python tests/blender/render_comparison.py -- IN.blend OUT.blend PICTURE.png
"""
import os
import sys
import tempfile

import bmesh
import bpy

IN, OUT, PICTURE = sys.argv[sys.argv.index("--") + 1:][:3]
FRAMES = (1, 12, 24)
WIDTH, HEIGHT = 400, 300


def surface_volume(obj):
    evaluated = obj.evaluated_get(bpy.context.evaluated_depsgraph_get())
    bm = bmesh.new()
    bm.from_mesh(evaluated.to_mesh())
    bm.transform(obj.matrix_world)
    volume = bm.calc_volume(signed=False)
    bm.free()
    evaluated.to_mesh_clear()
    return volume


def stage(scene, obj):
    """A camera above the scene, a sun, a world light and a water-blue material."""
    camera = bpy.data.objects.new("Camera", bpy.data.cameras.new("Camera"))
    camera.location, camera.rotation_euler = (0.3, -9.0, 7.0), (0.91, 0.0, 0.0)
    camera.data.type, camera.data.ortho_scale = "ORTHO", 10.0
    scene.collection.objects.link(camera)
    scene.camera = camera
    sun = bpy.data.objects.new("Sun", bpy.data.lights.new("Sun", "SUN"))
    sun.rotation_euler = (0.6, 0.2, 0.4)
    sun.data.energy = 3.0
    scene.collection.objects.link(sun)
    scene.world = scene.world or bpy.data.worlds.new("World")
    scene.world.color = (0.8, 0.82, 0.85)
    material = bpy.data.materials.new("Water")
    material.diffuse_color = (0.15, 0.4, 0.85, 1.0)
    material.use_nodes = True
    material.node_tree.nodes["Principled BSDF"].inputs["Base Color"].default_value = (0.15, 0.4, 0.85, 1.0)
    obj.data.materials.append(material)
    scene.render.engine = "CYCLES"
    scene.cycles.samples = 32
    scene.cycles.use_denoising = False  # Debian builds Blender without OpenImageDenoise
    scene.cycles.device = "CPU"
    scene.render.resolution_x, scene.render.resolution_y = WIDTH, HEIGHT
    scene.render.resolution_percentage = 100
    scene.render.use_stamp = True
    scene.render.use_stamp_note = True
    for flag in ("date", "time", "render_time", "frame", "scene", "camera", "lens", "filename", "memory",
                 "hostname", "marker", "frame_range", "sequencer_strip"):
        setattr(scene.render, "use_stamp_" + flag, False)
    scene.render.stamp_font_size = 16
    scene.render.stamp_foreground, scene.render.stamp_background = (0, 0, 0, 1), (1, 1, 1, 0.7)


def render_row(path, label, folder):
    bpy.ops.wm.open_mainfile(filepath=path)
    scene = bpy.context.scene
    obj = bpy.data.objects["Drops"]
    stage(scene, obj)
    pictures = []
    for frame in FRAMES:
        scene.frame_set(frame)
        scene.render.stamp_note_text = f"{label}, frame {frame}: volume {surface_volume(obj):.3f}"
        scene.render.filepath = os.path.join(folder, f"{label}-{frame}.png")
        bpy.ops.render.render(write_still=True)
        pictures.append(list(bpy.data.images.load(scene.render.filepath).pixels))
    # Side by side: each pixel row of the strip is the same row of every picture in turn.
    strip = []
    for y in range(HEIGHT):
        for p in pictures:
            strip.extend(p[4 * WIDTH * y:4 * WIDTH * (y + 1)])
    return strip


with tempfile.TemporaryDirectory() as folder:
    rows = [render_row(OUT, "MetaVol", folder), render_row(IN, "input", folder)]  # pixel rows run bottom-up
    image = bpy.data.images.new("grid", width=WIDTH * len(FRAMES), height=HEIGHT * len(rows), alpha=True)
    image.pixels[:] = rows[0] + rows[1]
    image.filepath_raw = os.path.abspath(PICTURE)
    image.file_format = "PNG"
    image.save()
