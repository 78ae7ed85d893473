#!/bin/sh
# The shared libraries' boundaries (core/liblamsa.map, liblamsa-model.map):
# - liblamsa exports the lamsa_* API of <lamsa/lamsa.h> (version LAMSA_1)
#   and the engine's lsa_* functions for liblamsa-model (LAMSA_PRIVATE),
#   nothing else, and needs no YAML, OpenMP, MPI, muParser, UDUNITS or matio
#   library (matio writes .mat files: the output layer's, never the engine's);
# - liblamsa-model exports the lamsa_* API of <lamsa/model.h> only
#   (LAMSA_MODEL_1), needs liblamsa, and holds no copy of the engine.
engine="$1" model="$2"
defined() { nm -D --defined-only --with-symbol-versions "$1" | awk '$2 ~ /[TDRBVW]/ {print $3}'; }
fail() { echo "$*"; exit 1; }

bad=$(defined "$engine" | grep -v -e '^lamsa_[a-z_]*@@LAMSA_1$' -e '^lsa_[a-z0-9_]*@@LAMSA_PRIVATE$' || true)
[ -z "$bad" ] || fail "liblamsa exports symbols outside its API:
$bad"
api=$(defined "$engine" | grep -c '@@LAMSA_1$')
[ "$api" -ge 13 ] || fail "expected the lamsa_* API of <lamsa/lamsa.h>, found $api symbols"
needs=$(readelf -d "$engine" | grep NEEDED)
for lib in yaml gomp mpi muparser udunits matio; do
    ! echo "$needs" | grep -q "$lib" || fail "liblamsa needs lib$lib: $needs"
done
! nm -D --undefined-only "$engine" | grep -q -e ' yaml_' -e ' GOMP_' -e ' omp_' -e ' Mat_' \
    || fail "liblamsa calls into YAML, OpenMP or matio"

bad=$(defined "$model" | grep -v '^lamsa_[a-z_]*@@LAMSA_MODEL_1$' || true)
[ -z "$bad" ] || fail "liblamsa-model exports symbols outside its API:
$bad"
readelf -d "$model" | grep NEEDED | grep -q 'liblamsa\.so' || fail "liblamsa-model does not need liblamsa"
# engine code (registry, system, solver) must come from liblamsa
copies=$(nm "$model" | awk '$2 ~ /[tT]/ {print $3}' \
    | grep -e '^lsa_registry_open' -e '^lsa_system_create$' -e '^lsa_simulate_lamsa$' || true)
[ -z "$copies" ] || fail "liblamsa-model holds a copy of the engine: $copies"
nm -D --undefined-only "$model" | grep -q ' lsa_system_create@LAMSA_PRIVATE' \
    || fail "liblamsa-model does not take the engine from liblamsa"
echo "liblamsa exports $api lamsa_* symbols and the engine for liblamsa-model;" \
     "liblamsa-model exports its API only"
