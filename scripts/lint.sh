#!/usr/bin/env bash
# Style and static checks. Without arguments: clang-format must leave every C++ file of the project as it is,
# and each ui/ layer includes only itself and the layers before it (frame <- view <- panels <- window); CI runs
# both. With --tidy: also clang-tidy's checks of .clang-tidy over core/, ui/ and app/, which needs a configured
# build/ (compile_commands.json) and takes several minutes on 2 cores.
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
layers=(frame view panels window)
upward=()
for i in "${!layers[@]}"; do
  above=("${layers[@]:i+1}")
  [ ${#above[@]} -eq 0 ] && continue
  pattern="#include \"ui/($(IFS='|'; echo "${above[*]}"))/"
  while IFS= read -r hit; do upward+=("$hit"); done < <(git grep -nE "$pattern" -- "ui/${layers[i]}/" || true)
done
if [ ${#upward[@]} -gt 0 ]; then
  echo "lint: a ui/ layer includes a layer above it (frame <- view <- panels <- window):" >&2
  printf '  %s\n' "${upward[@]}" >&2
  exit 1
fi
if git ls-files 'ui/*.cpp' 'ui/*.h' | grep -qv '^ui/[a-z]*/'; then
  echo "lint: every ui/ source belongs in one of ui/{${layers[*]}}/" >&2
  exit 1
fi
echo "lint: each ui/ layer includes only itself and the layers before it"
if [ "${1:-}" = "--tidy" ]; then
  mapfile -t sources < <(git ls-files 'core/*.cpp' 'ui/*.cpp' 'app/*.cpp')
  printf '%s\n' "${sources[@]}" | xargs -P 2 -n 4 clang-tidy -p build --quiet
  echo "lint: clang-tidy found nothing in ${#sources[@]} files"
fi
