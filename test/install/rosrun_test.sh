#!/usr/bin/env bash
# rosrun finds every executable of the package, once, in a build's devel
# space: the compiled ones (BUILD/devel/lib/nmr_deliberation) and the
# scripts (scripts/). rosrun skips everything under the package's own
# build/ folder, so this fails for a build inside the package.
#   test/install/rosrun_test.sh BUILD
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
build=$(cd "${1:?usage: rosrun_test.sh BUILD}" && pwd)
set +u
# shellcheck disable=SC1091
source "$build/devel/setup.bash"
set -u
names=()
for file in "$build"/devel/lib/nmr_deliberation/* "$root"/scripts/*; do
  if [ -f "$file" ] && [ -x "$file" ]; then names+=("$(basename "$file")"); fi
done
mapfile -t names < <(printf '%s\n' "${names[@]}" | sort -u)
if [ "${#names[@]}" -lt 10 ]; then
  echo "rosrun_test: only ${#names[@]} executables in $build and scripts/" >&2
  exit 1
fi
failed=0
for name in "${names[@]}"; do
  # --prefix echo: rosrun prints the path it would run.
  found=$(rosrun --prefix echo nmr_deliberation "$name" </dev/null 2>&1) || true
  if [ "$(printf '%s\n' "$found" | wc -l)" -ne 1 ] || [ ! -x "$found" ]; then
    echo "rosrun_test: rosrun nmr_deliberation $name: $found" >&2
    failed=1
  fi
done
if [ "$failed" -ne 0 ]; then
  case "$build/" in
    "$root"/*) echo "rosrun_test: $build is inside the package folder;" \
                 "build elsewhere (scripts/build's default)" >&2 ;;
  esac
  exit 1
fi
echo "rosrun_test: rosrun finds all ${#names[@]} executables"
