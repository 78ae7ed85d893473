#!/usr/bin/env python3
"""End-to-end tests of `lamsa sensitivity`.

Usage: test_sensitivity_cli.py LAMSA_EXE SOURCE_ROOT
Expected elasticities are closed forms (direct actuation by a constant
force: v_to = sqrt(2 F L / m)), never lamsa's own output.
"""
import json
import os
import subprocess
import sys
import unittest

LAMSA, ROOT = sys.argv[1:3]
CONSTANT_FORCE = os.path.join(ROOT, "tests", "solver", "models", "constant-force.yaml")
RELEASE = os.path.join(ROOT, "tests", "sensitivity", "models", "linear-release.yaml")
METRICS = {"y0", "t_L", "y_unlatch", "t_to", "v_to", "v_max", "a_max", "KE_max", "P_max",
           "F_um_min", "W_um", "E_spring", "W_friction"}


def run(*args):
    return subprocess.run([LAMSA, "sensitivity", *args], capture_output=True, text=True,
                          timeout=120)


class Json(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.r = run(RELEASE, "--json")
        cls.doc = json.loads(cls.r.stdout) if cls.r.returncode == 0 else None

    def test_exit_and_one_object(self):
        self.assertEqual(self.r.returncode, 0, self.r.stderr)
        # exactly one JSON value on stdout: json.loads rejects trailing data
        self.assertIsInstance(self.doc, dict)
        self.assertEqual(self.r.stdout.count("\n{"), 0)

    def test_documented_keys(self):
        d = self.doc
        self.assertEqual(set(d), {"model", "step", "rtol", "integrator", "base", "parameters",
                                  "elasticities", "skipped"})
        self.assertEqual(d["integrator"], "dopri5")  # solver.method's default
        self.assertEqual(d["model"], "linear spring, instantaneous release")
        self.assertAlmostEqual(d["step"], 1e-3, delta=1e-12)  # cbrt(10 rtol), rtol 1e-10
        self.assertEqual(set(d["base"]), {"lamsa", "direct"})
        self.assertEqual(set(d["elasticities"]), {"lamsa", "direct"})
        for system in ("lamsa", "direct"):
            base = d["base"][system]
            self.assertEqual(base["status"], "ok")
            self.assertTrue(set(base["metrics"]) <= METRICS)
            self.assertEqual(set(d["elasticities"][system]), set(base["metrics"]))
        self.assertEqual(set(d["base"]["direct"]["metrics"]),
                         {"t_to", "v_to", "v_max", "a_max", "KE_max", "P_max"})
        names = [p["parameter"] for p in d["parameters"]]
        for p in d["parameters"]:
            self.assertEqual(set(p) - {"note"}, {"parameter", "value", "method"})
        for k in d["skipped"]:
            self.assertEqual(set(k), {"parameter", "reason"})
            self.assertNotIn(k["parameter"], names)

    def test_ranked_entries(self):
        names = {p["parameter"] for p in self.doc["parameters"]}
        for system, metrics in self.doc["elasticities"].items():
            for metric, entries in metrics.items():
                with self.subTest(system=system, metric=metric):
                    self.assertEqual({e["parameter"] for e in entries}, names)
                    values = [e["elasticity"] for e in entries]
                    known = [abs(v) for v in values if v is not None]
                    self.assertEqual(known, sorted(known, reverse=True))
                    # unavailable ones come last, each with a reason
                    self.assertEqual(values[:len(known)], [v for v in values if v is not None])
                    for e in entries:
                        if e["elasticity"] is None:
                            self.assertIn("reason", e)
                        else:
                            self.assertIn(e["method"], {"central", "forward", "backward",
                                                        "forward_first_order",
                                                        "backward_first_order"})

    def test_closed_forms(self):
        direct = self.doc["elasticities"]["direct"]["v_to"]
        got = {e["parameter"]: e["elasticity"] for e in direct}
        # v_to = sqrt(2 F L / m), h = 1e-3: truncation ~0.6 h^2
        self.assertAlmostEqual(got["loading_motor.F_max"], 0.5, delta=1e-5)
        self.assertAlmostEqual(got["loading_motor.range"], 0.5, delta=1e-5)
        self.assertAlmostEqual(got["load.mass"], -0.5, delta=1e-5)
        self.assertAlmostEqual(got["loading_motor.voltage_fraction"], 0.5, delta=1e-5)
        self.assertEqual(got["spring.k"], 0.0)
        lamsa = {e["parameter"]: e for e in self.doc["elasticities"]["lamsa"]["t_L"]}
        self.assertIsNone(lamsa["spring.k"]["elasticity"])  # t_L = 0
        self.assertIn("undefined", lamsa["spring.k"]["reason"])

    def test_one_sided_note(self):
        p = {p["parameter"]: p for p in self.doc["parameters"]}
        vf = p["loading_motor.voltage_fraction"]
        self.assertEqual(vf["method"], "backward")
        self.assertIn("outside its range (0, 1]", vf["note"])
        self.assertEqual(p["spring.k"]["method"], "central")
        self.assertNotIn("note", p["spring.k"])

    def test_skipped_at_zero_and_infinity(self):
        skipped = {k["parameter"]: k["reason"] for k in self.doc["skipped"]}
        self.assertIn("at inf", skipped["loading_motor.v_max"])
        self.assertIn("at inf", skipped["latch.max_latching_dist"])
        self.assertIn("at 0", skipped["latch.mu"])
        self.assertIn("at 0", skipped["load.lever_mass"])
        self.assertIn("boolean", skipped["loading_motor.braking"])


class Table(unittest.TestCase):
    def test_blocks(self):
        r = run(CONSTANT_FORCE, "--param", "loading_motor.F_max,load.mass",
                "--param", "latch.mu")
        self.assertEqual(r.returncode, 0, r.stderr)
        out = r.stdout
        self.assertIn("model: constant-force direct actuation", out)
        self.assertIn("LaMSA: status ok", out)
        self.assertIn("direct actuation: status ok", out)
        self.assertIn("  v_to = ", out)
        self.assertIn("skipped:\n  latch.mu: at 0", out)
        # in the direct block of v_to, F_max (+0.5) and load.mass (-0.5)
        block = out[out.index("direct actuation: status"):]
        block = block[block.index("  v_to = "):]
        lines = block.splitlines()[1:3]
        self.assertEqual(sorted(line.split()[1] for line in lines),
                         ["load.mass", "loading_motor.F_max"])
        for line in lines:
            self.assertAlmostEqual(abs(float(line.split()[0])), 0.5, delta=1e-5)
        self.assertEqual(r.stderr, "")


class BadInput(unittest.TestCase):
    def test_unknown_param(self):
        r = run(CONSTANT_FORCE, "--param", "spring.k1")
        self.assertEqual(r.returncode, 2)
        self.assertIn("did you mean 'spring.k0'?", r.stderr)
        self.assertEqual(r.stdout, "")

    def test_unknown_role(self):
        r = run(CONSTANT_FORCE, "--param", "sprin.k0", "--json")
        self.assertEqual(r.returncode, 2)
        self.assertIn("did you mean 'spring.k0'?", r.stderr)
        self.assertEqual(r.stdout, "")

    def test_bad_model(self):
        r = run(os.path.join(ROOT, "no-such-model.yaml"))
        self.assertEqual(r.returncode, 2)
        self.assertIn("no-such-model.yaml", r.stderr)
        self.assertEqual(r.stdout, "")

    def test_bad_set(self):
        r = run(CONSTANT_FORCE, "--set", "load.mass=-1")
        self.assertEqual(r.returncode, 2)
        self.assertEqual(r.stdout, "")

    def test_bad_step(self):
        for step in ("0", "-1e-3", "0.5", "abc", "nan"):
            with self.subTest(step=step):
                r = run(CONSTANT_FORCE, "--step", step)
                self.assertEqual(r.returncode, 2)
                self.assertIn("--step", r.stderr)
                self.assertEqual(r.stdout, "")

    def test_no_model(self):
        r = run()
        self.assertEqual(r.returncode, 2)

    def test_unknown_option(self):
        r = run(CONSTANT_FORCE, "--no-such-option")
        self.assertEqual(r.returncode, 2)


class Options(unittest.TestCase):
    def test_help(self):
        r = run("--help")
        self.assertEqual(r.returncode, 0)
        self.assertIn("usage: lamsa sensitivity MODEL.yaml", r.stdout)
        self.assertIn("--step H", r.stdout)

    def test_small_step_warns(self):
        r = run(CONSTANT_FORCE, "--step", "1e-8", "--param", "load.mass", "--json")
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertIn("is small for solver.rtol", r.stderr)
        self.assertEqual(json.loads(r.stdout)["step"], 1e-8)

    def test_set_and_step(self):
        r = run(CONSTANT_FORCE, "--set", "solver.rtol=1e-8", "--step", "2e-3",
                "--param", "loading_motor.range", "--json")
        self.assertEqual(r.returncode, 0, r.stderr)
        d = json.loads(r.stdout)
        self.assertEqual(d["rtol"], 1e-8)
        self.assertEqual(d["step"], 2e-3)
        self.assertEqual([p["parameter"] for p in d["parameters"]], ["loading_motor.range"])
        got = d["elasticities"]["direct"]["KE_max"][0]["elasticity"]  # KE = F L
        self.assertAlmostEqual(got, 1.0, delta=1e-5)


if __name__ == "__main__":
    unittest.main(argv=[sys.argv[0]], verbosity=2)
