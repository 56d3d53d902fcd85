#!/usr/bin/env bash
# The Blender round trip with Debian's blender: a .blend of twelve elements (two of them capsules)
# whose drops pull away from a body goes through metavol_export.py, `metavol animate --params` and metavol_import.py, and then:
# - the exported centres, radii, stiffnesses and capsule axes match the elements at every frame (against
#   centres and axes the builder computed in plain arithmetic, not from Blender's matrices);
# - OUT.blend's radii and stiffnesses at every frame are the params table's;
# - the volume of Blender's own surface of OUT.blend stays within 1 % of frame 1's on every frame, while the
#   input's drifts by more than 5 %;
# - bad input (a non-uniform object scale, a params table for another object, --out naming the input) is refused
#   with exit code 2 and writes nothing;
# - the add-on, installed from its zip (scripts/blender/make_addon.py) into a throw-away user folder, keys the
#   same object from its button.
# - with the metavol module on Blender's path (MODULE_DIR), the add-on runs in-process and keys the same.
# Usage: round_trip.sh METAVOL BLENDER [MODULE_DIR]
set -euo pipefail
metavol=$(realpath "$1")
blender=$2
module=${3:+$(realpath "$3")}
here=$(cd "$(dirname "$0")" && pwd)
scripts=$(cd "$here/../../scripts/blender" && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"
export BLENDER_USER_CONFIG="$work/config" BLENDER_USER_SCRIPTS="$work/scripts"
run() { "$blender" -b --factory-startup "$@" 2>&1; }
fail() { echo "round_trip: $*" >&2; exit 1; }

run --python "$here/make_drops.py" -- "$work/in.blend" >/dev/null
run in.blend --python "$scripts/metavol_export.py" -- --object Drops --out scene.json | grep -q "12 balls, 24 frames" ||
  fail "export did not report 12 balls and 24 frames"
"$metavol" animate scene.json --params params.csv --quiet >/dev/null
run in.blend --python "$scripts/metavol_import.py" -- --object Drops --params params.csv --out out.blend |
  grep -q "keyed 12 elements" || fail "import did not key 12 elements"
run out.blend --python "$here/element_table.py" -- Drops | grep '^ELEMENT' >elements.txt
run in.blend --python "$here/mesh_volumes.py" -- Drops | grep '^VOLUME' >in-volumes.txt
run out.blend --python "$here/mesh_volumes.py" -- Drops | grep '^VOLUME' >out-volumes.txt

python3 - <<'PY'
import csv, json
expected = json.load(open("in.expected.json"))
scene = json.load(open("scene.json"))
assert scene["kernel"] == "blender" and scene["animation"]["frames"] == 24, "kernel or frame count"
assert scene["version"] == 2, "a scene with capsules is version 2"
tracks = {t["ball"]: t["keys"] for t in scene["animation"]["tracks"]}
assert sorted(tracks) == [8, 9, 10, 11], f"moving balls {sorted(tracks)}"
close = lambda a, b: abs(a - b) <= 1e-5 * max(1.0, abs(b))
for k, centres in enumerate(expected["centres"]):
    for i, c in enumerate(centres):
        got = tracks[i][k]["center"] if i in tracks else scene["balls"][i]["center"]
        assert all(close(a, b) for a, b in zip(got, c)), f"frame {k} ball {i}: exported {got}, expected {c}"
for i, ball in enumerate(scene["balls"]):
    assert close(ball["radius"], expected["radius"][i]) and ball["density"] == expected["stiffness"], f"ball {i}"
    want = expected["axes"][i]
    got = ball.get("axis")
    assert (got is None) == (want is None), f"ball {i}: axis {got}, expected {want}"
    assert want is None or all(close(a, b) for a, b in zip(got, want)), f"ball {i}: axis {got}, expected {want}"
params = {(int(r["frame"]), int(r["ball"])): r for r in csv.DictReader(open("params.csv"))}
for line in open("elements.txt"):
    _, frame, i, radius, stiffness = line.split()
    row = params[(int(frame) - 1, int(i))]
    # Blender keeps radius and stiffness as 32-bit floats.
    for got, want in ((float(radius), float(row["radius"])), (float(stiffness), float(row["density"]))):
        assert abs(got - want) <= 1e-6 * want, f"frame {frame} element {i}: {got} in OUT.blend, {want} in params"
assert len(params) == 12 * 24 and len(open("elements.txt").readlines()) == 12 * 24
def drift(path):
    v = [float(line.split()[2]) for line in open(path)]
    assert len(v) == 24, path
    return max(abs(x / v[0] - 1) for x in v)
din, dout = drift("in-volumes.txt"), drift("out-volumes.txt")
print(f"round_trip: Blender's surface drifts {100 * din:.2f} % in the input, {100 * dout:.3f} % after MetaVol")
assert din > 0.05, f"the input drifts only {din}"
assert dout < 0.01, f"the output drifts {dout}"
PY

# Bad input: exit code 2, a message naming the problem, and no file.
refused() { # NAME PATTERN FILE-THAT-MUST-NOT-EXIST COMMAND...
  local name=$1 pattern=$2 file=$3
  shift 3
  local status=0
  "$@" >"$name.log" 2>&1 || status=$?
  [ "$status" -eq 2 ] || fail "$name: exit $status, expected 2"
  grep -q "$pattern" "$name.log" || fail "$name: no message matching '$pattern': $(cat "$name.log")"
  [ ! -e "$file" ] || fail "$name: $file was written"
}
run in.blend --python-expr "import bpy; bpy.data.objects['Drops'].scale = (1.25, 1.25, 2.0); \
bpy.ops.wm.save_as_mainfile(filepath='$work/stretched.blend')" >/dev/null
refused stretched 'object "Drops" at frame 1: its transform is not a rotation times one uniform scale' stretched.json \
  "$blender" -b --factory-startup stretched.blend --python "$scripts/metavol_export.py" -- --object Drops --out stretched.json
head -n 100 params.csv >short.csv
refused short-params "short.csv: 99 rows for 12 elements x 24 frames" short.blend \
  "$blender" -b --factory-startup in.blend --python "$scripts/metavol_import.py" -- --object Drops --params short.csv --out short.blend
sum=$(md5sum in.blend)
refused overwrite "is the input file" nothing.blend \
  "$blender" -b --factory-startup in.blend --python "$scripts/metavol_import.py" -- --object Drops --params params.csv --out in.blend
[ "$(md5sum in.blend)" = "$sum" ] || fail "in.blend changed"

# The add-on: built as a zip, installed and enabled in the throw-away user folder, its button run on the object.
python3 "$scripts/make_addon.py" "$work/metavol_blender.zip" >/dev/null
run in.blend --python-expr "
import bpy, sys
bpy.ops.preferences.addon_install(filepath='$work/metavol_blender.zip')
bpy.ops.preferences.addon_enable(module='metavol_blender')
bpy.context.preferences.addons['metavol_blender'].preferences.executable = '$metavol'
obj = bpy.data.objects['Drops']
bpy.context.view_layer.objects.active = obj
result = bpy.ops.metavol.keep_volume('EXEC_DEFAULT')
scene = bpy.context.scene
scene.frame_set(24)
print('ADDON', result, obj.data.elements[8].radius * obj.scale[0])
" >addon.log
grep -q "ADDON {'FINISHED'}" addon.log || fail "the add-on's button did not finish: $(tail -5 addon.log)"
python3 - <<'PY'
import csv
row = next(r for r in csv.DictReader(open("params.csv")) if r["frame"] == "23" and r["ball"] == "8")
got = float(next(line for line in open("addon.log") if line.startswith("ADDON")).split()[-1])
assert abs(got - float(row["radius"])) <= 1e-6 * got, f"add-on keyed {got}, params {row['radius']}"
PY

# The add-on again with the metavol module on Blender's path: it runs MetaVol in-process, with the same keys.
if [ -n "$module" ]; then
  run in.blend --python-expr "
import bpy, sys
sys.path.insert(0, '$module')
bpy.ops.preferences.addon_install(filepath='$work/metavol_blender.zip')
bpy.ops.preferences.addon_enable(module='metavol_blender')
bpy.context.preferences.addons['metavol_blender'].preferences.executable = '/nonexistent/metavol'
obj = bpy.data.objects['Drops']
bpy.context.view_layer.objects.active = obj
result = bpy.ops.metavol.keep_volume('EXEC_DEFAULT')
bpy.context.scene.frame_set(24)
print('ADDON', result, obj.data.elements[8].radius * obj.scale[0])
" >addon-module.log
  grep -q "(in-process)" addon-module.log || fail "the add-on did not run in-process: $(tail -5 addon-module.log)"
  [ "$(grep '^ADDON' addon-module.log)" = "$(grep '^ADDON' addon.log)" ] ||
    fail "in-process keys differ: $(grep '^ADDON' addon-module.log) against $(grep '^ADDON' addon.log)"
fi
echo "round_trip: passed"
