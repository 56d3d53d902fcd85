#!/usr/bin/env bash
# Field identity (tests/blender/field_identity.py): for every element type, a negative element, turning
# elements and a family of two objects, the exported scene's field equals the threshold on Blender's own
# surface, and metavol's volume agrees with Blender's mesh volume extrapolated to a zero cell edge.
# Usage: field_identity.sh METAVOL BLENDER   (METAVOL "-": the export's checks alone)
set -euo pipefail
blender=$2
here=$(cd "$(dirname "$0")" && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
extra=()
[ "$1" = - ] || extra=(--metavol "$(realpath "$1")")
status=0
"$blender" -b --factory-startup --python-exit-code 1 --python "$here/field_identity.py" -- --work "$work" \
  "${extra[@]}" >"$work/log" 2>&1 || status=$?
grep -E '^(FIELD|field_identity)' "$work/log" || true
if [ "$status" -ne 0 ]; then
  grep -q '^field_identity: FAILED' "$work/log" || tail -20 "$work/log" >&2
  echo "field_identity: failed (exit $status)" >&2
  exit 1
fi
