#!/bin/sh
# Fails when docs/components.md differs from `lamsa describe --markdown`
# over the built-in plugins.  Regenerate with:  ninja -C BUILD components-doc
lamsa="$1"; doc="$2"
tmp=$(mktemp) || exit 1
trap 'rm -f "$tmp"' EXIT
"$lamsa" describe --markdown > "$tmp" || { echo "lamsa describe --markdown failed"; exit 1; }
if ! diff -u "$doc" "$tmp"; then
    echo "docs/components.md is out of date: run 'ninja -C <build> components-doc'"
    exit 1
fi
echo "docs/components.md is up to date"
