"""lamsa: simulations of latch-mediated spring actuation from Python
(docs/python.md), over liblamsa and liblamsa-model through ctypes.

    import lamsa
    r = lamsa.run("models/cook2022-table-a1.yaml", set={"latch.mu": 0.1})
    r.status, r.metrics["v_to"], r.series["t"], r.direct.metrics["P_max"]
    table = lamsa.sweep("models/cook2022-fig3.yaml")
    lamsa.components(), lamsa.describe("hill_muscle")
"""
from . import _lib
from ._components import components, describe
from ._errors import Message, ModelError
from ._run import Result, SystemResult, run
from ._sweep import sweep
from ._tables import metric_units, series_units

__version__ = _lib.text(_lib.engine.lamsa_version())

__all__ = ["run", "sweep", "components", "describe", "metric_units", "series_units",
           "Result", "SystemResult", "ModelError", "Message", "__version__"]
