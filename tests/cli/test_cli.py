#!/usr/bin/env python3
"""End-to-end tests of the `lamsa` command line (issue 2, items 4 and 7).

Usage: test_cli.py LAMSA_EXE SOURCE_ROOT BAD_MODEL_DIR BROKEN_PLUGIN_DIR
Expected numbers come from ../shared/reference/table-a1.csv (an
independent implementation), never from lamsa's own output.
"""
import csv
import glob
import json
import os
import shutil
import subprocess
import sys
import tempfile
import unittest

LAMSA, ROOT, BAD_DIR, BROKEN_DIR = sys.argv[1:5]
MODEL = os.path.join(ROOT, "models", "cook2022-table-a1.yaml")
SHARED = os.environ.get("LAMSA_SHARED", os.path.join(ROOT, "..", "shared"))


def run(*args, cwd=None):
    return subprocess.run([LAMSA, *args], capture_output=True, text=True, cwd=cwd,
                          timeout=120)


def reference_row(load_mass, motor):
    with open(os.path.join(SHARED, "reference", "table-a1.csv"), newline="") as f:
        for row in csv.DictReader(f):
            if float(row["load_mass"]) == load_mass and row["motor"] == motor:
                return row
    raise AssertionError("reference row missing")


def close(a, b, rel):
    return abs(a - b) <= rel * abs(b)


class BadModelCorpus(unittest.TestCase):
    """Every broken model file: exit 2, its message on stderr, nothing on stdout."""

    def test_corpus(self):
        files = sorted(glob.glob(os.path.join(BAD_DIR, "*.yaml")))
        self.assertGreaterEqual(len(files), 25)
        for path in files:
            with open(path, encoding="utf-8", errors="replace") as f:
                first = f.readline()
            self.assertTrue(first.startswith("# expect: "), path)
            expect = first[len("# expect: "):].rstrip("\n")
            with self.subTest(model=os.path.basename(path)):
                r = run("run", path, "--json")
                self.assertEqual(r.returncode, 2, r.stderr)
                self.assertIn(expect, r.stderr)
                self.assertIn(path, r.stderr)  # names the file
                self.assertEqual(r.stdout, "")
                self.assertNotIn("Traceback", r.stderr)


class Run(unittest.TestCase):
    def test_json_is_one_object_matching_reference(self):
        r = run("run", MODEL, "--json")
        self.assertEqual(r.returncode, 0, r.stderr)
        doc = json.loads(r.stdout)  # exactly one JSON document
        self.assertEqual(set(doc), {"model", "lamsa", "direct"})
        self.assertEqual(doc["model"], "Cook et al. 2022, Table A1")
        ref = reference_row(0.01, "fv+act")
        for system in ("lamsa", "direct"):
            self.assertEqual(doc[system]["status"], "ok")
            metrics = doc[system]["metrics"]
            for key, value in ref.items():
                if key.startswith(system + "_"):
                    name = key[len(system) + 1:]
                    self.assertIn(name, metrics)
                    self.assertTrue(close(metrics[name], float(value), 1e-6),
                                    f"{system}.{name}: {metrics[name]} vs {value}")

    def test_table_has_units_and_statuses(self):
        r = run("run", MODEL)
        self.assertEqual(r.returncode, 0, r.stderr)
        for token in ("LaMSA", "direct", "status", "ok", "v_to", "m/s", "P_max", "W"):
            self.assertIn(token, r.stdout)

    def test_set_override_and_latch_stuck_is_a_result(self):
        r = run("run", MODEL, "--json", "--set", "latch.mu=0.1")
        self.assertEqual(r.returncode, 0, r.stderr)
        doc = json.loads(r.stdout)
        self.assertEqual(doc["lamsa"]["status"], "latch_stuck")
        self.assertNotIn("t_to", doc["lamsa"]["metrics"])  # absent for this status
        self.assertIn("y0", doc["lamsa"]["metrics"])
        self.assertEqual(doc["direct"]["status"], "ok")

    def test_set_load_mass_matches_reference(self):
        r = run("run", MODEL, "--json", "--set", "load.mass=0.001",
                "--set", "loading_motor.r_act=.inf")
        self.assertEqual(r.returncode, 0, r.stderr)
        doc = json.loads(r.stdout)
        ref = reference_row(0.001, "fv_only")
        self.assertTrue(close(doc["direct"]["metrics"]["v_to"], float(ref["direct_v_to"]), 1e-6))
        self.assertTrue(close(doc["lamsa"]["metrics"]["t_L"], float(ref["lamsa_t_L"]), 1e-6))

    def test_bad_set(self):
        r = run("run", MODEL, "--set", "latch.radus=1")
        self.assertEqual(r.returncode, 2)
        self.assertIn("did you mean 'radius'", r.stderr)
        r = run("run", MODEL, "--set", "latch.mu=-1")
        self.assertEqual(r.returncode, 2)
        self.assertIn("mu", r.stderr)

    def test_missing_model_file(self):
        r = run("run", "/nonexistent/model.yaml")
        self.assertEqual(r.returncode, 2)
        self.assertIn("/nonexistent/model.yaml", r.stderr)
        self.assertEqual(r.stdout, "")


class OutputDirectory(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.mkdtemp()

    def tearDown(self):
        shutil.rmtree(self.tmp, ignore_errors=True)

    def test_writes_three_files(self):
        out = os.path.join(self.tmp, "out")
        r = run("run", MODEL, "-o", out, "--json")
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertEqual(sorted(os.listdir(out)),
                         ["metrics.json", "timeseries-direct.csv", "timeseries-lamsa.csv"])
        with open(os.path.join(out, "metrics.json")) as f:
            self.assertEqual(json.load(f), json.loads(r.stdout))
        with open(os.path.join(out, "timeseries-lamsa.csv"), newline="") as f:
            rows = list(csv.reader(f))
        header = rows[0]
        self.assertEqual(header[0], "t [s]")
        self.assertIn("F_sp [N]", header)
        self.assertEqual(header[-1], "phase")
        data = rows[1:]
        self.assertEqual(len(data), 2 * 200)  # default samples per phase
        times = [float(row[0]) for row in data]
        self.assertEqual(times, sorted(times))
        ref = reference_row(0.01, "fv+act")
        self.assertTrue(close(times[-1], float(ref["lamsa_t_to"]), 1e-6))
        # the last unlatching row is at t_L, where the contact force is 0
        unlatching = [row for row in data if row[-1] == "unlatching"]
        self.assertTrue(close(float(unlatching[-1][0]), float(ref["lamsa_t_L"]), 1e-6))
        self.assertLess(abs(float(unlatching[-1][header.index("load_normal [N]")])), 1e-6)

    def test_unwritable_directory_leaves_nothing(self):
        out = os.path.join(self.tmp, "file")
        with open(out, "w") as f:
            f.write("not a directory")
        r = run("run", MODEL, "-o", out)
        self.assertNotEqual(r.returncode, 0)
        self.assertIn(out, r.stderr)

    def test_bad_model_writes_nothing(self):
        out = os.path.join(self.tmp, "out")
        bad = sorted(glob.glob(os.path.join(BAD_DIR, "*.yaml")))[0]
        r = run("run", bad, "-o", out)
        self.assertEqual(r.returncode, 2)
        self.assertFalse(os.path.exists(out) and os.listdir(out))


class Plugins(unittest.TestCase):
    def test_broken_plugins_are_skipped_with_a_message(self):
        r = run("run", MODEL, "--json", "--plugin-path", BROKEN_DIR)
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertEqual(json.loads(r.stdout)["lamsa"]["status"], "ok")
        self.assertIn("wrong_major.so", r.stderr)
        self.assertIn("ABI major", r.stderr)

    def test_list(self):
        r = run("list")
        self.assertEqual(r.returncode, 0, r.stderr)
        for name in ("hill_muscle", "linear_motor", "exponential_spring", "rounded_latch",
                     "point_mass"):
            self.assertIn(name, r.stdout)


class Describe(unittest.TestCase):
    def test_describe_component(self):
        r = run("describe", "rounded_latch")
        self.assertEqual(r.returncode, 0, r.stderr)
        for token in ("rounded_latch", "latch", "radius", "m", "required", "mu",
                      "max_latching_dist", "inf]", "citation:"):
            self.assertIn(token, r.stdout)

    def test_describe_unknown(self):
        r = run("describe", "no_such_component")
        self.assertEqual(r.returncode, 2)
        self.assertIn("no_such_component", r.stderr)


class Usage(unittest.TestCase):
    def test_help_and_version(self):
        r = run("--help")
        self.assertEqual(r.returncode, 0)
        self.assertIn("usage: lamsa run", r.stdout)
        r = run("--version")
        self.assertEqual(r.returncode, 0)
        self.assertRegex(r.stdout, r"^lamsa \d+\.\d+\.\d+ \(plugin ABI 1\.\d+\)")

    def test_unknown_command_and_option(self):
        self.assertEqual(run("frobnicate").returncode, 2)
        self.assertEqual(run("run", MODEL, "--frobnicate").returncode, 2)
        self.assertEqual(run().returncode, 2)


if __name__ == "__main__":
    unittest.main(argv=[sys.argv[0], "-v"])
