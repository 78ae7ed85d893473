"""lamsa.sweep: a model's sweep grid (docs/sweeps.md), its points run on a
thread pool, as the columns of the command's sweep CSV."""
import ctypes
import os
from collections import namedtuple
from concurrent.futures import ThreadPoolExecutor

import numpy as np

from . import _lib, _model
from ._context import Context
from ._progress import progress_for
from ._run import metrics_of
from ._tables import metric_units

# The metrics compared with direct actuation (the CSV's direct.* and
# ratio.* columns) and the ratio's direction: LaMSA/direct, except times
# (t_to): direct/LaMSA, so that > 1 means LaMSA does better.
COMPARED = ("t_to", "v_to", "v_max", "a_max", "KE_max", "P_max")
INVERTED = ("t_to",)
BAD_PARAMETER = "bad_parameter"

# One point's outcome: its axis values, coupled parameter values, the
# (LaMSA, direct) statuses, what limited LaMSA's loading ("" if nothing:
# lamsa_simulation_loading_limit) and the (LaMSA, direct) metric dicts.
PointResult = namedtuple("PointResult", "coord coupled statuses loading_limit metrics")


class _Grid:
    """A lamsa_sweep's axes and coupled parameters, with their columns."""

    def __init__(self, handle):
        self.handle = handle
        self.points = _lib.model.lamsa_sweep_points(handle)
        self.axes = []
        for k in range(_lib.model.lamsa_sweep_axis_count(handle)):
            name = _lib.text(_lib.model.lamsa_sweep_axis(handle, k, None, None))
            self.axes.append(f"{name} [{_lib.text(_lib.model.lamsa_sweep_axis_unit(handle, k))}]")
        self.coupled = []
        for k in range(_lib.model.lamsa_sweep_coupled_count(handle)):
            unit = ctypes.c_char_p()
            name = _lib.text(_lib.model.lamsa_sweep_coupled(handle, k, ctypes.byref(unit)))
            self.coupled.append((name, f"{name} [{_lib.text(unit.value)}]"))

    def coordinates(self, point):
        coord = (ctypes.c_double * max(len(self.axes), 1))()
        _lib.model.lamsa_sweep_coordinates(self.handle, point, coord)
        return list(coord)[:len(self.axes)]


def _run_point(grid, point):
    """One point's PointResult.  A point whose values the library refuses, or whose
    components fail to be made or prepared (a run that returns an error),
    is bad_parameter in both systems with no coupled values, as in the
    CSV."""
    coord = grid.coordinates(point)
    bad = PointResult(coord, [float("nan")] * len(grid.coupled),
                      (BAD_PARAMETER, BAD_PARAMETER), "", ({}, {}))
    sim = _lib.model.lamsa_sweep_simulation(grid.handle, point)
    if not sim:
        return bad
    try:
        coupled = []
        for name, _ in grid.coupled:
            v = ctypes.c_double()
            _lib.engine.lamsa_simulation_get(sim, name.encode(), ctypes.byref(v))
            coupled.append(v.value)
        statuses, metrics = [], []
        for which in (_lib.LAMSA, _lib.DIRECT):
            status = ctypes.c_int()
            if _lib.engine.lamsa_simulation_run(sim, which, ctypes.byref(status)) != 0:
                return bad
            statuses.append(_lib.text(_lib.engine.lamsa_status_name(status.value)))
            metrics.append(metrics_of(sim, which))
        limit = _lib.text(_lib.engine.lamsa_simulation_loading_limit(sim, _lib.LAMSA))
        return PointResult(coord, coupled, tuple(statuses), limit, tuple(metrics))
    finally:
        _lib.engine.lamsa_simulation_free(sim)


def _ratio(lamsa, direct, metric):
    a, b = lamsa.get(metric), direct.get(metric)
    if a is None or b is None or a == 0 or b == 0:
        return float("nan")
    return b / a if metric in INVERTED else a / b


def _columns(grid, results):
    """The CSV's columns, in its order, as NumPy arrays (NaN: an empty
    numeric cell; the statuses and lamsa.loading_limit are str, "" where
    the spring was not loaded)."""
    units = metric_units()
    cols = {"point": np.arange(len(results), dtype=np.int64)}
    for k, header in enumerate(grid.axes):
        cols[header] = np.array([r.coord[k] for r in results], dtype=float)
    for k, (_, header) in enumerate(grid.coupled):
        cols[header] = np.array([r.coupled[k] for r in results], dtype=float)
    for s, system in enumerate(("lamsa", "direct")):
        cols[f"{system}.status"] = np.array([r.statuses[s] for r in results], dtype=str)
    cols["lamsa.loading_limit"] = np.array([r.loading_limit for r in results], dtype=str)
    nan = float("nan")
    for system, s, names in (("lamsa", 0, list(units)), ("direct", 1, COMPARED)):
        for m in names:
            cols[f"{system}.{m} [{units[m]}]"] = np.array(
                [r.metrics[s].get(m, nan) for r in results], dtype=float)
    for m in COMPARED:
        cols[f"ratio.{m}"] = np.array([_ratio(*r.metrics, m) for r in results], dtype=float)
    return cols


def _run_points(grid, threads, bar):
    """Every point's PointResult, in grid order, on a pool of `threads`."""
    results, failures = [], 0
    with ThreadPoolExecutor(max_workers=threads or os.cpu_count() or 1) as pool:
        for result in pool.map(lambda i: _run_point(grid, i), range(grid.points)):
            results.append(result)
            failures += any(s != "ok" for s in result.statuses)
            if bar:
                bar.update(len(results), failures, final=len(results) == grid.points)
    return results


def _as_frame(cols):
    try:
        import pandas
    except ImportError:
        return cols
    return pandas.DataFrame(cols)


def sweep(model, set=None, threads=None, progress=None, plugin_path=None):
    """Runs the sweep: section of a model file (a path) or YAML text (a str
    holding a newline), with overrides `set`, every point's LaMSA and
    direct-actuation simulation on `threads` threads (None: every core).
    Returns the columns of `lamsa sweep`'s CSV (docs/sweeps.md) as a pandas
    DataFrame when pandas is importable, else a dict of NumPy arrays; an
    empty cell is NaN.  A progress line goes to stderr when progress is
    True, or None and stderr is a terminal.  Raises lamsa.ModelError on
    bad input."""
    with Context(plugin_path) as ctx:
        handle = _model.load(ctx, model, set, _lib.model.lamsa_sweep_load,
                             _lib.model.lamsa_sweep_load_text)
        try:
            grid = _Grid(handle)
            results = _run_points(grid, threads, progress_for(progress, grid.points))
            return _as_frame(_columns(grid, results))
        finally:
            _lib.model.lamsa_sweep_free(handle)
