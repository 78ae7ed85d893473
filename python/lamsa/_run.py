"""lamsa.run: one model's LaMSA and direct-actuation simulations, their
statuses, metrics, time series and provenance."""
import ctypes
from dataclasses import dataclass, field
from typing import Optional

import numpy as np

from . import _lib, _model
from ._components import component_info
from ._context import Context
from ._tables import metric_units, series_units

ROLES = ("loading_motor", "unlatching_motor", "spring", "latch", "load")
# The solver settings of docs/solver.md, as the provenance lists them
# (numbers; "method" is a name).
SOLVER_SETTINGS = ("rtol", "atol", "max_steps", "max_evaluations", "samples")
SOLVER_NAMES = ("method",)
SOLVER_COUNTS = ("max_steps", "max_evaluations", "samples")  # integers


@dataclass
class SystemResult:
    """One system's run: status name ("ok", "latch_stuck", ...), reason
    ("" when ok), metrics {name: float} (only those its status defines),
    series {column: NumPy array} with "phase" an array of str (None unless
    recorded), and loading_limit, what set the loaded displacement y0
    ("motor", "range", "max_latching_dist" or "friction"; "" for direct
    actuation and where the spring was not loaded)."""
    status: str
    reason: str
    metrics: dict
    series: Optional[dict] = None
    loading_limit: str = ""


@dataclass
class Result:
    """lamsa.run's outcome: the LaMSA system's status, reason, metrics,
    series and loading_limit (also as .lamsa), .direct the same for direct
    actuation, and
    .provenance (lamsa version, model, solver settings, components)."""
    lamsa: SystemResult
    direct: SystemResult
    provenance: dict
    warnings: list = field(default_factory=list)

    status = property(lambda self: self.lamsa.status)
    reason = property(lambda self: self.lamsa.reason)
    metrics = property(lambda self: self.lamsa.metrics)
    series = property(lambda self: self.lamsa.series)
    loading_limit = property(lambda self: self.lamsa.loading_limit)


def _get(sim, name):
    v = ctypes.c_double()
    if _lib.engine.lamsa_simulation_get(sim, name.encode(), ctypes.byref(v)) != 0:
        return None
    return v.value


def _solver_setting(sim, name):
    v = _get(sim, "solver." + name)
    return int(v) if name in SOLVER_COUNTS and v is not None else v


def metrics_of(sim, which):
    """The metrics the run's status defines."""
    out = {}
    for name in metric_units():
        v = ctypes.c_double()
        if _lib.engine.lamsa_simulation_metric(sim, which, name.encode(), ctypes.byref(v)) == 0:
            out[name] = v.value
    return out


def series_of(sim, which):
    """The recorded rows: every column as a float array, "phase" as str."""
    rows = _lib.engine.lamsa_simulation_rows(sim, which)
    out = {}
    for k, name in enumerate(series_units()):
        column = np.empty(rows, dtype=float)
        _lib.engine.lamsa_simulation_column(
            sim, which, k, column.ctypes.data_as(ctypes.POINTER(ctypes.c_double)))
        out[name] = column
    out["phase"] = np.array([_lib.text(_lib.engine.lamsa_simulation_phase(sim, which, r))
                             for r in range(rows)], dtype=str)
    return out


def run_system(ctx, sim, which, series):
    """Runs one system; ModelError if the run fails (not a physical
    status: those are results)."""
    status = ctypes.c_int()
    first = ctx.message_count()
    if _lib.engine.lamsa_simulation_run(sim, which, ctypes.byref(status)) != 0:
        raise ctx.error(first, "lamsa: the run failed")
    return SystemResult(_lib.text(_lib.engine.lamsa_status_name(status.value)),
                        _lib.text(_lib.engine.lamsa_simulation_reason(sim, which)),
                        metrics_of(sim, which),
                        series_of(sim, which) if series else None,
                        _lib.text(_lib.engine.lamsa_simulation_loading_limit(sim, which)))


def provenance(sim, model):
    """What produced a result, as `lamsa run --json`'s provenance: lamsa's
    version, the model, the solver settings, and per role the component's
    plugin, version, ABI, file and parameter values."""
    components = {}
    for role in ROLES:
        file = ctypes.c_char_p()
        c = _lib.engine.lamsa_simulation_component(sim, role.encode(), ctypes.byref(file))
        info = component_info(c, file.value)
        names = [_lib.text(_lib.engine.lamsa_component_param(c, i).contents.name)
                 for i in range(c.contents.param_count)]
        components[role] = {"plugin": info["name"], "version": info["version"],
                            "abi": info["abi"], "file": info["file"],
                            "parameters": {n: _get(sim, f"{role}.{n}") for n in names}}
    return {"lamsa": _lib.text(_lib.engine.lamsa_version()),
            "model_file": _model.model_name(model),
            "solver": {**{s: _solver_setting(sim, s) for s in SOLVER_SETTINGS},
                       **{s: _lib.text(_lib.engine.lamsa_simulation_get_name(
                           sim, ("solver." + s).encode())) for s in SOLVER_NAMES}},
            "components": components}


def run(model, set=None, plugin_path=None, series=True):
    """Simulates a model file (a path) or YAML text (a str holding a
    newline) with overrides `set` ({"latch.mu": 0.1, ...}, as --set takes
    them): both systems, with their time series unless series=False.
    A model with a sweep runs its first point.  Raises lamsa.ModelError on
    bad input."""
    with Context(plugin_path) as ctx:
        sim = _model.load(ctx, model, set, _lib.model.lamsa_simulation_load,
                          _lib.model.lamsa_simulation_load_text)
        try:
            _lib.engine.lamsa_simulation_record(sim, 1 if series else 0)
            lamsa = run_system(ctx, sim, _lib.LAMSA, series)
            direct = run_system(ctx, sim, _lib.DIRECT, series)
            return Result(lamsa, direct, provenance(sim, model),
                          [m for m in ctx.messages() if m.severity == "warning"])
        finally:
            _lib.engine.lamsa_simulation_free(sim)
