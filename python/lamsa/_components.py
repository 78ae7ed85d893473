"""The components a context finds (`lamsa list`, `lamsa describe`)."""
import ctypes

from . import _lib
from ._context import Context


def component_info(component, file):
    """A lamsa_component (a non-NULL pointer) and its plugin's file as a
    dict: name, kind, version, summary, citation, file, abi."""
    c = component.contents
    return {"name": _lib.text(c.name), "kind": _lib.KINDS.get(c.kind, str(c.kind)),
            "version": _lib.text(c.version), "summary": _lib.text(c.summary),
            "citation": _lib.text(c.citation), "file": _lib.text(file),
            "abi": f"{c.abi_major}.{c.abi_minor}"}


def param_rows(component):
    """The component's parameter table as dicts: name, unit, default (None
    for a required one), min, max, doc and each flag as a boolean."""
    rows = []
    for i in range(component.contents.param_count):
        p = _lib.engine.lamsa_component_param(component, i).contents
        row = {"name": _lib.text(p.name), "unit": _lib.text(p.unit),
               "default": None if p.flags & _lib.PARAM_FLAGS["required"] else p.default_value,
               "min": p.min, "max": p.max}
        row.update({flag: bool(p.flags & bit) for flag, bit in _lib.PARAM_FLAGS.items()})
        row["doc"] = _lib.text(p.doc)
        rows.append(row)
    return rows


def components(plugin_path=None):
    """Every component found (plugin_path, then $LAMSA_PLUGIN_PATH, then
    the installed plugins), in `lamsa list` order, as dicts: name, kind
    ("motor", "spring", "latch", "load"), version, summary, citation, file
    (the plugin's), abi."""
    with Context(plugin_path) as ctx:
        out = []
        for i in range(_lib.engine.lamsa_component_count(ctx.handle)):
            file = ctypes.c_char_p()
            c = _lib.engine.lamsa_component_at(ctx.handle, i, ctypes.byref(file))
            out.append(component_info(c, file.value))
        return out


def describe(name, plugin_path=None):
    """Component `name` as components() gives it, with "parameters": its
    parameter table (param_rows).  KeyError for an unknown name."""
    with Context(plugin_path) as ctx:
        file = ctypes.c_char_p()
        c = _lib.engine.lamsa_component_find(ctx.handle, name.encode(), ctypes.byref(file))
        if not c:
            raise KeyError(f"no component named {name!r} (lamsa.components() lists them)")
        info = component_info(c, file.value)
        info["parameters"] = param_rows(c)
        return info
