"""Keys a Blender metaball object's radii and stiffnesses from `metavol animate --params`, into a new file
(docs/blender.md).

    blender -b FILE.blend --python scripts/blender/metavol_import.py -- \
        --object NAME --params PARAMS.csv --out OUT.blend [--frames A:B]

Row (k, i) of the params table keys element i at Blender frame A + k (A..B: --frames, default the scene's
frame range) with its adjusted R, over the object's scale, and q. The table must have exactly one row per
element and frame of A..B; anything else is refused before a file is written. FILE.blend is never
overwritten. Bad input: a message on stderr and exit code 2.
"""
import os
import sys

import bpy

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import metavol_blender as mvb  # noqa: E402


def main():
    parser = mvb.argument_parser("metavol_import.py", "Key a metaball object's R and q from metavol animate --params.",
                                 "the metaball object the scene was exported from",
                                 "the .blend file to write (never the open one)")
    parser.add_argument("--params", required=True, help="the table metavol animate --params wrote")
    args = parser.parse_args(mvb.script_arguments())
    scene = bpy.context.scene
    first, last = mvb.frame_range(args.frames, scene)
    obj = mvb.metaball_object(args.object)
    mvb.check_output(args.out)
    frames = last - first + 1
    table = mvb.read_params(args.params, len(obj.data.elements), frames)
    mvb.key_elements(obj, scene, table, first, frames)
    mvb.save_new_file(args.out)
    print(f"metavol_import: {args.out}: keyed {len(obj.data.elements)} elements over frames {first} to {last}")


mvb.run_script("metavol_import", main)
