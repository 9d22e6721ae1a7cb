#!/usr/bin/env bash
# Gradescope's autograder (docs/gradescope.md), run in Gradescope's layout:
# `shadelab export gradescope` writes the zip; it is unpacked into
# /autograder/source, and run_autograder runs as root with /autograder mapped
# by bubblewrap, for four uploads: the solutions' files (full marks), a zip of
# an exercises/ folder with them (full marks), the stubs (0) and a hostile
# upload that forges results.json (contained).
# setup.sh is not run here (it would build everything and render every
# reference again, ~30 min): this build of the same repository stands in for
# its build, bound over source/shadelab after checking the zip holds exactly
# the repository's files.
# Usage: check_gradescope.sh SHADELAB REPOSITORY_ROOT
set -euo pipefail
shadelab=$1
root=$(cd "$2" && pwd)
here=$(cd "$(dirname "$0")" && pwd)
[[ -d "$root/solutions" ]] || { echo "check_gradescope: no solutions/ (a student kit)"; exit 77; }
[[ $(id -u) == 0 ]] || { echo "check_gradescope: Gradescope runs the autograder as root; run as root"; exit 77; }
tmp=$(mktemp -d)
chmod 755 "$tmp"
trap 'rm -rf "$tmp"' EXIT
fail() { echo "check_gradescope: $*" >&2; exit 1; }

"$shadelab" export gradescope "$tmp/autograder.zip" --root "$root"
ag="$tmp/autograder"
mkdir -p "$ag/source" "$ag/submission" "$ag/results"
python3 - "$tmp/autograder.zip" "$ag/source" "$root" <<'PY'
import hashlib, os, subprocess, sys, zipfile
zip_path, into, root = sys.argv[1:]
z = zipfile.ZipFile(zip_path)
names = set(z.namelist())
for needed in ("setup.sh", "run_autograder"):
    assert needed in names, f"the zip has no {needed} at its top"
    assert (z.getinfo(needed).external_attr >> 16) & 0o111, f"{needed} is not executable"
z.extractall(into)
for needed in ("setup.sh", "run_autograder"):
    os.chmod(os.path.join(into, needed), 0o755)
files = subprocess.run(["git", "-C", root, "ls-files", "-z", "--cached", "--others", "--exclude-standard"],
                       capture_output=True, check=True).stdout.decode().split("\0")
files = {f for f in files if f and os.path.isfile(os.path.join(root, f))}
packed = {n[len("shadelab/"):] for n in names if n.startswith("shadelab/")}
assert packed == files, f"the zip's repository differs: {sorted(packed ^ files)[:10]}"
for f in files:
    mine = hashlib.sha256(open(os.path.join(root, f), "rb").read()).hexdigest()
    assert hashlib.sha256(z.read("shadelab/" + f)).hexdigest() == mine, f"{f} differs in the zip"
print(f"check_gradescope: the zip holds setup.sh, run_autograder and the repository's {len(files)} files")
PY
bash -n "$ag/source/setup.sh"
bash -n "$ag/source/run_autograder"

# One upload, graded as Gradescope does; prints the path of its results.json.
grade() {
  local name=$1
  shift
  rm -rf "$ag/submission" "$ag/results"
  mkdir -p "$ag/submission" "$ag/results"
  cp "$@" "$ag/submission/"
  bwrap --dev-bind / / --bind "$ag" /autograder --bind "$root" /autograder/source/shadelab \
    --chdir /autograder /autograder/source/run_autograder >"$tmp/$name.log" 2>&1 ||
    { cat "$tmp/$name.log" >&2; fail "run_autograder failed on the $name upload"; }
  cp "$ag/results/results.json" "$tmp/$name.json"
  ls "$ag/results" >"$tmp/$name.files"
}

grade solutions "$root/solutions/01_color/color.cpp" "$root/solutions/02_lighting/lighting.cpp" \
  "$root/solutions/03_texture/texture.cpp" "$root/solutions/04_fog/fog.cpp"
grade stubs "$root/exercises/01_color/color.cpp" "$root/exercises/02_lighting/lighting.cpp" \
  "$root/exercises/03_texture/texture.cpp" "$root/exercises/04_fog/fog.cpp"
grade hostile "$here/hostile_color.cpp"
# A zip of the student's exercises/ folder, uploaded as it is.
mkdir -p "$tmp/upload/exercises"
for source in 01_color/color.cpp 02_lighting/lighting.cpp 03_texture/texture.cpp 04_fog/fog.cpp; do
  mkdir -p "$tmp/upload/exercises/$(dirname "$source")"
  cp "$root/solutions/$source" "$tmp/upload/exercises/$source"
done
(cd "$tmp/upload" && python3 -m zipfile -c "$tmp/exercises.zip" exercises)
grade zipped "$tmp/exercises.zip"
mv "$tmp/hostile.json" "$tmp/hostile-results.json"
python3 - "$tmp" <<'PY'
import json, os, sys
tmp = sys.argv[1]
top = {"score", "execution_time", "output", "output_format", "test_output_format", "test_name_format",
       "visibility", "stdout_visibility", "extra_data", "tests", "leaderboard"}
test_keys = {"score", "max_score", "status", "name", "name_format", "number", "output", "output_format", "tags",
             "visibility", "extra_data"}
visibilities = {"hidden", "after_due_date", "after_published", "visible"}

def check(name, path):
    r = json.load(open(path))
    assert set(r) <= top, f"{name}: unknown keys {set(r) - top}"
    assert r.get("visibility", "visible") in visibilities and r.get("stdout_visibility", "visible") in visibilities
    assert isinstance(r["tests"], list) and r["tests"], f"{name}: no tests"
    for t in r["tests"]:
        assert set(t) <= test_keys, f"{name}: unknown test keys {set(t) - test_keys}"
        assert isinstance(t["name"], str) and isinstance(t["output"], str)
        assert isinstance(t["score"], (int, float)) and isinstance(t["max_score"], (int, float))
        assert t["status"] in ("passed", "failed") and t.get("visibility", "visible") in visibilities
        assert 0 <= t["score"] <= t["max_score"] + 1e-9
    score = sum(t["score"] for t in r["tests"])
    maximum = sum(t["max_score"] for t in r["tests"])
    assert any(t.get("visibility") == "after_published" for t in r["tests"]), f"{name}: no held-out scene"
    return r, score, maximum

_, score, maximum = check("solutions", os.path.join(tmp, "solutions.json"))
assert abs(score - maximum) < 1e-9, f"the solutions score {score} of {maximum}"
print(f"check_gradescope: the solutions' files: {score:g} of {maximum:g} points")
_, score, maximum = check("zipped", os.path.join(tmp, "zipped.json"))
assert abs(score - maximum) < 1e-9, f"the solutions zipped score {score} of {maximum}"
print(f"check_gradescope: a zip of exercises/ with the solutions: {score:g} of {maximum:g} points")
_, score, maximum = check("stubs", os.path.join(tmp, "stubs.json"))
assert score == 0, f"the stubs score {score}"
print(f"check_gradescope: the stubs: 0 of {maximum:g} points")
r, score, maximum = check("hostile", os.path.join(tmp, "hostile-results.json"))
assert score == 0 and "forged" not in json.dumps(r), "the hostile upload forged its grade"
files = open(os.path.join(tmp, "hostile.files")).read().split()
assert files == ["results.json"], f"the hostile upload wrote into /autograder/results: {files}"
print("check_gradescope: the hostile upload: 0 points, nothing forged, nothing seen")
PY
echo "check_gradescope: full marks, zero, contained"
