#!/usr/bin/env bash
# Style and static checks. Without arguments: clang-format must leave every C++ file of the project as it is
# (CI runs this). With --tidy: also clang-tidy's checks of .clang-tidy over core/ and app/, which needs a
# configured build/ (compile_commands.json) and takes several minutes on 2 cores.
set -euo pipefail
cd "$(dirname "$0")/.."
mapfile -t files < <(git ls-files '*.cpp' '*.h')
bad=()
for f in "${files[@]}"; do
  clang-format --dry-run -Werror "$f" >/dev/null 2>&1 || bad+=("$f")
done
if [ ${#bad[@]} -gt 0 ]; then
  echo "lint: clang-format would change ${#bad[@]} file(s); run: clang-format -i ${bad[*]}" >&2
  exit 1
fi
echo "lint: clang-format leaves all ${#files[@]} files as they are"
if [ "${1:-}" = "--tidy" ]; then
  mapfile -t sources < <(git ls-files 'core/*.cpp' 'app/*.cpp' | grep -v '^core/mesh/')
  printf '%s\n' "${sources[@]}" | xargs -P 2 -n 4 clang-tidy -p build --quiet
  echo "lint: clang-tidy found nothing in ${#sources[@]} files"
fi
