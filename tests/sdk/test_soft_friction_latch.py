#!/usr/bin/env python3
"""A latch with a friction law out of tree: install lamsa into a temporary
prefix, build examples/soft-friction-latch against the installation with
meson and with its Makefile (pkg-config only), load it through
LAMSA_PLUGIN_PATH and run the installed models that use it; and install
lamsa with -Dexamples=true, which carries the latch beside the built-ins.

Usage: test_soft_friction_latch.py SOURCE_ROOT
(LAMSA_SDK_KEEP=1 keeps the temporary directory and prints its name.)

Expected numbers are independent: tests/reference/friction.json (a
separate implementation of docs/model.md §9) and the closed forms and
numbers of docs/model.md §9.4 and §9.6, never lamsa's own output.
"""
import csv
import json
import math
import os
import shutil
import subprocess
import sys
import tempfile
import unittest

sys.dont_write_bytecode = True  # no __pycache__ in the source tree
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import sdk_prefix  # noqa: E402  (beside this file)

ROOT = os.path.abspath(sys.argv[1]) if len(sys.argv) > 1 else os.environ.get(
    "LAMSA_SOURCE_ROOT", os.path.join(os.path.dirname(__file__), "..", ".."))
EXAMPLE = os.path.join(ROOT, "examples", "soft-friction-latch")
REFERENCE = os.path.join(ROOT, "tests", "reference", "friction.json")
TIMEOUT = 120
W = {}  # what setUpModule built


def run(cmd, env, check=True):
    r = subprocess.run([str(c) for c in cmd], env=env, capture_output=True, text=True,
                       timeout=TIMEOUT)
    if check and r.returncode != 0:
        raise AssertionError(f"{' '.join(map(str, cmd))} exited {r.returncode}"
                             f"\n--- stdout\n{r.stdout}\n--- stderr\n{r.stderr}")
    return r


def copy_example(dst):
    """A copy nobody else can write (the loader refuses such, ABI §17)."""
    shutil.copytree(EXAMPLE, dst)
    for d, _, files in os.walk(dst):
        for p in [d] + [os.path.join(d, f) for f in files]:
            os.chmod(p, os.stat(p).st_mode & ~0o022)
    return dst


def setUpModule():
    os.umask(0o022)
    W["tmp"] = tempfile.mkdtemp(prefix="lamsa-soft-")
    W["inst"] = inst = sdk_prefix.install_lamsa(ROOT, os.path.join(W["tmp"], "plain"))
    meson = sdk_prefix.meson_command()
    src = copy_example(os.path.join(W["tmp"], "src-meson"))
    W["meson_build"] = os.path.join(W["tmp"], "build-meson")
    run([*meson, "setup", W["meson_build"], src, "-Dwarning_level=3", "-Dwerror=true"],
        inst.env)
    run([*meson, "compile", "-C", W["meson_build"]], inst.env)
    W["make_src"] = copy_example(os.path.join(W["tmp"], "src-make"))
    run(["make", "-C", W["make_src"], "CFLAGS=-std=c17 -O2 -Wall -Wextra -Wpedantic -Werror"],
        inst.env)


def tearDownModule():
    if os.environ.get("LAMSA_SDK_KEEP"):
        print("kept", W.get("tmp"), file=sys.stderr)
    elif "tmp" in W:
        shutil.rmtree(W["tmp"], ignore_errors=True)


def run_json(inst, model, *args, plugins=None):
    env = inst.env if plugins is None else inst.env_with_plugins(plugins)
    return json.loads(run([inst.lamsa, "run", model, "--json", *args], env).stdout)


def reference_case(name):
    with open(REFERENCE) as f:
        return next(c for c in json.load(f) if c["name"] == name)


def rel(a, b):
    return abs(a - b) / abs(b)


class OutOfTree(unittest.TestCase):
    def test_loads_with_abi_1_2(self):
        inst = W["inst"]
        for where in (W["meson_build"], W["make_src"]):
            doc = json.loads(run([inst.lamsa, "plugins", "--json"],
                                 inst.env_with_plugins(where)).stdout)
            self.assertEqual(doc["rejected"], [])
            latch = [c for c in doc["components"] if c["name"] == "soft_friction_latch"]
            self.assertEqual(len(latch), 1)
            self.assertEqual(latch[0]["abi"], "1.2")
            self.assertTrue(latch[0]["file"].startswith(where))

    def test_table_a1_soft_latch_matches_reference(self):
        """The installed model is the reference case a1-soft-n035-mu005-flat."""
        inst = W["inst"]
        model = os.path.join(inst.models_dir, "cook2022-table-a1-soft-latch.yaml")
        want = reference_case("a1-soft-n035-mu005-flat")["lamsa"]
        meson = run_json(inst, model, plugins=W["meson_build"])["lamsa"]
        make = run_json(inst, model, plugins=W["make_src"])["lamsa"]
        self.assertEqual(meson["status"], want["status"])
        self.assertEqual(meson["loading_limit"], want["loading_limit"])
        for name, value in want["metrics"].items():
            self.assertLess(rel(meson["metrics"][name], value), 1e-6, name)
        self.assertEqual(make["metrics"], meson["metrics"])  # same source, same numbers

    def test_finger_snap_sweep(self):
        """docs/model.md §9.6: loading_failed without friction, the corner
        maximum between 0.075 and 0.08 (μ* = 0.0772), v_to 0.7515 m/s at μ = 1."""
        inst = W["inst"]
        model = os.path.join(inst.models_dir, "acharya2021-finger-snap.yaml")
        out = os.path.join(W["tmp"], "snap.csv")
        run([inst.lamsa, "sweep", model, "-o", out], inst.env_with_plugins(W["meson_build"]))
        with open(out, newline="") as f:
            rows = list(csv.DictReader(f))
        mu = [float(r["latch.mu_s [-]"]) for r in rows]
        self.assertEqual(rows[0]["lamsa.status"], "loading_failed")
        self.assertEqual(mu[0], 0.0)
        ok = [(float(r["lamsa.v_to [m/s]"]), m) for r, m in zip(rows, mu)
              if r["lamsa.status"] == "ok"]
        self.assertEqual(len(ok), len(rows) - 1)
        best = max(ok)
        self.assertTrue(0.075 <= best[1] <= 0.08, best)
        self.assertTrue(1.0585 < best[0] < 1.05928, best)  # below the exact corner
        self.assertAlmostEqual(ok[-1][0], 0.7515, delta=5e-5)
        self.assertEqual(ok[-1][1], 1.0)


class InstalledWithExamples(unittest.TestCase):
    def test_examples_install_option(self):
        """-Dexamples=true: the latch is found without LAMSA_PLUGIN_PATH, and
        the finger snap at μ* gives v_to = 1.059280 m/s (model.md §9.6)."""
        inst = sdk_prefix.install_lamsa(ROOT, os.path.join(W["tmp"], "examples"),
                                        options=sdk_prefix.DEFAULT_OPTIONS +
                                        ("-Dexamples=true",))
        self.assertTrue(os.path.isfile(os.path.join(inst.plugindir,
                                                    "soft_friction_latch.so")))
        model = os.path.join(W["tmp"], "snap-at-corner.yaml")
        with open(os.path.join(inst.models_dir, "acharya2021-finger-snap.yaml")) as f:
            text = f.read().split("\nsweep:")[0]
        mu_star = math.tan(math.radians(1)) * (70 * math.cos(math.radians(1))) ** 0.35
        with open(model, "w") as f:
            f.write(text + "\n")
        got = run_json(inst, model, "--set", f"latch.mu_s={mu_star!r}")["lamsa"]
        self.assertEqual(got["status"], "ok")
        self.assertAlmostEqual(got["metrics"]["v_to"], 1.059280, delta=5e-7)


if __name__ == "__main__":
    unittest.main(argv=sys.argv[:1], verbosity=2)
