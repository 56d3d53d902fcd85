#!/usr/bin/env bash
# Installs what is missing, builds, and runs every test (ctest). The README's test command.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
# Style first: it takes a second, and a format diff fails the run.
bash scripts/lint.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DMETAVOL_STRICT_WARNINGS=ON
cmake --build build -j2
# Static checks over core/ and app/ (.clang-tidy), on the build's compile_commands.json.
bash scripts/lint.sh --tidy
(
  cd build
  # The window's tests need a display: Xvfb on Mesa's llvmpipe.
  if command -v xvfb-run >/dev/null; then
    xvfb-run -a -s "-screen 0 1600x1000x24" ctest --output-on-failure -j2
  else
    ctest --output-on-failure -j2
  fi
)
# Installed as a user gets it: cmake --install, then the .deb (cpack), each run from outside the source tree.
prefix=$(mktemp -d)
trap 'rm -rf "$prefix"' EXIT
cmake --install build --prefix "$prefix" >/dev/null
(cd / && "$prefix/bin/metavol" volume "$prefix/share/metavol/data/sheet-38.json" --quiet --json >/dev/null)
(cd / && "$prefix/bin/metavol" gui --help | grep -q "default: $prefix/share/metavol/data/default.json")
for f in share/applications/metavol.desktop share/icons/hicolor/scalable/apps/metavol.svg share/doc/metavol/docs/cli.md; do
  test -s "$prefix/$f" || { echo "cmake --install left out $f" >&2; exit 1; }
done
# The Python module where Debian's Python looks: PREFIX/lib/python3.X/dist-packages here, /usr/lib/python3 in the .deb.
if grep -q '^METAVOL_PYTHON:BOOL=ON' build/CMakeCache.txt; then
  (cd / && PYTHONPATH=$(echo "$prefix"/lib/python3.*/dist-packages) /usr/bin/python3 -c "import metavol")
fi
(cd build && cpack -G DEB >/dev/null && dpkg-deb -f metavol_*.deb Depends | grep -q libvtk9.1)
if grep -q '^METAVOL_PYTHON:BOOL=ON' build/CMakeCache.txt; then
  (cd build && dpkg-deb -c metavol_*.deb | grep './usr/lib/python3/dist-packages/metavol\.' >/dev/null)
fi
# The command line without Qt (-DMETAVOL_GUI=OFF): volume, graph, animate and mesh, and their tests.
cmake -S . -B build-cli -DCMAKE_BUILD_TYPE=Release -DMETAVOL_GUI=OFF >/dev/null
cmake --build build-cli -j2 --target metavol metavol_cli_tests metavol_mesh_tests
if ldd build-cli/bin/metavol | grep -qi libQt; then
  echo "build-cli/bin/metavol links Qt although it was configured without the window" >&2
  exit 1
fi
(cd build-cli && ctest --output-on-failure -j2 -L 'cli|mesh')
# Sanitizers (ASan+UBSan over the core and CLI tests) and a bounded libFuzzer run.
bash scripts/reliability.sh
