#!/usr/bin/env python3
"""The MEX functions as `meson install` installs them: lamsa installed into
a temporary prefix (tests/sdk/sdk_prefix.py), then, in an environment with
no LAMSA_*, PKG_CONFIG_* or LD_LIBRARY_PATH of the build tree, octave-cli
adds `pkg-config --variable=octavedir lamsa-model` to its path and runs the
installed default model with lamsa_run and a sweep with lamsa_sweep: the
metrics are bit for bit those of the installed `lamsa run --json`, and the
MEX files load the installed libraries (their rpath), not the build's.  The
installed `lamsa` finds its modules (core/host/module.h) in
<libdir>/lamsa/modules: a sweep to a .mat file Octave loads, and (where
MPI was built in) under mpirun.

Usage: test_installed.py SOURCE_ROOT OCTAVE_CLI
"""
import json
import os
import shutil
import subprocess
import sys
import tempfile
import unittest

sys.dont_write_bytecode = True  # no __pycache__ in the source tree
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "sdk"))
import sdk_prefix  # noqa: E402

ROOT = os.path.abspath(sys.argv[1])
OCTAVE = sys.argv[2]
INST = None
WORK = None


def run(cmd, env):
    r = subprocess.run(cmd, env=env, capture_output=True, text=True, timeout=300)
    if r.returncode != 0:
        raise AssertionError("%s exited %d\n%s\n%s" % (" ".join(cmd), r.returncode,
                                                      r.stdout, r.stderr))
    return r.stdout


def setUpModule():
    global INST, WORK
    WORK = tempfile.mkdtemp(prefix="lamsa-octave-install-")  # mode 0700
    INST = sdk_prefix.install_lamsa(ROOT, WORK)
    INST.env.pop("LD_LIBRARY_PATH", None)
    INST.env["PKG_CONFIG_PATH"] = INST.pkgconfig_dir


def tearDownModule():
    shutil.rmtree(WORK, ignore_errors=True)


def octave(script):
    """stdout of octave-cli running `script` after addpath(octavedir)."""
    octavedir = run(["pkg-config", "--variable=octavedir", "lamsa-model"], INST.env).strip()
    return run([OCTAVE, "--no-gui", "--norc", "--no-history", "--eval",
                "addpath('%s'); %s" % (octavedir, script)], INST.env)


class Installed(unittest.TestCase):
    def test_octavedir_holds_both_functions(self):
        octavedir = run(["pkg-config", "--variable=octavedir", "lamsa-model"], INST.env).strip()
        self.assertTrue(octavedir.startswith(INST.prefix + os.sep), octavedir)
        self.assertEqual(sorted(os.listdir(octavedir)), ["lamsa_run.mex", "lamsa_sweep.mex"])
        for name in os.listdir(octavedir):
            libs = run(["ldd", os.path.join(octavedir, name)], INST.env)
            line = next(l for l in libs.splitlines() if "liblamsa-model.so" in l)
            self.assertIn(INST.libdir, line, "%s loads %s" % (name, line))

    def test_lamsa_run_matches_the_installed_command(self):
        model = os.path.join(INST.models_dir, "cook2022-table-a1.yaml")
        text = octave("r = lamsa_run('%s'); f = fieldnames(r.metrics); "
                      "for k = 1:numel(f), printf('%%s %%.17g\\n', f{k}, r.metrics.(f{k})); end; "
                      "printf('status %%s\\n', r.status);" % model)
        got = dict(line.split(" ", 1) for line in text.splitlines())
        self.assertEqual(got.pop("status"), "ok")
        cli = json.loads(run([INST.lamsa, "run", model, "--json"], INST.env))
        want = cli["lamsa"]["metrics"]
        self.assertEqual(sorted(got), sorted(want))
        for name, value in want.items():
            self.assertEqual(float(got[name]), value, name)

    def test_lamsa_sweep_runs_the_installed_fig3(self):
        model = os.path.join(INST.models_dir, "cook2022-fig3.yaml")
        text = octave("s = lamsa_sweep('%s'); printf('%%d %%d\\n', numel(s.point), "
                      "sum(strcmp(s.lamsa_status, 'ok')));" % model)
        self.assertEqual(text.split(), ["164", "164"])

    def test_installed_lamsa_writes_a_mat_file(self):
        self.assertIn("lamsa-mat.so", os.listdir(os.path.join(INST.libdir, "lamsa", "modules")))
        mat = os.path.join(WORK, "fig3.mat")
        run([INST.lamsa, "sweep", os.path.join(INST.models_dir, "cook2022-fig3.yaml"),
             "-o", mat, "--quiet"], INST.env)
        text = octave("d = load('%s'); printf('%%d\\n', numel(d.sweep.point));" % mat)
        self.assertEqual(text.split(), ["164"])

    def test_installed_lamsa_runs_under_mpirun(self):
        mpirun = shutil.which("mpirun")
        modules = os.path.join(INST.libdir, "lamsa", "modules")
        if not mpirun or "lamsa-mpi.so" not in os.listdir(modules):
            self.skipTest("no MPI in this build")
        model = os.path.join(INST.models_dir, "cook2022-fig3.yaml")
        one, two = os.path.join(WORK, "one.csv"), os.path.join(WORK, "two.csv")
        run([INST.lamsa, "sweep", model, "-o", one, "--quiet"], INST.env)
        env = dict(INST.env, OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1")
        run([mpirun, "--oversubscribe", "-n", "2", INST.lamsa, "sweep", model, "-o", two,
             "--quiet"], env)
        with open(one, "rb") as a, open(two, "rb") as b:
            self.assertEqual(a.read(), b.read())


if __name__ == "__main__":
    unittest.main(argv=sys.argv[:1], verbosity=2)
