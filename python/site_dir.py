"""Where to install the package for meson: argv[1] the prefix, argv[2]
meson's choice (py.get_install_dir()).  Prints meson's choice if this
interpreter searches it; else the interpreter's own package directory
below the prefix with the fewest path components (Debian's python3 skips
/usr/local/lib/python3/dist-packages, meson's choice for prefix
/usr/local, and searches /usr/local/lib/python3.X/dist-packages); else
meson's choice (a prefix python3 does not search: PYTHONPATH must name it,
docs/python.md)."""
import os
import sys

prefix, chosen = os.path.abspath(sys.argv[1]), os.path.normpath(sys.argv[2])
searched = [os.path.normpath(p) for p in sys.path if p]
below = [p for p in searched
         if os.path.basename(p) in ("dist-packages", "site-packages")
         and os.path.commonpath([p, prefix]) == prefix]
if chosen in searched or not below:
    print(chosen)
else:
    print(min(below, key=lambda p: len(os.path.relpath(p, prefix).split(os.sep))))
