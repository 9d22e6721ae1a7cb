#!/usr/bin/env bash
# The repository stands alone: no comment or document cites the team's notes
# outside it (a clone or a student kit does not have them), and every
# docs/<name>.md that a comment or a document names exists.
# Usage: check_references.sh REPOSITORY_ROOT
#
# Files: git's tracked and unignored files in a git checkout, else every file
# outside .git and build folders (as `shadelab kit` copies them). Binary files
# are skipped. This script is left out of the search: its own patterns are
# assembled from pieces below, but its comments need not be checked.
set -euo pipefail
root=${1:?usage: check_references.sh REPOSITORY_ROOT}
cd "$root"
self=tests/docs/check_references.sh

list_files() {
  if git rev-parse --is-inside-work-tree >/dev/null 2>&1 && [[ -e .git ]]; then
    git ls-files -z --cached --others --exclude-standard
  else
    find . -type d \( -name .git -o -name 'build*' \) -prune -o -type f -print0 | sed -z 's|^\./||'
  fi
}

files=()
while IFS= read -r -d '' f; do
  [[ "$f" == "$self" ]] && continue
  [[ -f "$f" ]] || continue  # tracked but deleted in the working tree
  files+=("$f")
done < <(list_files)

status=0

# 1. Citations of notes outside the repository.
design="DESIGN"".md"
notes="shared""/reference"
# grep exits 1 when a batch has no match; only its output counts.
hits=$(printf '%s\0' "${files[@]}" | xargs -0 grep -I -n -F -e "$design" -e "$notes" -- 2>/dev/null || true)
if [[ -n "$hits" ]]; then
  echo "check_references: these cite notes that are not in the repository;" >&2
  echo "point them to docs/*.md (the GL facts: docs/gl-numerics.md, the design: docs/architecture.md):" >&2
  echo "$hits" >&2
  status=1
fi

# 2. Every docs/<name>.md named anywhere exists.
missing=$(printf '%s\0' "${files[@]}" |
  xargs -0 grep -I -n -o -E -- '(^|[^A-Za-z0-9_./-])docs/[A-Za-z0-9_.-]+\.md' 2>/dev/null |
  sed -E 's|^([^:]*:[0-9]+:).*(docs/[A-Za-z0-9_.-]+\.md)$|\1\2|' |
  while IFS= read -r hit; do
    doc=${hit##*:}
    [[ -f "$doc" ]] || echo "$hit"
  done || true)
if [[ -n "$missing" ]]; then
  echo "check_references: these name a docs/*.md that does not exist (file:line:doc):" >&2
  echo "$missing" >&2
  status=1
fi

if [[ $status -eq 0 ]]; then
  echo "check_references: ${#files[@]} files, no citation outside the repository, every docs/*.md named exists"
fi
exit $status
