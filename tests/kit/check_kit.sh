#!/usr/bin/env bash
# The student kit builds and passes its own tests on its own: `shadelab kit`
# into a temporary folder, a fresh configure and build there, and its ctest.
# Usage: check_kit.sh SHADELAB REPOSITORY_ROOT
set -euo pipefail
shadelab=$1
root=$2
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
# mktemp makes the folder private (0700); as root the grader runs each scene as
# an unprivileged user of its own (docs/isolation.md), which must be able to
# read the kit's modules and scenes, as it can in any checkout.
chmod 755 "$tmp"
"$shadelab" kit "$tmp/kit" --root "$root"
if [[ -e "$tmp/kit/solutions" ]]; then
  echo "check_kit: the kit holds solutions/" >&2
  exit 1
fi
if grep -rqs "SHADELAB_MISTAKE\b" "$tmp/kit/exercises"; then
  echo "check_kit: the kit's exercises mention the mistake catalogue" >&2
  exit 1
fi
cmake -S "$tmp/kit" -B "$tmp/kit/build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DSHADELAB_BUILD_BENCHMARKS=OFF >/dev/null
cmake --build "$tmp/kit/build" --parallel "$(nproc)"
cmake --build "$tmp/kit/build" --parallel "$(nproc)" --target shadelab_tests
ctest --test-dir "$tmp/kit/build" --parallel "$(nproc)" --output-on-failure
