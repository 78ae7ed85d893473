#!/bin/sh
# Sweep throughput and memory: points per second at 1 and 2
# threads and with 2 MPI ranks of 1 thread (where mpirun is found), CPU
# time (user + system, every thread and rank: what a shared machine's
# load disturbs least), peak RSS for 1e5 and 1e6 points, wall time of a
# 1000 x 1000 LaMSA-zone map (load mass x spring stiffness, Table A1,
# default tolerances).  Not a test: wall time depends on the machine and
# its load.
#   bench/bench_sweep.sh BUILD/core/lamsa [quick]
# "quick" skips the 1e6-point runs (about 2 x 4 minutes on 2 cores).
set -eu
lamsa="$1"; quick="${2:-}"
here=$(cd "$(dirname "$0")/.." && pwd)
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
model() { # model NK NM: NK spring stiffnesses x NM load masses
    sed -e '/^solver:/d' "$here/models/cook2022-table-a1.yaml" > "$tmp/m-$1x$2.yaml"
    printf 'sweep:\n  spring.k0: {logspace: [200, 20000, %s]}\n  load.mass: {logspace: [1.0e-5, 1.0, %s]}\n' \
        "$1" "$2" >> "$tmp/m-$1x$2.yaml"
    echo "$tmp/m-$1x$2.yaml"
}
measure() { # measure MODEL THREADS [LAUNCHER...] -> "seconds peak_kib cpu_seconds"
    m="$1" t="$2"; shift 2
    /usr/bin/time -f '%e %M %U %S' -o "$tmp/time" "$@" "$lamsa" sweep "$m" --threads "$t" --quiet -o "$tmp/out.csv" --force
    awk '{ print $1, $2, $3 + $4 }' "$tmp/time"
}
rate() { # rate MODEL THREADS POINTS [LAUNCHER...]
    m="$1" t="$2" p="$3"; shift 3
    set -- $(measure "$m" "$t" "$@")
    awk -v p="$p" -v s="$1" -v m="$2" -v c="$3" -v t="$t" -v how="${label:-threads}" \
        'BEGIN { printf "%s %s: %d points in %.2f s = %.0f points/s (LaMSA + direct each), CPU %.2f s, peak RSS %d KiB\n", how, t, p, s, p / s, c, m }'
}
m=$(model 50 40)
echo "throughput (2000 points):"
rate "$m" 1 2000
rate "$m" 2 2000
if command -v mpirun >/dev/null; then
    export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 # root needs its consent
    label="2 MPI ranks x threads"
    rate "$m" 1 2000 mpirun -n 2
    label=threads
fi
m=$(model 250 400)
echo "1e5 points:"
rate "$m" 2 100000
if [ "$quick" != quick ]; then
    m=$(model 1000 1000)
    echo "1e6 points, the 1000 x 1000 LaMSA-zone map:"
    rate "$m" 2 1000000
fi
