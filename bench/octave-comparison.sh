#!/bin/sh
# octave-comparison.sh — CPU time of one Table A1 simulation pair (LaMSA +
# direct actuation) under the paper's reference MATLAB code in GNU Octave
# and in lamsa, side by side in one run on one machine (bench/README.md,
# "Against the reference code").  Not a test: CPU time depends on the
# machine.
#
#   bench/octave-comparison.sh REFDIR [BUILD] [REPETITIONS] [PAIRS]
#
# REFDIR is a checkout of the reference code (GitHub
# posmlab/lamsa-template-model; never part of this repository), BUILD the
# build directory (default build), REPETITIONS the reference code's runs
# (default 3), PAIRS lamsa's simulation pairs per measurement (default
# 5000).  The reference code runs the Table A1 system through
# bench/octave_reference_table_a1.m, timed with Octave's cputime around
# solve_lamsa and solve_direct_actuation.  lamsa runs models/cook2022-table-a1.yaml
# as a sweep of PAIRS identical points (`lamsa sweep --threads 1
# --no-direct-reuse`: every point simulates both systems, each
# point a LaMSA and a direct-actuation simulation), timed as the process's
# user + system CPU time (/usr/bin/time, Debian package `time`), so its
# start-up, model loading and CSV output count against it; for each
# backend (arkode, dopri5) at the model's tolerances (rtol 1e-10) and at
# the defaults of docs/model.md §7 (1e-8).  Prints both, the ratio of the
# reference code's median pair to lamsa's, and both sides' t_to and v_to.
set -eu

refdir=${1:?usage: bench/octave-comparison.sh REFDIR [BUILD] [REPETITIONS] [PAIRS]}
build=${2:-build}
reps=${3:-3}
pairs=${4:-5000}
here=$(cd "$(dirname "$0")" && pwd)
root=$(dirname "$here")
lamsa="$build/core/lamsa"

[ -f "$refdir/lib/solve_lamsa.m" ] && [ -d "$refdir/components-library" ] || {
    echo "octave-comparison.sh: '$refdir' is not a checkout of posmlab/lamsa-template-model" >&2
    exit 2
}
[ -x "$lamsa" ] || { echo "octave-comparison.sh: no executable '$lamsa'" >&2; exit 2; }
command -v octave-cli >/dev/null || { echo "octave-comparison.sh: octave-cli not found" >&2; exit 2; }
[ -x /usr/bin/time ] || { echo "octave-comparison.sh: /usr/bin/time not found (Debian package time)" >&2; exit 2; }
refdir=$(cd "$refdir" && pwd)

tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT INT TERM

echo "reference code: $refdir ($(octave-cli --version | head -n 1)), $reps runs"
octave-cli --no-gui --norc --no-history --eval \
    "addpath('$here'); octave_reference_table_a1('$refdir', $reps)" >"$tmp/octave.out"
cat "$tmp/octave.out"
# The median pair: LaMSA + direct of the same run.
ref=$(awk '$1 == "reference" { print $3 + $4 }' "$tmp/octave.out" | sort -g |
    awk '{ v[NR] = $1 } END { print NR % 2 ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2 }')

# Table A1 as a sweep of `pairs` identical points (load.mass listed
# `pairs` times at the file's value).
model="$tmp/copies.yaml"
cp "$root/models/cook2022-table-a1.yaml" "$model"
mass=$(sed -n 's/^load: {plugin: point_mass, mass: \([^,}]*\)}.*/\1/p' "$model")
[ -n "$mass" ] || { echo "octave-comparison.sh: no load mass in the model" >&2; exit 2; }
awk -v n="$pairs" -v m="$mass" 'BEGIN {
    printf "sweep:\n  load.mass: ["
    for (i = 1; i <= n; i++) printf "%s%s", m, i < n ? ", " : "]\n" }' >>"$model"

echo
echo "lamsa ($lamsa), $pairs pairs per measurement, 1 thread; CPU time per pair:"
printf '%-7s %-8s %12s %12s  %s\n' method tol "us/pair" "ref/lamsa" "t_to, v_to (LaMSA; direct)"
for method in arkode dopri5; do
    for tol in model default; do
        set -- --set solver.method=$method
        [ $tol = default ] && set -- "$@" --set solver.rtol=1e-8 --set solver.atol=1e-12
        /usr/bin/time -f '%U %S' -o "$tmp/time" \
            "$lamsa" sweep "$model" --threads 1 --quiet --force --no-direct-reuse -o "$tmp/out.csv" "$@"
        cpu=$(awk '{ print $1 + $2 }' "$tmp/time")
        # t_to and v_to of both systems from the first row (columns by name)
        metrics=$(awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) c[$i] = i }
            NR == 2 { printf "%.9g, %.9g; %.9g, %.9g", $c["lamsa.t_to [s]"], $c["lamsa.v_to [m/s]"],
                      $c["direct.t_to [s]"], $c["direct.v_to [m/s]"] }' "$tmp/out.csv")
        awk -v c="$cpu" -v n="$pairs" -v r="$ref" -v m=$method -v t=$tol -v x="$metrics" \
            'BEGIN { printf "%-7s %-8s %12.1f %12.0f  %s\n", m, t, 1e6 * c / n, r / (c / n), x }'
    done
done
echo
echo "reference code: median $ref s CPU per pair (LaMSA + direct)"
