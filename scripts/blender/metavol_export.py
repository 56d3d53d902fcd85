"""Writes a MetaVol scene from a Blender metaball object and its family (docs/blender.md).

    blender -b FILE.blend --python scripts/blender/metavol_export.py -- \
        --object NAME --out SCENE.json [--frames A:B]

NAME may be any object of the family (the metaball objects Blender draws as one surface: "Drops",
"Drops.001", ...); the scene holds all of them, the basis object's elements first, then the others' in the
order of their names, each element in world space with its type, size and rotation, and its centre and
rotation sampled at every frame from A to B (default: the scene's frame range) as MetaVol frames 0 .. B - A.
Nothing is written unless the whole scene is. Bad input: a message on stderr and exit code 2.
"""
import os
import sys

import bpy

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import metavol_io as mvb  # noqa: E402


def main():
    parser = mvb.argument_parser("metavol_export.py", "Write a MetaVol scene from a Blender metaball family.",
                                 "a metaball object of the family", "the scene file to write (JSON)")
    args = parser.parse_args(mvb.script_arguments())
    scene = bpy.context.scene
    first, last = mvb.frame_range(args.frames, scene)
    obj = mvb.metaball_object(args.object)
    objects, balls, frames = mvb.export_scene(obj, scene, first, last, args.out)
    print(f"metavol_export: {args.out}: {len(balls)} balls, {frames} frames ({first} to {last}), from "
          + ", ".join(f'"{o.name}"' for o in objects))


mvb.run_script("metavol_export", main)
