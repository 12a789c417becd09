#!/bin/sh
# Seed corpus for the `read` target: every C+ file of the shared examples (if present) and of
# causeway's own tests. Run from anywhere; writes fuzz/corpus/read/.
set -e
here=$(cd "$(dirname "$0")" && pwd)
out="$here/corpus/read"
mkdir -p "$out"
n=0
for f in $(find "$here/../../shared/cplus-examples" -type f ! -name '*.md' ! -name '*.json' 2>/dev/null | sort) \
         $(find "$here/../tests/cplus" "$here/../tests/diagnostics" -name '*.cp' | sort); do
  n=$((n + 1))
  cp "$f" "$out/seed-$n-$(basename "$f")"
done
echo "$n seeds in $out"
