#!/usr/bin/env python3
"""Tests of --isolate: a plugin that segfaults, aborts, calls exit() or
never returns costs one simulation (status plugin_failed, a message), not
the sweep or the run; the other points are exactly those of a sweep
without --isolate.  The plugins are tests/plugins/broken/failing/.

Usage: test_isolate.py LAMSA_EXE SOURCE_ROOT FAILING_PLUGIN_DIR
"""
import csv
import io
import json
import os
import signal
import subprocess
import sys
import tempfile
import time
import unittest

LAMSA, ROOT, FAILING = sys.argv[1:4]

with open(os.path.join(ROOT, "tests", "plugins", "broken", "failing", "model.yaml")) as f:
    MODEL = f.read()
SWEEP = "sweep:\n  load.mass: [0.001, 0.003, 0.01]\n  spring.crash: CRASH\n"
# What each failure looks like in the message.
FAILURES = {"segfault_spring": "signal %d" % signal.SIGSEGV,
            "abort_spring": "signal %d" % signal.SIGABRT,
            "exit_spring": "exited with status 3"}


def lamsa(*args, timeout=120):
    return subprocess.run([LAMSA, *args, "--plugin-path", FAILING], capture_output=True,
                          text=True, timeout=timeout)


def read(path):
    with open(path) as f:
        return f.read()


def rows(text):
    return list(csv.DictReader(io.StringIO(text)))


class Isolate(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.mkdtemp()

    def model(self, spring, crash=None, name="model.yaml"):
        path = os.path.join(self.tmp, name)
        text = MODEL.replace("SPRING", spring)
        if crash is not None:
            text += SWEEP.replace("CRASH", crash)
        with open(path, "w") as f:
            f.write(text)
        return path

    def good_rows(self, spring):
        """The sweep over the good points only, without --isolate."""
        r = lamsa("sweep", self.model(spring, "[0]", "good.yaml"), "--quiet")
        self.assertEqual(r.returncode, 0, r.stderr)
        return rows(r.stdout)

    def test_sweep_failures_are_rows(self):
        for spring, signature in FAILURES.items():
            with self.subTest(spring=spring):
                r = lamsa("sweep", self.model(spring, "[0, 1]"), "--isolate", "--quiet",
                          "--threads", "2")
                self.assertEqual(r.returncode, 0, r.stderr)
                data = rows(r.stdout)
                self.assertEqual([int(d["point"]) for d in data], list(range(6)))
                good = [d for d in data if d["spring.crash [-]"] == "0"]
                bad = [d for d in data if d["spring.crash [-]"] == "1"]
                self.assertEqual(len(bad), 3)
                for d in bad:  # the spring fails in the LaMSA run; direct has no spring
                    self.assertEqual(d["lamsa.status"], "plugin_failed")
                    self.assertEqual(d["lamsa.t_to [s]"], "")
                    self.assertEqual(d["direct.status"], "ok")
                    self.assertIn("point %s, LaMSA: plugin_failed" % d["point"], r.stderr)
                self.assertEqual(r.stderr.count(signature), 3, r.stderr)
                # the good points: every cell as without --isolate
                expected = self.good_rows(spring)
                self.assertEqual(len(good), len(expected))
                for got, want in zip(good, expected):
                    del got["point"], want["point"]
                    self.assertEqual(got, want)

    def test_direct_results_survive_a_lamsa_crash(self):
        r = lamsa("sweep", self.model("segfault_spring", "[0, 1]"), "--isolate", "--quiet")
        self.assertEqual(r.returncode, 0, r.stderr)
        data = rows(r.stdout)
        self.assertEqual(len(data), 6)
        for good, bad in zip(data[0::2], data[1::2]):  # same load mass, crash 0 then 1
            for key in good:
                if key.startswith("direct."):
                    self.assertEqual(good[key], bad[key], key)

    def test_timeout(self):
        start = time.monotonic()
        r = lamsa("sweep", self.model("hang_spring", "[0, 1]"), "--isolate", "--quiet",
                  "--point-timeout", "1", "--threads", "2", timeout=60)
        took = time.monotonic() - start
        self.assertEqual(r.returncode, 0, r.stderr)
        data = rows(r.stdout)
        self.assertEqual([d["lamsa.status"] for d in data], ["ok", "plugin_failed"] * 3)
        self.assertEqual(r.stderr.count("no result within the time limit of 1 s"), 3)
        # three hung points on two workers: two rounds of the 1 s limit, not forever
        self.assertGreaterEqual(took, 2.0)
        self.assertLess(took, 20.0)

    def test_run_isolate(self):
        model = self.model("segfault_spring")
        plain = lamsa("run", model, "--json")
        self.assertEqual(plain.returncode, 0, plain.stderr)
        r = lamsa("run", model, "--json", "--isolate")
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertEqual(json.loads(r.stdout), json.loads(plain.stdout))
        out = os.path.join(self.tmp, "out")
        r = lamsa("run", model, "--json", "--isolate", "--set", "spring.crash=1", "-o", out)
        self.assertEqual(r.returncode, 0, r.stderr)
        doc = json.loads(r.stdout)
        self.assertEqual(doc["lamsa"]["status"], "plugin_failed")
        self.assertIn("signal %d" % signal.SIGSEGV, doc["lamsa"]["message"])
        self.assertEqual(doc["lamsa"]["metrics"], {})
        self.assertEqual(doc["direct"], json.loads(plain.stdout)["direct"])
        with open(os.path.join(out, "timeseries-lamsa.csv")) as f:
            self.assertEqual(len(f.readlines()), 1)  # the header: the crash left no rows
        with open(os.path.join(out, "timeseries-direct.csv")) as f:
            self.assertGreater(len(f.readlines()), 10)
        with open(os.path.join(out, "metrics.json")) as f:
            self.assertEqual(json.load(f)["lamsa"]["status"], "plugin_failed")
        self.assertEqual(sorted(os.listdir(out)), ["metrics.json", "timeseries-direct.csv",
                                                   "timeseries-lamsa.csv"])

    def test_run_isolate_timeout_and_exit(self):
        model = self.model("hang_spring")
        start = time.monotonic()
        r = lamsa("run", model, "--isolate", "--point-timeout", "0.5", "--set", "spring.crash=1",
                  timeout=60)
        self.assertLess(time.monotonic() - start, 10)
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertIn("plugin_failed", r.stdout)
        self.assertIn("no result within the time limit of 0.5 s", r.stdout)
        r = lamsa("run", self.model("exit_spring"), "--isolate", "--set", "spring.crash=1",
                  "--require-ok")
        self.assertEqual(r.returncode, 3, r.stderr)  # a result, not ok
        self.assertIn("exited with status 3", r.stdout)

    def test_run_isolate_bad_input(self):
        """A component refusing its values: the same message and exit 2 as in-process."""
        model = os.path.join(ROOT, "models", "example-standard_linear_solid.yaml")
        plain = lamsa("run", model, "--set", "spring.k_inf=1e9")
        r = lamsa("run", model, "--set", "spring.k_inf=1e9", "--isolate")
        self.assertEqual(plain.returncode, 2)
        self.assertEqual(r.returncode, 2)
        self.assertIn("must be below", r.stderr)
        self.assertEqual(r.stderr, plain.stderr)
        self.assertEqual(r.stdout, "")

    def test_run_isolate_warning(self):
        """A component's warning from both workers: printed once, as a warning (its text
        reads like an error), exactly as in-process, and the run succeeds."""
        model = self.model("warn_spring")
        plain = lamsa("run", model)
        r = lamsa("run", model, "--isolate")
        self.assertEqual(plain.returncode, 0, plain.stderr)
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertEqual(r.stderr, plain.stderr)
        self.assertEqual(r.stderr.count("warning: spring (warn_spring): error: not really, k = 2000"),
                         1, r.stderr)
        self.assertEqual(json.loads(lamsa("run", model, "--json", "--isolate").stdout),
                         json.loads(lamsa("run", model, "--json").stdout))

    def test_without_isolate_a_crash_is_a_crash(self):
        """What --isolate is for (docs/cli.md): in-process, the crash takes lamsa down."""
        r = lamsa("run", self.model("segfault_spring"), "--set", "spring.crash=1")
        self.assertEqual(r.returncode, -signal.SIGSEGV)
        r = lamsa("run", self.model("exit_spring"), "--set", "spring.crash=1")
        self.assertEqual(r.returncode, 3)
        self.assertEqual(r.stdout, "")

    def test_resume(self):
        model = self.model("abort_spring", "[0, 1]")
        full, part = os.path.join(self.tmp, "full.csv"), os.path.join(self.tmp, "part.csv")
        r = lamsa("sweep", model, "--isolate", "-o", full)
        self.assertEqual(r.returncode, 0, r.stderr)
        text = read(full)
        lines = text.splitlines(keepends=True)
        with open(part, "w") as f:  # as a kill after point 2 would leave it
            f.write("".join(lines[:4]))
        os.rename(full + ".provenance.json", part + ".provenance.json")
        r = lamsa("sweep", model, "--isolate", "-o", part, "--resume")
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertEqual(read(part), text)
        self.assertNotIn("point 1,", r.stderr)  # only the points it ran
        self.assertIn("point 3, LaMSA: plugin_failed", r.stderr)

    def test_bad_options(self):
        model = self.model("segfault_spring", "[0, 1]")
        for args in (["--point-timeout", "1"], ["--isolate", "--point-timeout", "0"],
                     ["--isolate", "--point-timeout", "soon"]):
            with self.subTest(args=args):
                r = lamsa("sweep", model, *args)
                self.assertEqual(r.returncode, 2)
                self.assertIn("--point-timeout", r.stderr)
                self.assertEqual(r.stdout, "")
                r = lamsa("run", model, *args)
                self.assertEqual(r.returncode, 2)
                self.assertIn("--point-timeout", r.stderr)


if __name__ == "__main__":
    unittest.main(argv=sys.argv[:1], verbosity=2)
