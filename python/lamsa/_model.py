"""A model given as a path or as YAML text, and --set-style overrides."""
import ctypes
import math
import os

TEXT_NAME = "<text>"  # stands for the file in messages about YAML text


def is_text(model):
    """A str holding a newline is YAML text; anything else (a str without
    one, a pathlib.Path, bytes of a path) names a file."""
    return isinstance(model, str) and "\n" in model


def model_name(model):
    """What messages and the provenance call the model."""
    return TEXT_NAME if is_text(model) else os.fsdecode(model)


def format_value(value):
    """A value as a plain YAML scalar of a model file: numbers (±∞ as
    .inf / -.inf), booleans, or a str as written ("= 2 * load.mass")."""
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, str):
        return value
    if isinstance(value, int):
        return str(value)
    v = float(value)
    if math.isinf(v):
        return ".inf" if v > 0 else "-.inf"
    if math.isnan(v):
        return ".nan"
    return repr(v)


def overrides(values):
    """`set` ({"latch.mu": 0.1}) as a C array of "ROLE.PARAM=VALUE" and its
    length."""
    items = [f"{k}={format_value(v)}".encode() for k, v in (values or {}).items()]
    return (ctypes.c_char_p * max(len(items), 1))(*items), len(items)


def load(ctx, model, values, from_file, from_text):
    """Calls from_file(ctx, path, sets, n) or from_text(ctx, name, text,
    len, sets, n) (lamsa_simulation_load / lamsa_sweep_load and their _text
    forms); raises ModelError with the context's messages on NULL."""
    sets, n = overrides(values)
    first = ctx.message_count()
    if is_text(model):
        data = model.encode()
        handle = from_text(ctx.handle, TEXT_NAME.encode(), data, len(data), sets, n)
    else:
        handle = from_file(ctx.handle, os.fsencode(model), sets, n)
    if not handle:
        raise ctx.error(first, f"{model_name(model)}: cannot load the model")
    return handle
