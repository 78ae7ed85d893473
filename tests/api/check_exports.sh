#!/bin/sh
# Fails unless every dynamic symbol liblamsa defines is a lamsa_* function
# of <lamsa/lamsa.h> (internal lsa_* symbols must stay hidden).
lib="$1"
bad=$(nm -D --defined-only "$lib" | awk '$2 ~ /[TDRB]/ {print $3}' | grep -v '^lamsa_' || true)
if [ -n "$bad" ]; then
    echo "liblamsa exports non-API symbols:"; echo "$bad"; exit 1
fi
count=$(nm -D --defined-only "$lib" | awk '$2 ~ /[TDRB]/' | grep -c ' lamsa_')
[ "$count" -ge 10 ] || { echo "expected the lamsa_* API, found $count symbols"; exit 1; }
echo "liblamsa exports $count lamsa_* symbols, nothing else"
