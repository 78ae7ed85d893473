#!/bin/sh
# callgrind-count.sh — instructions per simulation, counted with callgrind
# (reproducible where wall time on a shared machine is not; bench/README.md).
#
#   bench/callgrind-count.sh [BENCH] [N] [-- more bench_simulate options]
#
# BENCH is the bench_simulate binary (default build/bench/bench_simulate),
# N the simulations per count (default 10).  For each of the eight
# measurements it counts the instructions executed inside
# lsa_simulate_lamsa / lsa_simulate_direct in a run of 1 and of 1 + N
# simulations (each after the one reference run), and prints the
# difference / N — the steady state with the workspace's integrator memory
# already allocated — and the first simulation's count.
set -eu

bench=${1:-build/bench/bench_simulate}
n=${2:-10}
[ $# -ge 1 ] && shift
[ $# -ge 1 ] && shift
[ "${1:-}" = "--" ] && shift

command -v valgrind >/dev/null || { echo "callgrind-count.sh: valgrind not found" >&2; exit 2; }
[ -x "$bench" ] || { echo "callgrind-count.sh: no executable '$bench'" >&2; exit 2; }

tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT INT TERM

# Instructions collected inside the simulate functions for one selection.
count() { # loading system tolerance runs [bench_simulate options]
    out="$tmp/callgrind.out"
    l=$1 s=$2 t=$3 r=$4
    shift 4
    valgrind --tool=callgrind --callgrind-out-file="$out" \
        --toggle-collect=lsa_simulate_lamsa --toggle-collect=lsa_simulate_direct \
        "$bench" --loading "$l" --system "$s" --tolerance "$t" \
        --warmup 0 --repetitions 1 --runs "$r" "$@" >"$tmp/stdout" 2>"$tmp/stderr" || {
        # exit 1 is a failed check (printed with the table), not a failed count
        grep -q '^check' "$tmp/stdout" || { cat "$tmp/stderr" >&2; exit 1; }
    }
    sed -n 's/^summary: *//p' "$out"
}

printf '%-7s %-7s %-8s %16s %16s\n' loading system tol "Ir/sim (steady)" "Ir first sim"
for loading in plugin static; do
    for system in lamsa direct; do
        for tol in model default; do
            one=$(count $loading $system $tol 1 "$@")            # reference + 1
            many=$(count $loading $system $tol $((n + 1)) "$@")  # reference + 1 + N
            steady=$(( (many - one) / n ))
            first=$(( one - steady ))
            printf '%-7s %-7s %-8s %16d %16d\n' $loading $system $tol $steady $first
        done
    done
done
