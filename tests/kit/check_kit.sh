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

# The kit's README is the students': nothing about references or batch
# grading, and every command it shows runs in the kit (exit 0, or 1 where
# scenes fail: the stubs are not implemented).
readme="$tmp/kit/README.md"
if grep -qE "refs update|shadelab batch|mistake module" "$readme"; then
  echo "check_kit: the kit's README speaks of references or batch grading" >&2
  exit 1
fi
commands=$(awk '/^```sh$/ {inside = 1; next} /^```$/ {inside = 0} inside' "$readme" | sed 's/ *#.*$//' | grep -v '^[[:space:]]*$')
[[ -n "$commands" ]] || { echo "check_kit: the kit's README shows no command" >&2; exit 1; }
while IFS= read -r command; do
  echo "check_kit: README: $command"
  code=0
  (cd "$tmp/kit" && bash -c "$command" >"$tmp/command.log" 2>&1) || code=$?
  if ((code > 1)); then
    echo "check_kit: the README's command failed (exit $code): $command" >&2
    tail -20 "$tmp/command.log" >&2
    exit 1
  fi
done <<< "$commands"
# (mine.png stays unwritten: the stubs render nothing.)
[[ -s "$tmp/kit/view.png" && -s "$tmp/kit/build/report/index.html" ]] || {
  echo "check_kit: the README's commands did not write view.png and the report" >&2
  exit 1
}
# A command of the instructors' README, in the kit: a clear answer, no "build it first".
code=0
(cd "$tmp/kit" && build/shadelab grade --impl solutions --scenes '01_*' >"$tmp/command.log" 2>&1) || code=$?
if ((code != 2)) || ! grep -q "not part of this kit" "$tmp/command.log"; then
  echo "check_kit: --impl solutions in the kit should say the solutions are not part of it (exit $code):" >&2
  cat "$tmp/command.log" >&2
  exit 1
fi
echo "check_kit: the kit builds, passes its tests and runs its README"
