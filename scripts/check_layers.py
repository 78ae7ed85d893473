#!/usr/bin/env python3
"""The layers of core/ and the one direction they may depend in, checked at
every build (core/meson.build): an #include of a higher layer's header stops
the build.

    engine (liblamsa)                      applications
    base  <  host  <  system  <  solver  <  api  <  model  <  output  <  sweep, sensitivity,
                                                                        plot, scaffold  <  cli

- base: diagnostics, identifiers, message text and name suggestions;
- host: plugin search path, dlopen, descriptor checks, lamsa's own modules;
- system: instances of one set of components and values (a system spec);
- solver: the phases, the integrator, results and metrics;
- api: the C API of <lamsa/lamsa.h> (contexts, simulations of components);
- model: model files (YAML), expressions, sweeps' grids;
- output: tables, JSON, CSV, provenance; then the commands' libraries.

A file may include headers of its own folder and of lower layers; the
layers on one rank (sweep, sensitivity, plot, scaffold) not each other's.
<lamsa/...> headers (the public ABI and API) are open to all.

Usage: check_layers.py CORE_DIR [STAMP]  (writes STAMP when clean)
"""
import os
import re
import sys

RANK = {"base": 0, "host": 1, "system": 2, "solver": 3, "api": 4, "model": 5, "output": 6,
        "sweep": 7, "sensitivity": 7, "plot": 7, "scaffold": 7, "cli": 8}
INCLUDE = re.compile(r'\s*#\s*include\s+"([^"]+)"')


def layer_of(core, path):
    """The layer a file under core/ belongs to (None: not in a layer's
    folder)."""
    parts = os.path.relpath(path, core).split(os.sep)
    return parts[0] if len(parts) > 1 and parts[0] in RANK else None


def layer_of_include(name):
    head = name.split("/")[0] if "/" in name else None
    return head if head in RANK else None


def violations(core):
    for folder, _, files in os.walk(core):
        for f in sorted(files):
            if not f.endswith((".c", ".h")):
                continue
            path = os.path.join(folder, f)
            mine = layer_of(core, path)
            if mine is None:
                continue
            with open(path, encoding="utf-8", errors="replace") as text:
                for number, line in enumerate(text, 1):
                    m = INCLUDE.match(line)
                    theirs = layer_of_include(m.group(1)) if m else None
                    if theirs is None or theirs == mine or RANK[theirs] < RANK[mine]:
                        continue
                    yield "%s:%d: %s includes \"%s\" of the %s layer, which %s" % (
                        path, number, mine, m.group(1), theirs,
                        "is above it" if RANK[theirs] > RANK[mine] else "is beside it")


def main():
    core = sys.argv[1]
    found = list(violations(core))
    for v in found:
        print(v, file=sys.stderr)
    if found:
        print("check_layers: %d include(s) against the layers (scripts/check_layers.py)"
              % len(found), file=sys.stderr)
        return 1
    if len(sys.argv) > 2:
        with open(sys.argv[2], "w") as stamp:
            stamp.write("layers ok\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
