#!/usr/bin/env python3
"""GitHub Classroom (docs/classroom.md): `shadelab kit --classroom` writes a
workflow that parses as YAML and uses Classroom's actions; each exercise's
command exits 0 on the solutions and 1 on the stubs, and is worth that
exercise's points; the summary step writes the Markdown table.

Usage: check_classroom.py SHADELAB REPOSITORY_ROOT
"""
import json, os, subprocess, sys, tempfile

import yaml

shadelab, root = sys.argv[1], sys.argv[2]
if not os.path.isdir(os.path.join(root, "solutions")):
    print("check_classroom: no solutions/ (a student kit): nothing to compare with")
    sys.exit(77)


def fail(message):
    print("check_classroom: " + message, file=sys.stderr)
    sys.exit(1)


def run(command, env=None):
    # The workflow's commands start with build/shadelab: this build's binary.
    command = command.replace("build/shadelab", shadelab, 1)
    return subprocess.run(command, shell=True, cwd=root, env=env, capture_output=True, text=True)


with tempfile.TemporaryDirectory() as tmp:
    kit = os.path.join(tmp, "kit")
    made = subprocess.run([shadelab, "kit", kit, "--classroom", "--root", root], capture_output=True, text=True)
    if made.returncode != 0:
        fail("kit --classroom failed: " + made.stdout + made.stderr)
    with open(os.path.join(kit, ".github", "workflows", "classroom.yml")) as f:
        workflow = yaml.safe_load(f)
    steps = workflow["jobs"]["run-autograding-tests"]["steps"]
    graders = [s for s in steps if s.get("uses", "").startswith("classroom-resources/autograding-command-grader@")]
    reporter = [s for s in steps if s.get("uses", "").startswith("classroom-resources/autograding-grading-reporter@")]
    summary = [s for s in steps if "--summary" in s.get("run", "")]
    # One grader per exercise folder (01_color, ...).
    folders = sorted(d for d in os.listdir(os.path.join(root, "exercises"))
                     if d[:2].isdigit() and os.path.isdir(os.path.join(root, "exercises", d)))
    if len(graders) != len(folders) or len(reporter) != 1 or len(summary) != 1:
        fail(f"expected {len(folders)} graders (one per exercise), a reporter and a summary step: {steps}")
    ids = [s["id"] for s in graders]
    if reporter[0]["with"]["runners"].split(",") != ids:
        fail("the reporter's runners are not the graders' ids")
    for i in ids:
        expected = "${{steps." + i + ".outputs.result}}"
        if reporter[0]["env"].get(i.upper() + "_RESULTS") != expected:
            fail(f"the reporter has no {i.upper()}_RESULTS")
    total = 0
    for step in graders:
        command, points = step["with"]["command"], step["with"]["max-score"]
        result_file = os.path.join(tmp, step["id"] + ".json")
        solutions = run(command + " --impl solutions --json " + result_file)
        if solutions.returncode != 0:
            fail(f"the solutions do not pass {command!r}: exit {solutions.returncode}\n{solutions.stdout[-2000:]}")
        graded = json.load(open(result_file))
        if abs(graded["max_points"] - points) > 1e-9 or abs(graded["points"] - points) > 1e-9:
            fail(f"{step['id']}: max-score {points}, but the solutions earn {graded['points']} of {graded['max_points']}")
        exercises = {s["exercise"] for s in graded["scenes"]} | {u["exercise"] for u in graded["unit_tests"]}
        if exercises != {step["with"]["test-name"]}:
            fail(f"{command!r} grades {sorted(exercises)}, not only its exercise")
        stubs = run(command)
        if stubs.returncode != 1:
            fail(f"the stubs do not fail {command!r}: exit {stubs.returncode}\n{stubs.stdout[-2000:]}")
        total += points
        print(f"check_classroom: {step['id']}: {points} points; solutions pass, stubs fail")
    markdown = os.path.join(tmp, "summary.md")
    env = dict(os.environ, GITHUB_STEP_SUMMARY=markdown)
    run(summary[0]["run"], env)
    text = open(markdown).read() if os.path.exists(markdown) else ""
    for needed in ("## shadelab:", "| 01_color |", "| 02_lighting |", "| 03_texture |", "Not implemented yet:", "`EX1.1 drawParallelogram`"):
        if needed not in text:
            fail(f"the job summary lacks {needed!r}:\n{text[:2000]}")
    print(f"check_classroom: {total} points in 3 tests; the job summary has the table and the tasks to write")
