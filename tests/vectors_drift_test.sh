#!/usr/bin/env bash
# The committed level-1 vectors are exactly what this build's generator makes:
# regenerate them into a scratch folder (with the commit recorded in the
# committed files, the one field that names the generating commit) and
# compare byte for byte; and vectors/MANIFEST.sha256 matches the files.
# Usage: vectors_drift_test.sh <quatref binary> <source dir>
set -euo pipefail
quatref=$1
src=$2
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
commit=$(sed -n 's/.*"commit":"\([^"]*\)".*/\1/p' "$src/vectors/algebra.json" | head -n 1)
[ -n "$commit" ] || { echo "no commit recorded in vectors/algebra.json"; exit 1; }
"$quatref" gen --level 1 --out "$scratch" --commit "$commit" > /dev/null
status=0
for f in "$src"/vectors/*.json; do
  name=$(basename "$f")
  [ "$name" = schema.json ] && continue
  if ! cmp -s "$f" "$scratch/$name"; then
    echo "DRIFT: vectors/$name differs from what the generator makes now (run tools/regenerate-vectors)"
    status=1
  fi
done
for f in "$scratch"/*.json; do
  [ -f "$src/vectors/$(basename "$f")" ] || { echo "MISSING: vectors/$(basename "$f") is not committed"; status=1; }
done
(cd "$src/vectors" && sha256sum --quiet -c MANIFEST.sha256) || { echo "MANIFEST.sha256 does not match"; status=1; }
[ $status -eq 0 ] && echo "level-1 vectors are byte-identical to a fresh generation"
exit $status
