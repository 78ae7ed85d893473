#!/bin/sh
# libmatio and libmpi are loaded only when used (core/host/module.h): the
# lamsa command, liblamsa and liblamsa-model do not need them (readelf -d
# NEEDED, nor call them); lamsa's modules do, and each exports its table's
# function alone.  Arguments: lamsa liblamsa liblamsa-model MODULE...
fail() { echo "$*"; exit 1; }
[ $# -ge 4 ] || fail "usage: check_needed.sh LAMSA LIBLAMSA LIBLAMSA_MODEL MODULE..."
for file in "$1" "$2" "$3"; do
    needs=$(readelf -d "$file" | grep NEEDED) || fail "$file: readelf -d failed"
    for lib in matio mpi hdf5; do
        ! echo "$needs" | grep -q "lib$lib" || fail "$file needs lib$lib:
$needs"
    done
    ! nm -D --undefined-only "$file" | grep -q -e ' Mat_' -e ' MPI_' \
        || fail "$file calls libmatio or libmpi"
done
shift 3
for module in "$@"; do
    case "$(basename "$module")" in
    lamsa-mat.so) lib=matio symbol=lsa_mat_module_table ;;
    lamsa-mpi.so) lib=mpi symbol=lsa_mpi_module_table ;;
    *) fail "$module: not one of lamsa's modules" ;;
    esac
    readelf -d "$module" | grep NEEDED | grep -q "lib$lib" || fail "$module does not need lib$lib"
    ! readelf -d "$module" | grep NEEDED | grep -q liblamsa || fail "$module needs liblamsa"
    exported=$(nm -D --defined-only "$module" | awk '$2 ~ /[TDRBVW]/ {print $3}')
    [ "$exported" = "$symbol" ] || fail "$module exports '$exported', not $symbol alone"
    # .data and .bss (the table is .data.rel.ro: read-only once relocated),
    # but for the C runtime's own
    writable=$(objdump -t "$module" | grep -E '[[:space:]]\.(data|bss)[[:space:]]' \
        | awk '{print $NF}' | grep -v -e '^__dso_handle$' -e '^__TMC_END__$' -e '^completed\.' \
        || true)
    [ -z "$writable" ] || fail "$module has writable data: $writable"
done
echo "lamsa, liblamsa and liblamsa-model need neither libmatio nor libmpi;" \
     "the modules ($*) do, each exporting its table alone"
