#!/bin/sh
# check_exports.sh — the build rules of docs/plugin-abi.md, checked on
# built plugin modules:
#   1. the only defined dynamic symbol is lamsa_plugin_descriptor, a
#      function (type T); _init/_fini are ignored, everything else that
#      `nm -D --defined-only` lists is reported, whatever its type;
#   2. no NEEDED entry names liblamsa (a plugin links nothing of lamsa);
#   3. no constructors or destructors: .init_array/.fini_array/.ctors/
#      .dtors no larger than in the baseline module;
#   4. no writable globals or statics: no symbol in .data/.bss/.tdata/
#      .tbss that the baseline module does not have too.
# The baseline is a minimal well-built plugin from the same toolchain: what
# crt files put into every module (frame_dummy in .init_array, completed.0
# in .bss, ...) is not the plugin's.
#
# Usage: check_exports.sh [--expect TEXT] --baseline BASELINE.so MODULE.so...
# Tools from $NM, $READELF, $OBJDUMP (default nm, readelf, objdump).
# Exit status 0 if every module passes, 1 otherwise.  With --expect (the
# check's own tests, on modules built to break a rule), the other way
# round: 0 only if the check fails (status 1) with a report containing TEXT.
set -u
NM=${NM:-nm}
READELF=${READELF:-readelf}
OBJDUMP=${OBJDUMP:-objdump}

if [ "$#" -ge 2 ] && [ "$1" = --expect ]; then
    expect=$2
    shift 2
    out=$(sh "$0" "$@")
    rc=$?
    echo "$out"
    if [ "$rc" -ne 1 ]; then
        echo "EXPECTED the check to fail (status 1), got status $rc" >&2
        exit 1
    fi
    case $out in
    *"$expect"*) echo "ok: failed as expected, reporting: $expect"; exit 0 ;;
    *) echo "EXPECTED a report containing: $expect" >&2; exit 1 ;;
    esac
fi
if [ "$#" -lt 3 ] || [ "$1" != --baseline ]; then
    echo "usage: $0 [--expect TEXT] --baseline BASELINE.so MODULE.so..." >&2
    exit 2
fi
baseline=$2
shift 2

# Size (decimal) of section $2 of module $1, 0 if absent.
section_size() {
    hex=$("$OBJDUMP" -h "$1" | awk -v s="$2" '$2 == s { print $3; exit }')
    if [ -z "$hex" ]; then echo 0; else printf '%d\n' "0x$hex"; fi
}

# Names of the symbols in writable data sections of module $1, sorted.
writable_symbols() {
    "$OBJDUMP" -t "$1" | awk -F '\t' '
        NF >= 2 {
            n = split($1, head, " "); section = head[n]
            m = split($2, tail, " "); name = tail[m]
            if (section == ".data" || section == ".bss" ||
                section == ".tdata" || section == ".tbss")
                print name
        }' | sort -u
}

has_symbols() {
    ! "$OBJDUMP" -t "$1" | grep -q 'no symbols'
}

for tool in "$NM" "$READELF" "$OBJDUMP"; do
    command -v "$tool" >/dev/null 2>&1 || { echo "error: $tool not found" >&2; exit 2; }
done
[ -f "$baseline" ] || { echo "error: no baseline module $baseline" >&2; exit 2; }

tmp=$(mktemp -d) || exit 2
trap 'rm -rf "$tmp"' EXIT INT TERM
writable_symbols "$baseline" > "$tmp/baseline.writable"

status=0
for module in "$@"; do
    problems=0
    say() { echo "FAIL $module: $*"; problems=1; }
    if [ ! -f "$module" ]; then
        say "no such file"
        status=1
        continue
    fi

    # 1. exported symbols: "ADDRESS TYPE NAME" (or "TYPE NAME" when the
    #    address is absent); the name is the last field, the type the one
    #    before.
    "$NM" -D --defined-only "$module" > "$tmp/exports" 2> "$tmp/nm.err" ||
        say "nm -D failed: $(cat "$tmp/nm.err")"
    awk 'NF >= 2 && $NF != "_init" && $NF != "_fini"' "$tmp/exports" > "$tmp/exported"
    entry=$(awk '$NF == "lamsa_plugin_descriptor" && $(NF-1) == "T"' "$tmp/exported" | wc -l)
    others=$(awk '!($NF == "lamsa_plugin_descriptor" && $(NF-1) == "T")' "$tmp/exported")
    if [ "$entry" -ne 1 ]; then
        say "does not export lamsa_plugin_descriptor as a function (T)"
    fi
    if [ -n "$others" ]; then
        say "exports more than lamsa_plugin_descriptor:"
        echo "$others" | sed 's/^/    /'
    fi
    if [ "$entry" -ne 1 ] || [ -n "$others" ]; then
        echo "  everything nm -D --defined-only lists:"
        sed 's/^/    /' "$tmp/exports"
    fi

    # 2. NEEDED entries
    needed=$("$READELF" -d "$module" | grep '(NEEDED)' | grep -i 'liblamsa')
    if [ -n "$needed" ]; then
        say "links liblamsa:"
        echo "$needed" | sed 's/^/    /'
    fi

    # 3. constructors and destructors
    for section in .init_array .fini_array .ctors .dtors; do
        size=$(section_size "$module" "$section")
        base=$(section_size "$baseline" "$section")
        if [ "$size" -gt "$base" ]; then
            say "$section is $size bytes (baseline $base): a constructor or destructor"
        fi
    done

    # 4. writable globals and statics
    if has_symbols "$module"; then
        writable_symbols "$module" > "$tmp/module.writable"
        extra=$(comm -23 "$tmp/module.writable" "$tmp/baseline.writable")
        if [ -n "$extra" ]; then
            say "has writable globals or statics (in .data/.bss):"
            echo "$extra" | sed 's/^/    /'
        fi
    else
        echo "note $module: stripped, writable data not checked"
    fi

    if [ "$problems" -eq 0 ]; then echo "ok   $module"; else status=1; fi
done
exit "$status"
