"""The Python package `lamsa` against independent numbers and the command:
Table A1 (tests/reference/table-a1.csv) through lamsa.run and lamsa.sweep,
the metrics, statuses and provenance of `lamsa run --json`, the cells of
`lamsa sweep`'s CSV, time series against the metrics they end at, threads
against serial, errors with their positions, a plugin from outside the
build's plugin directory, the component tables, and docs/python.md's
Fig. 3 example against tests/reference/fig3.csv.

Environment (tests/python/meson.build): LAMSA_SOURCE_ROOT, LAMSA_COMMAND
(the lamsa executable), LAMSA_TEST_PLUGIN_DIR (the test plugins of
tests/solver), LAMSA_LIBRARY_DIR and PYTHONPATH (the package in the tree).
"""
import csv
import io
import json
import math
import os
import re
import subprocess
import sys
import tempfile
import types
import unittest
from unittest import mock

import numpy as np

import lamsa

ROOT = os.environ["LAMSA_SOURCE_ROOT"]
COMMAND = os.environ["LAMSA_COMMAND"]
TABLE_A1 = os.path.join(ROOT, "models", "cook2022-table-a1.yaml")
FIG3 = os.path.join(ROOT, "models", "cook2022-fig3.yaml")
RTOL = 1e-6


def reference_rows():
    """tests/reference/table-a1.csv as dicts of floats (motor: its name)."""
    with open(os.path.join(ROOT, "tests", "reference", "table-a1.csv")) as f:
        return [{k: (v if k == "motor" else float(v)) for k, v in row.items()}
                for row in csv.DictReader(f)]


def reference_metrics(row, system):
    prefix = system + "_"
    return {k[len(prefix):]: v for k, v in row.items() if k.startswith(prefix)}


def row_sets(row):
    return {"load.mass": row["load_mass"], "loading_motor.v_max": row["v_max"],
            "loading_motor.r_act": row["r_act"]}


def cli_number(v):
    return float(v) if isinstance(v, str) else v


# The Table A1 system as YAML text, `load` left to the caller.
SYSTEM_TEXT = """\
name: text model
loading_motor: {plugin: hill_muscle, F_max: 20, v_max: 5, L_opt: 0.010, L_initial: 0.010, r_act: 200}
unlatching_motor: {plugin: linear_motor, F_max: 0.25, v_max: 1, range: 0.005}
spring: {plugin: exponential_spring, k0: 2000, l_c: 0.010, F_max: 20, mass: 2.0e-5}
latch: {plugin: rounded_latch, radius: 2.0e-4, mass: 0.003}
solver: {rtol: 1.0e-10, atol: 1.0e-14}
"""

# A sweep with a free variable, a coupled parameter and a point out of
# range (radius -2e-4 at s = -1).
SWEEP_TEXT = SYSTEM_TEXT.replace("radius: 2.0e-4", "radius: '= 2.0e-4 * s'") + """\
load: {plugin: point_mass, mass: 0.01}
sweep:
  s: [1, -1, 2]
  load.mass: [0.001, 0.1]
"""


class TestAssertions(unittest.TestCase):
    def assertClose(self, got, want, what):
        self.assertTrue(math.isclose(got, want, rel_tol=RTOL, abs_tol=0.0),
                        f"{what}: {got!r}, expected {want!r}")

    def assertSameColumns(self, a, b):
        self.assertEqual(list(a), list(b))
        for k in a:
            x, y = np.asarray(a[k]), np.asarray(b[k])
            if x.dtype.kind == "f":
                np.testing.assert_array_equal(x, y, err_msg=k)  # NaN equals NaN
            else:
                self.assertEqual(list(x), list(y), k)


class RunTest(TestAssertions):
    def test_table_a1_metrics(self):
        for row in reference_rows():
            r = lamsa.run(TABLE_A1, set=row_sets(row), series=False)
            self.assertEqual((r.status, r.direct.status), ("ok", "ok"))
            self.assertEqual(r.reason, "")
            for system, result in (("lamsa", r), ("direct", r.direct)):
                want = reference_metrics(row, system)
                self.assertTrue(want)
                for name, value in want.items():
                    self.assertClose(result.metrics[name], value,
                                     f"{system} {name} at {row['load_mass']} kg, {row['motor']}")

    def test_the_commands_json(self):
        out = subprocess.run([COMMAND, "run", TABLE_A1, "--json", "--set", "latch.mu=0.05"],
                             capture_output=True, text=True, check=True).stdout
        cli = json.loads(out)
        r = lamsa.run(TABLE_A1, set={"latch.mu": 0.05})
        for system, result in (("lamsa", r.lamsa), ("direct", r.direct)):
            self.assertEqual(result.status, cli[system]["status"])
            self.assertEqual(result.metrics, cli[system]["metrics"])
            self.assertEqual(result.loading_limit, cli[system].get("loading_limit", ""))
        self.assertEqual(r.loading_limit, "motor")
        prov, want = r.provenance, cli["provenance"]
        self.assertEqual(prov["lamsa"], want["lamsa"])
        self.assertEqual(prov["model_file"], want["model_file"])
        for k, v in want["solver"].items():
            self.assertEqual(prov["solver"][k], v, k)
        for role, c in want["components"].items():
            got = prov["components"][role]
            for k in ("plugin", "version", "abi", "file"):
                self.assertEqual(got[k], c[k], f"{role} {k}")
            self.assertEqual(got["parameters"],
                             {k: cli_number(v) for k, v in c["parameters"].items()}, role)
        self.assertEqual(prov["components"]["latch"]["parameters"]["mu"], 0.05)

    def test_series_end_at_take_off(self):
        r = lamsa.run(TABLE_A1)
        units = lamsa.series_units()
        for system, result in (("lamsa", r.lamsa), ("direct", r.direct)):
            s = result.series
            self.assertEqual(set(s), set(units) | {"phase"}, system)
            n = len(s["t"])
            self.assertGreater(n, 2)
            for k, column in s.items():
                self.assertEqual(column.shape, (n,), f"{system} {k}")
            self.assertTrue(np.all(np.diff(s["t"]) >= 0), system)
            self.assertClose(s["t"][-1], result.metrics["t_to"], f"{system} last t")
            self.assertClose(s["ydot"][-1], result.metrics["v_to"], f"{system} last ydot")
            self.assertClose(float(np.max(s["ydot"])), result.metrics["v_max"], system)
        self.assertEqual(sorted(set(r.series["phase"])), ["actuation", "unlatching"])
        self.assertEqual(set(r.direct.series["phase"]), {"direct"})
        self.assertClose(r.series["y"][0], r.metrics["y0"], "first y")

    def test_no_series_when_not_asked(self):
        r = lamsa.run(TABLE_A1, series=False)
        self.assertIsNone(r.series)
        self.assertIsNone(r.direct.series)

    def test_text_and_file_give_the_same(self):
        text = SYSTEM_TEXT + "load: {plugin: point_mass, mass: 0.01}\n"
        a = lamsa.run(text, series=False)
        b = lamsa.run(TABLE_A1, series=False)
        self.assertEqual(a.metrics, b.metrics)
        self.assertEqual(a.direct.metrics, b.direct.metrics)
        self.assertEqual(a.provenance["model_file"], "<text>")

    def test_a_status_not_ok_has_a_reason_and_fewer_metrics(self):
        # Friction 0.9 on the latch's slope: the unlatching motor cannot
        # move the latch (docs/model.md), so there is no take-off.
        r = lamsa.run(TABLE_A1, set={"latch.mu": 0.9})
        self.assertEqual(r.status, "latch_stuck")
        self.assertNotEqual(r.reason, "")
        self.assertNotIn("v_to", r.metrics)
        self.assertIn("y0", r.metrics)
        self.assertEqual(r.direct.status, "ok")


class ErrorTest(unittest.TestCase):
    def test_a_bad_value_names_its_position(self):
        text = SYSTEM_TEXT + "load: {plugin: point_mass, mass: -0.01}\n"
        line = text.count("\n", 0, text.index("mass: -0.01")) + 1
        column = text.index("-0.01") - text.rindex("\n", 0, text.index("-0.01"))
        with self.assertRaises(lamsa.ModelError) as caught:
            lamsa.run(text)
        e = caught.exception
        self.assertEqual((e.file, e.line, e.column), ("<text>", line, column))
        self.assertIn("mass in load", e.message)
        self.assertTrue(e.messages)
        self.assertTrue(all(isinstance(m, lamsa.Message) for m in e.messages))
        self.assertIn(f"<text>:{line}:{column}: error:", str(e))

    def test_an_unknown_parameter_in_a_file(self):
        with tempfile.TemporaryDirectory() as d:
            path = os.path.join(d, "bad.yaml")
            with open(path, "w") as f:
                f.write(SYSTEM_TEXT + "load: {plugin: point_mass, mas: 0.01}\n")
            with self.assertRaises(lamsa.ModelError) as caught:
                lamsa.sweep(path)
            e = caught.exception
            self.assertEqual(e.file, path)
            self.assertEqual(e.line, SYSTEM_TEXT.count("\n") + 1)
            self.assertGreater(e.column, 0)

    def test_a_bad_set_and_a_missing_file(self):
        with self.assertRaises(lamsa.ModelError) as caught:
            lamsa.run(TABLE_A1, set={"latch.nu": 0.1})
        self.assertIn("nu", caught.exception.message)
        with self.assertRaises(lamsa.ModelError):
            lamsa.run(os.path.join(ROOT, "models", "no-such-model.yaml"))


class SweepTest(TestAssertions):
    def test_fig3_against_the_reference(self):
        table = lamsa.sweep(FIG3, progress=False)
        units = lamsa.metric_units()
        cols = {k: np.asarray(table[k]) for k in table}
        self.assertEqual(len(cols["point"]), 2 * 2 * 41)
        for row in reference_rows():
            at = np.flatnonzero(np.isclose(cols["load.mass [kg]"], row["load_mass"], rtol=1e-12)
                                & (cols["loading_motor.v_max [m/s]"] == row["v_max"])
                                & (cols["loading_motor.r_act [1/s]"] == row["r_act"]))
            self.assertEqual(len(at), 1, row)
            i = at[0]
            for system in ("lamsa", "direct"):
                self.assertEqual(cols[f"{system}.status"][i], "ok")
                for name, value in reference_metrics(row, system).items():
                    self.assertClose(cols[f"{system}.{name} [{units[name]}]"][i], value,
                                     f"{system} {name} at {row['load_mass']} kg")

    def assertCommandsCsv(self, text, plugin_path=None):
        """lamsa.sweep's dict of arrays has the cells of `lamsa sweep`'s
        CSV for the model `text`; returns it."""
        with tempfile.TemporaryDirectory() as d:
            path = os.path.join(d, "sweep.yaml")
            with open(path, "w") as f:
                f.write(text)
            extra = ["--plugin-path", plugin_path] if plugin_path else []
            out = subprocess.run([COMMAND, "sweep", path, "--threads", "2", *extra],
                                 capture_output=True, text=True, check=True).stdout
        rows = list(csv.reader(io.StringIO(out)))
        with mock.patch.dict(sys.modules, {"pandas": None}):  # the dict of arrays
            table = lamsa.sweep(text, progress=False, plugin_path=plugin_path)
        self.assertIsInstance(table, dict)
        self.assertEqual(list(table), rows[0])
        self.assertEqual(len(table["point"]), len(rows) - 1)
        for k, header in enumerate(rows[0]):
            for i, line in enumerate(rows[1:]):
                got, cell = table[header][i], line[k]
                if header.endswith("status") or header == "lamsa.loading_limit":
                    self.assertEqual(got, cell, f"{header} of point {i}")
                elif cell == "":
                    self.assertTrue(math.isnan(got), f"{header} of point {i}: {got}")
                else:
                    self.assertEqual(got, float(cell), f"{header} of point {i}")
        return table

    def test_the_commands_csv(self):
        table = self.assertCommandsCsv(SWEEP_TEXT)
        self.assertIn("latch.radius [m]", table)
        self.assertEqual(list(table["lamsa.status"]).count("bad_parameter"), 2)
        for status, limit in zip(table["lamsa.status"], table["lamsa.loading_limit"]):
            self.assertEqual(limit == "", status == "bad_parameter", (status, limit))

    def test_the_commands_csv_for_failing_components(self):
        # faulty_spring (tests/solver/plugins) returns prepare_status from
        # prepare: 0 ok (then NaN once the load rises above fail_above = 0:
        # solver_failed), 2 latch_stuck, -1 an error (the point is then
        # bad_parameter), 99 no status at all.
        text = SYSTEM_TEXT.replace(
            "spring: {plugin: exponential_spring, k0: 2000, l_c: 0.010, F_max: 20, mass: 2.0e-5}",
            "spring: {plugin: faulty_spring, k: 2000, fail_above: 0}") + """\
load: {plugin: point_mass, mass: 0.01}
sweep: {spring.prepare_status: [0, 2, -1, 99]}
"""
        self.assertIn("faulty_spring", text)
        table = self.assertCommandsCsv(text, os.environ["LAMSA_TEST_PLUGIN_DIR"])
        self.assertEqual(list(table["lamsa.status"])[:3], ["solver_failed", "latch_stuck", "bad_parameter"])

    def test_threads_give_the_serial_results(self):
        sets = {"solver.rtol": 1e-8, "solver.atol": 1e-12}
        with mock.patch.dict(sys.modules, {"pandas": None}):
            serial = lamsa.sweep(FIG3, set=sets, threads=1, progress=False)
            parallel = lamsa.sweep(FIG3, set=sets, threads=4, progress=False)
        self.assertSameColumns(serial, parallel)

    def test_a_dataframe_with_pandas(self):
        try:
            import pandas
        except ImportError:
            self.skipTest("pandas is not installed")
        table = lamsa.sweep(SWEEP_TEXT, progress=False)
        self.assertIsInstance(table, pandas.DataFrame)
        with mock.patch.dict(sys.modules, {"pandas": None}):
            arrays = lamsa.sweep(SWEEP_TEXT, progress=False)
        self.assertSameColumns({k: table[k].to_numpy() for k in table.columns}, arrays)

    def test_a_progress_line_only_when_asked(self):
        err = io.StringIO()
        with mock.patch.object(sys, "stderr", err):
            lamsa.sweep(SWEEP_TEXT)  # stderr is no terminal: nothing
            self.assertEqual(err.getvalue(), "")
            lamsa.sweep(SWEEP_TEXT, progress=True)
        self.assertIn("6/6 points", err.getvalue())


class LoadingLimitTest(TestAssertions):
    def test_the_friction_references(self):
        """Result.loading_limit is tests/reference/friction.json's, case by
        case (motor or friction: the latch's holding force, docs/model.md
        section 9.4)."""
        sys.path.insert(0, os.path.join(ROOT, "tests", "support"))
        import friction_cases
        cases = friction_cases.load(ROOT)
        self.assertEqual({c["lamsa"]["loading_limit"] for c in cases}, {"motor", "friction"})
        for case in cases:
            r = lamsa.run(friction_cases.model_text(case), series=False,
                          plugin_path=os.environ["LAMSA_TEST_PLUGIN_DIR"])
            self.assertEqual(r.status, case["lamsa"]["status"], case["name"])
            self.assertEqual(r.loading_limit, case["lamsa"]["loading_limit"], case["name"])
            self.assertEqual(r.direct.loading_limit, "", case["name"])


class UnitsTest(TestAssertions):
    """Values with units (docs/model-format.md section 4.1) in set=, in model
    text and on sweep axes give the reference's numbers for the SI values."""

    def reference_row(self, load_mass):
        return next(row for row in reference_rows()
                    if row["load_mass"] == load_mass and row["motor"] == "fv+act")

    def assertReference(self, result, row):
        for system, r in (("lamsa", result.lamsa), ("direct", result.direct)):
            self.assertEqual(r.status, "ok")
            for name, value in reference_metrics(row, system).items():
                self.assertClose(r.metrics[name], value, f"{system} {name}")

    def test_a_set_with_a_unit(self):
        row = self.reference_row(0.001)
        self.assertReference(lamsa.run(TABLE_A1, set={"load.mass": "1 g"}, series=False), row)

    def test_model_text_with_units(self):
        text = (SYSTEM_TEXT.replace("radius: 2.0e-4", "radius: 0.2 mm")
                .replace("v_max: 5,", "v_max: 5 m/s,")
                + "load: {plugin: point_mass, mass: 10 g}\n")
        self.assertReference(lamsa.run(text, series=False), self.reference_row(0.01))

    def test_a_wrong_dimension_names_both_units(self):
        with self.assertRaises(lamsa.ModelError) as caught:
            lamsa.run(TABLE_A1, set={"load.mass": "3 mm"})
        self.assertIn("'mm'", caught.exception.message)
        self.assertIn("kg", caught.exception.message)
        text = SYSTEM_TEXT + "load: {plugin: point_mass, mass: 3 mm}\n"
        with self.assertRaises(lamsa.ModelError) as caught:
            lamsa.run(text)
        e = caught.exception
        self.assertEqual(e.line, text.count("\n"))
        self.assertEqual(e.column, text.rindex("3 mm") - text.rindex("\n", 0, text.rindex("3 mm")))

    def test_a_sweep_axis_with_units(self):
        text = SYSTEM_TEXT + """\
load: {plugin: point_mass, mass: 0.01}
sweep:
  load.mass: {logspace: [0.1 g, 100 g, 4]}
"""
        table = lamsa.sweep(text, progress=False)
        np.testing.assert_allclose(np.asarray(table["load.mass [kg]"]),
                                   np.logspace(-4, -1, 4), rtol=1e-15)
        for i, mass in enumerate((0.0001, 0.001, 0.01, 0.1)):
            row = self.reference_row(mass)
            units = lamsa.metric_units()
            for system in ("lamsa", "direct"):
                for name, value in reference_metrics(row, system).items():
                    self.assertClose(table[f"{system}.{name} [{units[name]}]"][i], value,
                                     f"{system} {name} at {mass} kg")


class PluginTest(TestAssertions):
    """point_mass_v1_0 (tests/solver/plugins): a point mass built as a
    plugin of ABI 1.0 is, in a directory of its own."""
    DIR = os.environ["LAMSA_TEST_PLUGIN_DIR"]
    TEXT = SYSTEM_TEXT + "load: {plugin: point_mass_v1_0, mass: 0.01}\n"

    def test_a_plugin_from_the_plugin_path(self):
        found = {c["name"]: c for c in lamsa.components(plugin_path=self.DIR)}
        self.assertEqual(found["point_mass_v1_0"]["abi"], "1.0")
        self.assertEqual(os.path.dirname(found["point_mass_v1_0"]["file"]),
                         os.path.realpath(self.DIR))
        r = lamsa.run(self.TEXT, plugin_path=self.DIR, series=False)
        self.assertEqual(r.provenance["components"]["load"]["plugin"], "point_mass_v1_0")
        row = next(row for row in reference_rows()
                   if row["load_mass"] == 0.01 and row["motor"] == "fv+act")
        for system, result in (("lamsa", r.lamsa), ("direct", r.direct)):
            for name, value in reference_metrics(row, system).items():
                self.assertClose(result.metrics[name], value, f"{system} {name}")

    def test_not_found_without_it(self):
        with self.assertRaises(lamsa.ModelError) as caught:
            lamsa.run(self.TEXT)
        self.assertIn("point_mass_v1_0", caught.exception.message)


class ComponentTest(unittest.TestCase):
    def test_the_list(self):
        found = {c["name"]: c for c in lamsa.components()}
        self.assertEqual(found["hill_muscle"]["kind"], "motor")
        self.assertEqual(found["rounded_latch"]["kind"], "latch")
        for c in found.values():
            self.assertTrue(os.path.isfile(c["file"]), c)
            self.assertTrue(c["version"] and c["summary"] and c["citation"], c)

    def test_a_parameter_table(self):
        d = lamsa.describe("point_mass")
        params = {p["name"]: p for p in d["parameters"]}
        mass = params["mass"]
        self.assertEqual((mass["unit"], mass["default"], mass["min"], mass["max"]),
                         ("kg", None, 0.0, math.inf))
        self.assertTrue(mass["required"] and mass["min_exclusive"])
        self.assertFalse(mass["inf_ok"] or mass["boolean"] or mass["derived"])
        self.assertEqual(params["EMA"]["default"], 1.0)
        self.assertFalse(params["EMA"]["required"])
        self.assertTrue(mass["doc"])

    def test_an_unknown_name(self):
        with self.assertRaises(KeyError):
            lamsa.describe("no_such_component")


class DocsExampleTest(TestAssertions):
    """docs/python.md's first example draws Fig. 3: its curves (through a
    stand-in for matplotlib, which the tests do not need) are
    tests/reference/fig3.csv's."""
    CURVES = {"LaMSA": "lamsa_P_max",
              "direct, force-velocity and activation": "direct_fv+act_P_max",
              "direct, activation only": "direct_act_only_P_max",
              "direct, force-velocity only": "direct_fv_only_P_max"}

    def run_example(self):
        with open(os.path.join(ROOT, "docs", "python.md")) as f:
            code = re.findall(r"```python\n(.*?)```", f.read(), re.S)[0]
        curves = {}
        pyplot = types.ModuleType("matplotlib.pyplot")
        pyplot.loglog = lambda x, y, *a, label=None: curves.setdefault(
            label, (np.asarray(x), np.asarray(y)))
        for name in ("xlabel", "ylabel", "legend", "savefig"):
            setattr(pyplot, name, lambda *a, **k: None)
        package = types.ModuleType("matplotlib")
        package.pyplot = pyplot
        here = os.getcwd()
        os.chdir(ROOT)
        try:
            with mock.patch.dict(sys.modules, {"matplotlib": package,
                                               "matplotlib.pyplot": pyplot}):
                exec(compile(code, "docs/python.md", "exec"), {})
        finally:
            os.chdir(here)
        return curves

    def test_fig3(self):
        try:
            import pandas  # noqa: F401  (the example selects rows of a DataFrame)
        except ImportError:
            self.skipTest("pandas is not installed")
        curves = self.run_example()
        self.assertEqual(set(curves), set(self.CURVES))
        with open(os.path.join(ROOT, "tests", "reference", "fig3.csv")) as f:
            rows = [{k: float(v) for k, v in row.items()} for row in csv.DictReader(f)]
        self.assertGreater(len(rows), 10)
        for label, column in self.CURVES.items():
            x, y = curves[label]
            self.assertEqual(len(x), 41, label)
            for row in rows:
                at = np.flatnonzero(np.isclose(x, row["load_mass"], rtol=1e-12))
                self.assertEqual(len(at), 1, (label, row["load_mass"]))
                self.assertClose(y[at[0]], row[column], f"{label} at {row['load_mass']} kg")


if __name__ == "__main__":
    unittest.main()
