"""Keys a Blender metaball family's radii and stiffnesses from `metavol animate --params`, into a new file
(docs/blender.md).

    blender -b FILE.blend --python scripts/blender/metavol_import.py -- \
        --object NAME --params PARAMS.csv --out OUT.blend [--frames A:B] [--scene SCENE.json]

NAME is any object of the family the scene was exported from. Row (k, i) of the params table keys ball i
(the export's order: the basis object's visible elements, then each other member's, by name) at Blender frame
A + k (A..B: --frames, default the scene's frame range) with its adjusted R, over its object's scale, and |q|
as the stiffness; nothing else is keyed. The table must have exactly one row per ball and frame of A..B, and
with --scene, the scene's record of its elements must be this family's; anything else is refused before a
file is written. FILE.blend is never overwritten. Bad input: a message on stderr and exit code 2.
"""
import os
import sys

import bpy

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import metavol_io as mvb  # noqa: E402


def main():
    parser = mvb.argument_parser("metavol_import.py", "Key a metaball family's R and q from metavol animate --params.",
                                 "a metaball object of the family the scene was exported from",
                                 "the .blend file to write (never the open one)")
    parser.add_argument("--params", required=True, help="the table metavol animate --params wrote")
    parser.add_argument("--scene", help="the exported scene, to check that it is this family's")
    args = parser.parse_args(mvb.script_arguments())
    scene = bpy.context.scene
    first, last = mvb.frame_range(args.frames, scene)
    obj = mvb.metaball_object(args.object)
    mvb.check_output(args.out)
    objects = mvb.family(obj, scene)
    balls = mvb.layout(objects)
    if args.scene:
        mvb.check_scene_layout(args.scene, balls)
    frames = last - first + 1
    table = mvb.read_params(args.params, len(balls), frames)
    mvb.key_elements(balls, scene, table, first, frames)
    mvb.save_new_file(args.out)
    print(f"metavol_import: {args.out}: keyed {len(balls)} elements of {len(objects)} object"
          f"{'s' if len(objects) > 1 else ''} over frames {first} to {last}")


mvb.run_script("metavol_import", main)
