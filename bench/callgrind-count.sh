#!/bin/sh
# callgrind-count.sh — instructions per simulation, counted with callgrind
# (reproducible where wall time on a shared machine is not; bench/README.md).
#
#   bench/callgrind-count.sh [BENCH] [N] [-- more bench_simulate options]
#   bench/callgrind-count.sh --floor FLOOR [BENCH] [N]
#
# BENCH is the bench_simulate binary (default build/bench/bench_simulate),
# N the simulations per count (default 10).  For each of the eight
# measurements it counts the instructions executed inside
# lsa_simulate_lamsa / lsa_simulate_direct in a run of 1 and of 1 + N
# simulations (each after the one reference run), and prints the
# difference / N — the steady state with the workspace's integrator memory
# already allocated — and the first simulation's count.
#
# With --floor FLOOR (the floor_table_a1 binary, default model only) it
# prints instead, for each backend (arkode, dopri5), system and tolerance,
# lamsa's steady-state count (plugin loading, as `lamsa run` and `lamsa
# sweep` load components), the floor's (inside floor_simulate_lamsa /
# floor_simulate_direct, counted the same way) and their ratio.
set -eu

floor=
if [ "${1:-}" = "--floor" ]; then
    floor=${2:?callgrind-count.sh: --floor needs the floor_table_a1 binary}
    shift 2
fi
bench=${1:-build/bench/bench_simulate}
n=${2:-10}
[ $# -ge 1 ] && shift
[ $# -ge 1 ] && shift
[ "${1:-}" = "--" ] && shift
[ -z "$floor" ] || [ $# -eq 0 ] || {
    echo "callgrind-count.sh: --floor counts the default model only (no bench_simulate options)" >&2
    exit 2
}

command -v valgrind >/dev/null || { echo "callgrind-count.sh: valgrind not found" >&2; exit 2; }
for exe in "$bench" ${floor:+"$floor"}; do
    [ -x "$exe" ] || { echo "callgrind-count.sh: no executable '$exe'" >&2; exit 2; }
done

tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT INT TERM

# Instructions collected inside the functions FN1 and FN2 while running the
# rest of the arguments.
collect() { # fn1 fn2 program [options]
    out="$tmp/callgrind.out"
    f1=$1 f2=$2
    shift 2
    valgrind --tool=callgrind --callgrind-out-file="$out" \
        --toggle-collect="$f1" --toggle-collect="$f2" \
        "$@" >"$tmp/stdout" 2>"$tmp/stderr" || {
        # exit 1 is a failed check (printed with the table), not a failed count
        grep -q '^check' "$tmp/stdout" || { cat "$tmp/stderr" >&2; exit 1; }
    }
    sed -n 's/^summary: *//p' "$out"
}

# lamsa: one selection of bench_simulate with `runs` timed simulations.
count() { # loading system tolerance runs [bench_simulate options]
    l=$1 s=$2 t=$3 r=$4
    shift 4
    collect lsa_simulate_lamsa lsa_simulate_direct "$bench" --loading "$l" --system "$s" \
        --tolerance "$t" --warmup 0 --repetitions 1 --runs "$r" "$@"
}

# The floor: 1 + `more` simulations of one system.
count_floor() { # system tolerance more
    collect floor_simulate_lamsa floor_simulate_direct "$floor" --no-compare \
        --system "$1" --tolerance "$2" --runs "$3"
}

# Steady state: (count of 1 + N) - (count of 1), over N.
steady() { # one many
    echo $(( ($2 - $1) / n ))
}

if [ -n "$floor" ]; then
    printf '%-7s %-7s %-8s %14s %14s %8s\n' method system tol "lamsa Ir/sim" "floor Ir/sim" ratio
    for system in lamsa direct; do
        for tol in model default; do
            mine=$(steady "$(count_floor $system $tol 0)" "$(count_floor $system $tol "$n")")
            for method in arkode dopri5; do
                theirs=$(steady "$(count plugin $system $tol 1 --method $method)" \
                    "$(count plugin $system $tol $((n + 1)) --method $method)")
                printf '%-7s %-7s %-8s %14d %14d %8.1f\n' $method $system $tol "$theirs" "$mine" \
                    "$(echo "$theirs $mine" | awk '{ print $1 / $2 }')"
            done
        done
    done
    exit 0
fi

printf '%-7s %-7s %-8s %16s %16s\n' loading system tol "Ir/sim (steady)" "Ir first sim"
for loading in plugin static; do
    for system in lamsa direct; do
        for tol in model default; do
            one=$(count $loading $system $tol 1 "$@")            # reference + 1
            many=$(count $loading $system $tol $((n + 1)) "$@")  # reference + 1 + N
            per=$(steady "$one" "$many")
            printf '%-7s %-7s %-8s %16d %16d\n' $loading $system $tol "$per" $((one - per))
        done
    done
done
