#!/bin/sh
# check_doc_example.sh — the example plugin printed in docs/plugin-abi.md is
# byte for byte tests/host/example_spring.c (which the tests build and
# load).  The doc's block is the ```c fence following the line
# "<!-- example: tests/host/example_spring.c -->".
# Usage: check_doc_example.sh DOC.md EXAMPLE.c
set -u
[ "$#" -eq 2 ] || { echo "usage: $0 DOC.md EXAMPLE.c" >&2; exit 2; }
doc=$1
example=$2
tmp=$(mktemp) || exit 2
trap 'rm -f "$tmp"' EXIT INT TERM
awk '
    /^<!-- example: tests\/host\/example_spring.c -->$/ { marker = 1; next }
    marker && !inside && /^```c$/ { inside = 1; next }
    inside && /^```$/ { found = 1; exit }
    inside { print }
    END { if (!found) exit 1 }
' "$doc" > "$tmp" || { echo "FAIL: no example block after the marker in $doc" >&2; exit 1; }
if ! diff -u "$example" "$tmp"; then
    echo "FAIL: the example in $doc differs from $example (diff above)" >&2
    exit 1
fi
echo "ok: the example in $doc is $example"
