#!/usr/bin/env bash
# A liquid that nobody here wrote: Mantaflow's FLIP dam break, baked headless at a low resolution, whose own
# particles (in the frames where they persist) become a positions array for metavol.animate, run in
# Blender's Python with a fixed R per particle. Then:
# - the same positions through metavol animate --positions give the module's numbers, bit for bit;
# - the run, imported into Blender as a metaball object keyed at every frame (metavol_particles.key_metaball),
#   has a surface (Blender's own, polygonized at 0.008 and measured by bmesh) that stays within tau of frame
#   0's on every third frame;
# - and the liquid with the positions alone drifts by far more (its surface measured the same way).
# Usage: liquid.sh METAVOL MODULE_DIR BLENDER
set -euo pipefail
metavol=$(realpath "$1")
module=$(realpath "$2")
blender=$3
here=$(cd "$(dirname "$0")" && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
export BLENDER_USER_CONFIG="$work/config" BLENDER_USER_SCRIPTS="$work/scripts"
run() { "$blender" -b --factory-startup "$@" 2>&1; }
fail() { echo "liquid: $*" >&2; exit 1; }

run --python "$here/liquid.py" -- "$module" "$work" | grep '^LIQUID' || fail "the bake or the animation failed"
tolerance=$(python3 -c "import json; print(json.load(open('$work/liquid.json'))['tolerance'])")
"$metavol" animate "$work/scene.json" --positions "$work/positions.npy" --mode global --tolerance "$tolerance" \
  --json --quiet >"$work/cli.json"
run "$work/liquid.blend" --python "$here/liquid_volumes.py" -- Kept 3 | grep '^VOLUME' >"$work/kept.txt"
run "$work/liquid.blend" --python "$here/liquid_volumes.py" -- Lost 3 | grep '^VOLUME' >"$work/lost.txt"

cd "$work"
python3 - <<'PY'
import json
report, cli = json.load(open("liquid.json")), json.load(open("cli.json"))
tau = report["tolerance"]
assert report["frames"] >= 24, f"the particles persist over {report['frames']} frames only: {report['counts']}"
assert (cli["frames"], cli["volume_last"], cli["drift_max"]) == (
    report["frames"], report["kept_volumes"][-1], report["kept_drift_max"]), "the CLI and the module differ"
volumes = lambda name: {int(k): float(v) for _, k, v in (line.split() for line in open(name))}
kept, lost = volumes("kept.txt"), volumes("lost.txt")
kept_drift = max(abs(v - kept[0]) / kept[0] for v in kept.values())
lost_drift = max(abs(v - lost[0]) / lost[0] for v in lost.values())
print(f"liquid: {report['particles']} FLIP particles over Blender frames {report['window'][0]} to "
      f"{report['window'][1]}; Blender's surface drifts {kept_drift:.2e} preserved (tau {tau:g}), "
      f"{lost_drift:.1%} with the positions alone; metavol's own measure {report['kept_drift_max']:.2e}")
assert kept_drift <= tau, f"the preserved surface drifts {kept_drift:.2e} > tau {tau:g}: {kept}"
assert lost_drift > 20 * tau, f"the positions alone drift only {lost_drift:.2e}: the test shows nothing"
PY
