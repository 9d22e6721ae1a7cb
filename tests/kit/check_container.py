#!/usr/bin/env python3
"""The student container (docs/container.md), as far as it can be checked
without Docker: the Dockerfile builds Debian 12 with the kit's own
scripts/setup, grades by default, leaves a host build/ out, and the
devcontainer builds that Dockerfile.

Usage: check_container.py REPOSITORY_ROOT
"""
import json, os, re, sys

root = sys.argv[1]


def fail(message):
    print("check_container: " + message, file=sys.stderr)
    sys.exit(1)


lines = []
for line in open(os.path.join(root, "Dockerfile")).read().replace("\\\n", " ").splitlines():
    if line.strip() and not line.lstrip().startswith("#"):
        lines.append(line.strip())
instructions = [(l.split()[0].upper(), l[len(l.split()[0]):].strip()) for l in lines]
if instructions[0] != ("FROM", "debian:12"):
    fail(f"the image must start from debian:12, not {instructions[0]}")
if not any(k == "COPY" and v.split() == [".", "/kit"] for k, v in instructions):
    fail("the Dockerfile must copy the kit to /kit")
runs = " && ".join(v for k, v in instructions if k == "RUN")
if "scripts/setup" not in runs:
    fail("the image must be built by scripts/setup")
for script in re.findall(r"scripts/[\w.-]+", runs + " ".join(v for k, v in instructions if k == "CMD")):
    if not os.access(os.path.join(root, script), os.X_OK):
        fail(f"{script} is named in the Dockerfile but is not an executable script")
if ("CMD", '["scripts/grade"]') not in instructions:
    fail("the container's default command must be scripts/grade")
ignored = open(os.path.join(root, ".dockerignore")).read().split()
if "build/" not in ignored:
    fail(".dockerignore must leave a host build/ out of the image")
dev = json.load(open(os.path.join(root, ".devcontainer", "devcontainer.json")))
if os.path.normpath(os.path.join(root, ".devcontainer", dev["build"]["dockerfile"])) != os.path.join(
        os.path.normpath(root), "Dockerfile"):
    fail("the devcontainer must build the kit's Dockerfile")
if dev.get("postCreateCommand") != "scripts/setup":
    fail("the devcontainer must run scripts/setup once created")
print("check_container: the Dockerfile and the devcontainer build the kit with scripts/setup")
