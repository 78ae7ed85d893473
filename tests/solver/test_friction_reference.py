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
import os
import subprocess
import sys
import tempfile
import unittest

LAMSA, ROOT = (os.path.abspath(a) for a in sys.argv[1:3])
RELATIVE = 1e-6
sys.dont_write_bytecode = True  # no __pycache__ in the source tree
sys.path.insert(0, os.path.join(ROOT, "tests", "support"))
import friction_cases  # noqa: E402


def close(got, expected):
    if expected == 0:
        return abs(got) <= 1e-12
    return abs(got - expected) <= RELATIVE * abs(expected)


class FrictionReference(unittest.TestCase):
    def run_case(self, case, directory):
        path = os.path.join(directory, case["name"] + ".yaml")
        with open(path, "w") as f:
            f.write(friction_cases.model_text(case))
        out = subprocess.run([LAMSA, "run", path, "--json"], capture_output=True, text=True,
                             timeout=120)
        self.assertEqual(out.returncode, 0, out.stderr)
        return json.loads(out.stdout)

    def test_every_case(self):
        cases = friction_cases.load(ROOT)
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
