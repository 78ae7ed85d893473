#!/bin/sh
# Sweep throughput and memory on the LaMSA-zone map
# (models/lamsa-zone-mass-stiffness.yaml: spring stiffness x load mass,
# Table A1, default tolerances; every point runs LaMSA and direct
# actuation).  Not a test: wall time depends on the machine and its load.
#   bench/bench_sweep.sh BUILD/core/lamsa [quick]
#   bench/bench_sweep.sh BUILD/core/lamsa map NKxNM [METHOD]
# The first: points per second at 1 and 2 threads (2000 points) and, where
# mpirun is found, with 2 MPI ranks of 1 thread each (CPU time: every
# rank's and mpirun's), peak RSS
# for 1e5 points and for the 1000 x 1000 map ("quick" skips the 1e6-point
# run).  "map NKxNM": the map at NK stiffnesses x NM masses, once on 1
# thread and once on 2, each with its wall time, CPU time (user +
# system), peak RSS, and the 2-thread efficiency, wall(1 thread) / (2
# wall(2 threads)), and the ratio of their CPU times (the work the second
# thread adds); then on 2 threads with --no-direct-reuse (direct
# actuation simulated at every point, not once per load mass); METHOD is
# the integrator backend, solver.method (dopri5, the default, or arkode).
set -eu
lamsa="$1"; mode="${2:-}"
here=$(cd "$(dirname "$0")/.." && pwd)
zone="$here/models/lamsa-zone-mass-stiffness.yaml"
[ -x /usr/bin/time ] || { echo "bench_sweep.sh: /usr/bin/time not found (Debian package time)" >&2; exit 2; }
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
method=dopri5
launch="" how=threads # rate's launcher (mpirun -n 2) and its label
every=""              # --no-direct-reuse: direct actuation simulated at every point
model() { # model NK NM: the zone map at NK spring stiffnesses x NM load masses
    out="$tmp/m-$1x$2.yaml"
    sed -e "s/^\(  spring\.k0: {logspace: \[[^]]*, \)[0-9]*\]}/\1$1]}/" \
        -e "s/^\(  load\.mass: {logspace: \[[^]]*, \)[0-9]*\]}/\1$2]}/" "$zone" > "$out"
    grep -q "^  spring\.k0: {logspace: \[.*, $1\]}" "$out" && grep -q "^  load\.mass: {logspace: \[.*, $2\]}" "$out" || {
        echo "bench_sweep.sh: $zone: no spring.k0 and load.mass logspace axes to resize" >&2
        exit 2
    }
    echo "$out"
}
measure() { # measure MODEL THREADS -> "wall_s user_s sys_s peak_kib"
    /usr/bin/time -f '%e %U %S %M' -o "$tmp/time" $launch "$lamsa" sweep "$1" --threads "$2" --quiet -o "$tmp/out.csv" --force \
        --set solver.method="$method" $every
    cat "$tmp/time"
}
rate() { # rate MODEL THREADS POINTS -> one line; sets $wall and $cpu
    set -- "$1" "$2" "$3" $(measure "$1" "$2")
    wall=$4; cpu=$(awk -v u="$5" -v y="$6" 'BEGIN { print u + y }')
    awk -v p="$3" -v s="$4" -v u="$5" -v y="$6" -v m="$7" -v t="$2" -v how="$how" \
        'BEGIN { printf "%s %s: %d points in %.2f s wall, %.2f s CPU = %.0f points/s (LaMSA + direct each), peak RSS %d KiB\n", how, t, p, s, u + y, p / s, m }'
}
if [ "$mode" = map ]; then
    grid="${3:?bench_sweep.sh: map needs a grid NKxNM, e.g. 100x100}"
    nk=${grid%x*}; nm=${grid#*x}; method=${4:-dopri5}
    case "$nk$nm" in *[!0-9]*|'') echo "bench_sweep.sh: grid '$grid' is not NKxNM" >&2; exit 2 ;; esac
    m=$(model "$nk" "$nm")
    echo "the LaMSA-zone map at $nk x $nm ($((nk * nm)) points), integrator $method:"
    rate "$m" 1 $((nk * nm)); wall1=$wall; cpu1=$cpu
    rate "$m" 2 $((nk * nm)); wall2=$wall; cpu2=$cpu
    # CPU(2)/CPU(1): the work added by running on two threads; on a
    # machine shared with other jobs the wall times also measure them
    awk -v a="$wall1" -v b="$wall2" -v c="$cpu1" -v d="$cpu2" \
        'BEGIN { printf "2-thread efficiency: %.1f %% (speed-up %.2f); CPU time 2 threads / 1: %.2f\n", 100 * a / (2 * b), a / b, d / c }'
    # the same map simulating direct actuation at every point (the spring
    # axis does not change it: by default one simulation per load mass)
    every=--no-direct-reuse how="threads, --no-direct-reuse"
    rate "$m" 2 $((nk * nm))
    exit 0
fi
m=$(model 50 40)
echo "throughput (2000 points):"
rate "$m" 1 2000
rate "$m" 2 2000
if command -v mpirun >/dev/null; then
    export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 # root needs Open MPI's consent
    launch="mpirun -n 2" how="2 MPI ranks x threads"
    rate "$m" 1 2000
    launch="" how=threads
fi
m=$(model 250 400)
echo "1e5 points:"
rate "$m" 2 100000
if [ "$mode" != quick ]; then
    m=$(model 1000 1000)
    echo "1e6 points, the 1000 x 1000 LaMSA-zone map:"
    rate "$m" 2 1000000
fi
