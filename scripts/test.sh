#!/usr/bin/env bash
# Installs what is missing, builds, and runs every test (ctest). The README's test command.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release
cmake --build build -j2
(
  cd build
  # The window's tests need a display: Xvfb on Mesa's llvmpipe.
  if command -v xvfb-run >/dev/null; then
    xvfb-run -a -s "-screen 0 1600x1000x24" ctest --output-on-failure -j2
  else
    ctest --output-on-failure -j2
  fi
)
# Sanitizers (ASan+UBSan over the core and CLI tests) and a bounded libFuzzer run.
bash scripts/reliability.sh
