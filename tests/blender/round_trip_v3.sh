#!/usr/bin/env bash
# The Blender round trip of a version 3 scene: a family of two metaball objects (tests/blender/make_mixed.py)
# with every element type, a negative element and a capsule whose axis turns, whose drops leave the body and
# one of which merges with it, goes through metavol_export.py, `metavol animate --params` and metavol_import.py:
# - the scene is version 3, holds both objects' elements (the basis's first) with every type, a negative
#   density and a turning track, and its field equals the threshold on Blender's own surface at every frame
#   (tests/blender/v3_field.py at the evaluated mesh's vertices);
# - OUT.blend's radii and stiffnesses at every frame, in both objects, are the params table's, and the negative
#   element keeps its sign;
# - the volume of Blender's surface of OUT.blend stays within 1 % of frame 1's, while the input's drifts more.
# - an animated radius and a rotation keyed so that Blender draws an element squashed are refused (exit 2);
# - the add-on (its zip, in a throw-away user folder), pressed on the member "Mix.001", keys both objects as the
#   import does: through the executable, and in-process when MODULE_DIR holds the metavol module.
# Usage: round_trip_v3.sh METAVOL BLENDER [MODULE_DIR]   (METAVOL "-": the export's checks alone)
set -euo pipefail
metavol=$1
[ "$metavol" = - ] || metavol=$(realpath "$metavol")
blender=$2
module=${3:+$(realpath "$3")}
here=$(cd "$(dirname "$0")" && pwd)
scripts=$(cd "$here/../../scripts/blender" && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"
run() { "$blender" -b --factory-startup --python-exit-code 1 "$@" 2>&1; }
fail() { echo "round_trip_v3: $*" >&2; exit 1; }

run --python "$here/make_mixed.py" -- "$work/in.blend" >/dev/null || fail "make_mixed.py failed"
# Asked for the member: the export takes the whole family.
run in.blend --python "$scripts/metavol_export.py" -- --object Mix.001 --out scene.json >export.log ||
  fail "export failed: $(tail -3 export.log)"
grep -q '10 balls, 24 frames (1 to 24), from "Mix", "Mix.001"' export.log || fail "export: $(grep metavol_export export.log)"
run in.blend --python "$here/frame_check.py" -- Mix --scene scene.json | grep '^\(VOLUME\|FIELD\)' >in-frames.txt ||
  fail "frame_check.py failed on in.blend"
/usr/bin/python3 - <<'PY'
import json
scene = json.load(open("scene.json"))
assert scene["version"] == 3, f"version {scene['version']}"
side = scene["blender"]
assert side["object"] == "Mix" and side["objects"] == ["Mix", "Mix.001"], side
assert side["elements"] == [["Mix", i] for i in range(9)] + [["Mix.001", 0]], side["elements"]
types = [b.get("type", "ball") for b in scene["balls"]]
assert sorted(set(types)) == ["ball", "capsule", "cube", "ellipsoid", "plane"], types
assert [b["density"] < 0 for b in scene["balls"]].count(True) == 1, "one negative element"
turning = [t["ball"] for t in scene["animation"]["tracks"] if "rotation" in t["keys"][0]]
assert turning == [3], f"turning tracks {turning}"
worst = max(float(line.split()[2]) for line in open("in-frames.txt") if line.startswith("FIELD"))
print(f"round_trip_v3: export: the scene's field at Blender's surface, worst frame: |F - T| / T = {worst:.2e}")
assert worst < 5e-3, f"|F - T| / T = {worst} on Blender's surface (its vertices at resolution 0.04 are good to about 2e-3)"
PY

# Refused: an animated radius, and a rotation keyed at frames 1 and 24 only (squashed in between).
refused() { # NAME PATTERN EXPR
  local status=0
  run in.blend --python-expr "import bpy; $3; bpy.ops.wm.save_as_mainfile(filepath='$work/$1.blend')" >/dev/null ||
    fail "$1: could not build $1.blend"
  "$blender" -b --factory-startup "$1.blend" --python "$scripts/metavol_export.py" -- --object Mix --out "$1.json" \
    >"$1.log" 2>&1 || status=$?
  [ "$status" -eq 2 ] || fail "$1: exit $status, expected 2"
  grep -q "$2" "$1.log" || fail "$1: no message matching '$2': $(tail -2 "$1.log")"
  [ ! -e "$1.json" ] || fail "$1: $1.json was written"
}
refused radius 'object "Mix" element 0: its radius or stiffness changes at frame 2' \
  "e = bpy.data.objects['Mix'].data.elements[0]; e.keyframe_insert('radius', frame=1); e.radius = 1.0; e.keyframe_insert('radius', frame=24)"
refused squashed 'element 3.s rotation at frame 2 .* is not a unit quaternion' \
  "curves = [c for c in bpy.data.objects['Mix'].data.animation_data.action.fcurves if c.data_path == 'elements[3].rotation']; \
[c.keyframe_points.remove(c.keyframe_points[1]) for c in curves for _ in range(len(c.keyframe_points) - 2)]"

if [ "$metavol" = - ]; then
  echo "round_trip_v3: passed (export only: no metavol given)"
  exit 0
fi
"$metavol" animate scene.json --params params.csv --quiet >animate.log || fail "metavol animate: $(tail -3 animate.log)"
run in.blend --python "$scripts/metavol_import.py" -- --object Mix --params params.csv --scene scene.json \
  --out out.blend >import.log || fail "import failed: $(tail -3 import.log)"
grep -q "keyed 10 elements of 2 objects" import.log || fail "import: $(grep metavol_import import.log)"
run out.blend --python "$here/element_table.py" -- Mix Mix.001 | grep '^ELEMENT' >elements.txt ||
  fail "element_table.py failed on out.blend"
run out.blend --python "$here/frame_check.py" -- Mix | grep '^VOLUME' >out-frames.txt || fail "frame_check.py failed on out.blend"

/usr/bin/python3 - <<'PY'
import csv, json
scene = json.load(open("scene.json"))
ball_of = {(name, i): b for b, (name, i) in enumerate(scene["blender"]["elements"])}
params = {(int(r["frame"]), int(r["ball"])): r for r in csv.DictReader(open("params.csv"))}
assert len(params) == 10 * 24, len(params)
seen = 0
for line in open("elements.txt"):
    _, frame, i, radius, stiffness, name = line.split()
    row = params[(int(frame) - 1, ball_of[(name, int(i))])]
    want_r, want_q = float(row["radius"]), abs(float(row["density"]))
    for got, want in ((float(radius), want_r), (float(stiffness), want_q)):  # Blender keeps 32-bit floats
        assert abs(got - want) <= 1e-6 * want, f"frame {frame} {name} element {i}: {got} in OUT.blend, {want} in params"
    seen += 1
assert seen == 10 * 24, seen
negative = [(k, r) for (k, b), r in params.items() if b == 4]
assert all(float(r["density"]) < 0 for _, r in negative), "the negative element's density in the params"
def volumes(path):
    v = [float(line.split()[2]) for line in open(path) if line.startswith("VOLUME")]
    assert len(v) == 24, path
    return v
vin, vout = volumes("in-frames.txt"), volumes("out-frames.txt")
din = max(abs(x / vin[0] - 1) for x in vin)
dout = max(abs(x / vout[0] - 1) for x in vout)
print(f"round_trip_v3: Blender's surface drifts {100 * din:.2f} % in the input "
      f"({vin[0]:.5f} to {vin[-1]:.5f}), {100 * dout:.3f} % after MetaVol ({vout[0]:.5f} to {vout[-1]:.5f})")
assert dout < 0.01, f"the output drifts {dout}"
assert din > 0.03 and din > 5 * dout, f"the input drifts only {din} (output {dout})"
PY

# The add-on, pressed on the member: it exports the family, runs metavol and keys both objects.
export BLENDER_USER_CONFIG="$work/config" BLENDER_USER_SCRIPTS="$work/scripts"
/usr/bin/python3 "$scripts/make_addon.py" "$work/metavol_blender.zip" >/dev/null
addon() { # LOG EXECUTABLE [MODULE]
  run in.blend --python-expr "
import bpy, sys
sys.path.insert(0, '${3:-}') if '${3:-}' else None
bpy.ops.preferences.addon_install(filepath='$work/metavol_blender.zip')
bpy.ops.preferences.addon_enable(module='metavol_blender')
bpy.context.preferences.addons['metavol_blender'].preferences.executable = '$2'
bpy.context.view_layer.objects.active = bpy.data.objects['Mix.001']
result = bpy.ops.metavol.keep_volume('EXEC_DEFAULT')
bpy.context.scene.frame_set(24)
mix, member = bpy.data.objects['Mix'], bpy.data.objects['Mix.001']
print('ADDON', result, mix.data.elements[5].radius * mix.scale[0], member.data.elements[0].radius * member.scale[0],
      mix.data.elements[4].stiffness)
" >"$1" || fail "the add-on's button failed: $(grep -m1 'Error' "$1")"
  grep -q "ADDON {'FINISHED'}" "$1" || fail "the add-on's button did not finish: $(tail -5 "$1")"
}
addon addon.log "$metavol"
/usr/bin/python3 - <<'PY'
import csv
rows = {(r["frame"], r["ball"]): r for r in csv.DictReader(open("params.csv"))}
line = next(line for line in open("addon.log") if line.startswith("ADDON")).split()
for got, (ball, column) in zip(line[-3:], (("5", "radius"), ("9", "radius"), ("4", "density"))):
    want = abs(float(rows[("23", ball)][column]))
    assert abs(float(got) - want) <= 1e-6 * want, f"add-on keyed {got} for ball {ball}'s {column}, params {want}"
PY
if [ -n "$module" ]; then
  addon addon-module.log /nonexistent/metavol "$module"
  grep -q "(in-process)" addon-module.log || fail "the add-on did not run in-process: $(tail -5 addon-module.log)"
  [ "$(grep '^ADDON' addon-module.log)" = "$(grep '^ADDON' addon.log)" ] ||
    fail "in-process keys differ: $(grep '^ADDON' addon-module.log) against $(grep '^ADDON' addon.log)"
fi
echo "round_trip_v3: passed"
