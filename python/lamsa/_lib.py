"""The ctypes bindings of liblamsa (<lamsa/lamsa.h>) and liblamsa-model
(<lamsa/model.h>): every function with its argument and result types.

The libraries are found, in order, in $LAMSA_LIBRARY_DIR (a build tree's
``core`` directory), in the library directory lamsa was installed into
(``_config.LIBDIR``, written by meson at build time), and by the dynamic
loader's own search (``liblamsa.so.0``).  ctypes releases the GIL during
every call, so simulations run on threads in parallel.
"""
import ctypes
import os

try:
    from . import _config
except ImportError:  # the source tree: no configured file
    _config = None

LIBRARY_DIR_VARIABLE = "LAMSA_LIBRARY_DIR"

c_double_p = ctypes.POINTER(ctypes.c_double)
c_int_p = ctypes.POINTER(ctypes.c_int)
c_size_t_p = ctypes.POINTER(ctypes.c_size_t)
c_char_pp = ctypes.POINTER(ctypes.c_char_p)


class Param(ctypes.Structure):
    """<lamsa/plugin.h>'s lamsa_param."""
    _fields_ = [("name", ctypes.c_char_p), ("unit", ctypes.c_char_p),
                ("default_value", ctypes.c_double), ("min", ctypes.c_double),
                ("max", ctypes.c_double), ("flags", ctypes.c_uint32),
                ("doc", ctypes.c_char_p)]


class Component(ctypes.Structure):
    """The leading fields of <lamsa/plugin.h>'s lamsa_component (those a
    host reads; its parameters are read through lamsa_component_param)."""
    _fields_ = [("abi_major", ctypes.c_uint32), ("abi_minor", ctypes.c_uint32),
                ("struct_size", ctypes.c_uint32), ("kind", ctypes.c_uint32),
                ("name", ctypes.c_char_p), ("version", ctypes.c_char_p),
                ("summary", ctypes.c_char_p), ("citation", ctypes.c_char_p),
                ("params", ctypes.c_void_p), ("param_count", ctypes.c_uint32),
                ("param_size", ctypes.c_uint32)]


class Components(ctypes.Structure):
    """<lamsa/lamsa.h>'s lamsa_components."""
    _fields_ = [("loading_motor", ctypes.c_char_p), ("unlatching_motor", ctypes.c_char_p),
                ("spring", ctypes.c_char_p), ("latch", ctypes.c_char_p),
                ("load", ctypes.c_char_p)]


Param_p = ctypes.POINTER(Param)
Component_p = ctypes.POINTER(Component)
ctx_p = ctypes.c_void_p
sim_p = ctypes.c_void_p
sweep_p = ctypes.c_void_p
size_t = ctypes.c_size_t
c_int = ctypes.c_int
c_str = ctypes.c_char_p

# name: (result type, argument types)
ENGINE_FUNCTIONS = {
    "lamsa_version": (c_str, []),
    "lamsa_context_new": (ctx_p, [c_str]),
    "lamsa_context_free": (None, [ctx_p]),
    "lamsa_message_count": (size_t, [ctx_p]),
    "lamsa_message": (c_str, [ctx_p, size_t]),
    "lamsa_message_parts": (c_str, [ctx_p, size_t, c_int_p, c_char_pp, c_int_p, c_int_p]),
    "lamsa_simulation_new": (sim_p, [ctx_p, ctypes.POINTER(Components)]),
    "lamsa_simulation_free": (None, [sim_p]),
    "lamsa_simulation_set": (c_int, [sim_p, c_str, ctypes.c_double]),
    "lamsa_simulation_get": (c_int, [sim_p, c_str, c_double_p]),
    "lamsa_simulation_get_name": (c_str, [sim_p, c_str]),
    "lamsa_simulation_run": (c_int, [sim_p, c_int, c_int_p]),
    "lamsa_simulation_metric": (c_int, [sim_p, c_int, c_str, c_double_p]),
    "lamsa_simulation_reason": (c_str, [sim_p, c_int]),
    "lamsa_simulation_loading_limit": (c_str, [sim_p, c_int]),
    "lamsa_status_name": (c_str, [c_int]),
    "lamsa_metric_count": (size_t, []),
    "lamsa_metric_name": (c_str, [size_t, c_char_pp]),
    "lamsa_simulation_record": (None, [sim_p, c_int]),
    "lamsa_series_column_count": (size_t, []),
    "lamsa_series_column_name": (c_str, [size_t, c_char_pp]),
    "lamsa_simulation_rows": (size_t, [sim_p, c_int]),
    "lamsa_simulation_column": (c_int, [sim_p, c_int, size_t, c_double_p]),
    "lamsa_simulation_phase": (c_str, [sim_p, c_int, size_t]),
    "lamsa_component_count": (size_t, [ctx_p]),
    "lamsa_component_at": (Component_p, [ctx_p, size_t, c_char_pp]),
    "lamsa_component_find": (Component_p, [ctx_p, c_str, c_char_pp]),
    "lamsa_component_param": (Param_p, [Component_p, ctypes.c_uint32]),
    "lamsa_simulation_component": (Component_p, [sim_p, c_str, c_char_pp]),
}

MODEL_FUNCTIONS = {
    "lamsa_simulation_load": (sim_p, [ctx_p, c_str, c_char_pp, size_t]),
    "lamsa_simulation_load_text": (sim_p, [ctx_p, c_str, c_str, size_t, c_char_pp, size_t]),
    "lamsa_sweep_load": (sweep_p, [ctx_p, c_str, c_char_pp, size_t]),
    "lamsa_sweep_load_text": (sweep_p, [ctx_p, c_str, c_str, size_t, c_char_pp, size_t]),
    "lamsa_sweep_free": (None, [sweep_p]),
    "lamsa_sweep_points": (size_t, [sweep_p]),
    "lamsa_sweep_axis_count": (size_t, [sweep_p]),
    "lamsa_sweep_axis": (c_str, [sweep_p, size_t, c_size_t_p, ctypes.POINTER(c_double_p)]),
    "lamsa_sweep_axis_unit": (c_str, [sweep_p, size_t]),
    "lamsa_sweep_coupled_count": (size_t, [sweep_p]),
    "lamsa_sweep_coupled": (c_str, [sweep_p, size_t, c_char_pp]),
    "lamsa_sweep_coordinates": (c_int, [sweep_p, size_t, c_double_p]),
    "lamsa_sweep_simulation": (sim_p, [sweep_p, size_t]),
}


def _candidates(soname):
    """Where to look for a library, in order."""
    directory = os.environ.get(LIBRARY_DIR_VARIABLE)
    if directory:
        yield os.path.join(directory, soname)
    if _config is not None and _config.LIBDIR:
        yield os.path.join(_config.LIBDIR, soname)
    yield soname


def _open(soname):
    tried = []
    for path in _candidates(soname):
        if os.sep in path and not os.path.exists(path):
            tried.append(path)
            continue
        try:
            # RTLD_GLOBAL: liblamsa-model's dependency on liblamsa.so.0 is
            # then met by the one already loaded, wherever it was found.
            return ctypes.CDLL(path, mode=ctypes.RTLD_GLOBAL)
        except OSError as e:
            tried.append(f"{path} ({e})")
    raise ImportError(f"lamsa: cannot load {soname}; tried {', '.join(tried)}. "
                      f"Set {LIBRARY_DIR_VARIABLE} to the directory holding it.")


def _declare(lib, functions):
    for name, (restype, argtypes) in functions.items():
        f = getattr(lib, name)
        f.restype = restype
        f.argtypes = argtypes
    return lib


engine = _declare(_open("liblamsa.so.0"), ENGINE_FUNCTIONS)
model = _declare(_open("liblamsa-model.so.0"), MODEL_FUNCTIONS)

LAMSA = 0   # lamsa_system_kind: LAMSA_SYSTEM_LAMSA
DIRECT = 1  # LAMSA_SYSTEM_DIRECT

# <lamsa/plugin.h>'s LAMSA_PARAM_* flags, by readable name.
PARAM_FLAGS = {"required": 0x1, "inf_ok": 0x2, "boolean": 0x4, "min_exclusive": 0x8,
               "max_exclusive": 0x10, "derived": 0x20}
# <lamsa/plugin.h>'s lamsa_kind.
KINDS = {1: "motor", 2: "spring", 3: "latch", 4: "load"}


def text(b):
    """A C string as str (None stays None)."""
    return None if b is None else b.decode("utf-8", "replace")
