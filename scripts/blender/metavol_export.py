"""Writes a MetaVol scene from a Blender metaball object (docs/blender.md).

    blender -b FILE.blend --python scripts/blender/metavol_export.py -- \
        --object NAME --out SCENE.json [--frames A:B]

The scene uses the kernel "blender", with each element's centre, radius and stiffness (and a capsule's
half-axis, which makes the scene version 2) in world space, and the centres sampled at every frame from A to B
(default: the scene's frame range) as MetaVol frames 0 .. B - A. Elements other than positive balls and
capsules are refused, naming them; nothing is written unless the whole scene is.
Bad input: a message on stderr and exit code 2.
"""
import os
import sys

import bpy

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import metavol_blender as mvb  # noqa: E402


def main():
    parser = mvb.argument_parser("metavol_export.py", "Write a MetaVol scene from a Blender metaball object.",
                                 "the metaball object", "the scene file to write (JSON)")
    args = parser.parse_args(mvb.script_arguments())
    scene = bpy.context.scene
    first, last = mvb.frame_range(args.frames, scene)
    obj = mvb.metaball_object(args.object)
    frames = mvb.export_scene(obj, scene, first, last, args.out)
    print(f"metavol_export: {args.out}: {len(obj.data.elements)} balls, {frames} frames ({first} to {last})")


mvb.run_script("metavol_export", main)
