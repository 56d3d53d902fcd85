#!/usr/bin/env bash
# Installs what is missing, builds, and opens MetaVol on the bundled default scene (data/default.json).
# Extra arguments go to metavol, e.g. `scripts/run.sh volume data/sheet-38.json`.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release > /dev/null
cmake --build build -j2 --target metavol
exec build/bin/metavol "$@"
