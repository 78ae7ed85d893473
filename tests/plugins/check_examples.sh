#!/bin/sh
# Runs each example model given and fails unless both the LaMSA and the
# direct-actuation system end with status ok.
#   check_examples.sh LAMSA_EXE MODEL.yaml...
lamsa="$1"; shift
failed=0
for model in "$@"; do
    out=$("$lamsa" run "$model" --json) || { echo "$model: lamsa run failed"; failed=1; continue; }
    n=$(printf '%s' "$out" | grep -o '"status": *"ok"' | wc -l)
    if [ "$n" -ne 2 ]; then
        echo "$model: expected status ok for LaMSA and direct:"
        printf '%s\n' "$out"
        failed=1
    else
        echo "$model: ok"
    fi
done
exit $failed
