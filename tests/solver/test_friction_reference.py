#!/usr/bin/env python3
"""lamsa against tests/reference/friction.json: the friction laws of
docs/model.md §9 computed by an independent implementation (see
tests/reference/README.md).  Every case is written as a model file with
the case's components and parameters and solver rtol 1e-10, run with
`lamsa run --json`, and compared: statuses and loading_limit exactly,
every metric of both systems to 1e-6 relative.

Usage: test_friction_reference.py LAMSA_EXE SOURCE_ROOT
(LAMSA_PLUGIN_PATH must reach soft_friction_latch.)
"""
import json
import math
import os
import subprocess
import sys
import tempfile
import unittest

LAMSA, ROOT = (os.path.abspath(a) for a in sys.argv[1:3])
REFERENCE = os.path.join(ROOT, "tests", "reference", "friction.json")
RELATIVE = 1e-6
SOLVER = "solver: {rtol: 1.0e-10, atol: 1.0e-14}\n"


def yaml_value(v):
    return ".inf" if v == math.inf else repr(v)


def model_text(case):
    lines = [f"name: {case['name']}"]
    for role, component in case["model"].items():
        fields = [f"plugin: {component['plugin']}"] + [
            f"{k}: {yaml_value(v)}" for k, v in component.items() if k != "plugin"]
        lines.append(f"{role}: {{{', '.join(fields)}}}")
    return "\n".join(lines) + "\n" + SOLVER


def close(got, expected):
    if expected == 0:
        return abs(got) <= 1e-12
    return abs(got - expected) <= RELATIVE * abs(expected)


class FrictionReference(unittest.TestCase):
    def run_case(self, case, directory):
        path = os.path.join(directory, case["name"] + ".yaml")
        with open(path, "w") as f:
            f.write(model_text(case))
        out = subprocess.run([LAMSA, "run", path, "--json"], capture_output=True, text=True,
                             timeout=120)
        self.assertEqual(out.returncode, 0, out.stderr)
        return json.loads(out.stdout)

    def test_every_case(self):
        with open(REFERENCE) as f:
            cases = json.load(f)
        self.assertGreater(len(cases), 0)
        with tempfile.TemporaryDirectory() as directory:
            for case in cases:
                with self.subTest(case=case["name"]):
                    got = self.run_case(case, directory)
                    for system in ("lamsa", "direct"):
                        want, have = case[system], got[system]
                        self.assertEqual(have["status"], want["status"], have.get("message"))
                        if "loading_limit" in want:
                            self.assertEqual(have.get("loading_limit"), want["loading_limit"])
                        for name, value in want["metrics"].items():
                            self.assertIn(name, have["metrics"])
                            self.assertTrue(close(have["metrics"][name], value),
                                            f"{system}.{name}: {have['metrics'][name]!r}, "
                                            f"reference {value!r}")


if __name__ == "__main__":
    unittest.main(argv=sys.argv[:1], verbosity=2)
