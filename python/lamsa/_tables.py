"""The metrics and time-series columns of liblamsa, with their units."""
import ctypes

from . import _lib


def _named(count, name_at):
    out = {}
    for i in range(count()):
        unit = ctypes.c_char_p()
        name = name_at(i, ctypes.byref(unit))
        out[_lib.text(name)] = _lib.text(unit.value)
    return out


def metric_units():
    """{metric: SI unit} of docs/model.md §7, in the library's order."""
    return _named(_lib.engine.lamsa_metric_count, _lib.engine.lamsa_metric_name)


def series_units():
    """{time-series column: SI unit}, as the time-series files' headers."""
    return _named(_lib.engine.lamsa_series_column_count, _lib.engine.lamsa_series_column_name)
