#!/usr/bin/env python3
"""`.mat` output (`lamsa run -o DIR --format mat`, `lamsa sweep -o
FILE.mat`): its error paths leave no file, under its name or a temporary
one, and the files do not depend on how the points were computed (threads,
--isolate: byte for byte).  Their content, loaded by Octave, is checked
against the CSV and JSON by tests/octave/test_lamsa.m.  libmatio is
lamsa-mat.so's (core/output/mat_module.c): without it (LAMSA_MODULE_DIR
elsewhere) a .mat file is an error naming the module, exit status 1,
before any file is made.

Usage: test_mat.py LAMSA_EXE SOURCE_ROOT
"""
import filecmp
import os
import shutil
import subprocess
import sys
import tempfile
import unittest

LAMSA, ROOT = os.path.abspath(sys.argv[1]), sys.argv[2]
MODEL = os.path.join(ROOT, "models", "cook2022-table-a1.yaml")
FIG3 = os.path.join(ROOT, "models", "cook2022-fig3.yaml")
sys.dont_write_bytecode = True  # no __pycache__ in the source tree
sys.path.insert(0, os.path.join(ROOT, "tests", "support"))
from fsize_limit import small_files_only  # noqa: E402


def run(*args, limit=None, env=None):
    return subprocess.run([LAMSA, *args], capture_output=True, text=True, timeout=120,
                          preexec_fn=small_files_only(limit) if limit else None,
                          env=dict(os.environ, **(env or {})))


class NoModule(unittest.TestCase):
    """lamsa-mat.so absent, or a file that is not a module: a message
    naming it, exit status 1 (docs/cli.md), and no file or directory."""

    def setUp(self):
        # beside lamsa: a module below /tmp is refused (test_refused_below_tmp)
        self.tmp = tempfile.mkdtemp(dir=os.path.dirname(LAMSA))
        self.modules = os.path.join(self.tmp, "modules")
        os.mkdir(self.modules)
        self.module = os.path.join(self.modules, "lamsa-mat.so")
        self.work = os.path.join(self.tmp, "work")
        os.mkdir(self.work)

    def tearDown(self):
        shutil.rmtree(self.tmp, ignore_errors=True)

    def expect_refused(self, why):
        env = {"LAMSA_MODULE_DIR": self.modules}
        for args in (["run", MODEL, "-o", os.path.join(self.work, "out"), "--format", "mat"],
                     ["sweep", FIG3, "-o", os.path.join(self.work, "fig3.mat")]):
            r = run(*args, env=env)
            self.assertEqual(r.returncode, 1, r.stderr)
            self.assertIn(self.module + ": error: " + why, r.stderr)
            self.assertEqual(os.listdir(self.work), [], args)
        # a CSV needs no module
        r = run("sweep", FIG3, "-o", os.path.join(self.work, "fig3.csv"), "--quiet", env=env)
        self.assertEqual(r.returncode, 0, r.stderr)

    def test_absent_module(self):
        self.expect_refused("lamsa's module cannot be loaded: cannot resolve its path: No such file")

    def test_not_a_module(self):
        with open(self.module, "w") as f:
            f.write("not a shared object\n")
        self.expect_refused("lamsa's module cannot be loaded: ")

    def test_refused_below_tmp(self):
        # checked as plugins are (docs/plugin-abi.md, section 17)
        self.modules = tempfile.mkdtemp(dir="/tmp")
        self.module = os.path.join(self.modules, "lamsa-mat.so")
        try:
            shutil.copy(os.path.join(os.path.dirname(LAMSA), "lamsa-mat.so"), self.module)
            self.expect_refused("lamsa's module refused: directory /tmp is writable by other users")
        finally:
            shutil.rmtree(self.modules)

    def test_a_library_without_the_table(self):
        shutil.copy(os.path.join(os.path.dirname(LAMSA), "liblamsa.so"), self.module)
        self.expect_refused("not lamsa's module: it has no lsa_mat_module_table")


MAT_MAGIC = b"MATLAB 5.0 MAT-file"


class RunMat(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.mkdtemp()
        self.out = os.path.join(self.tmp, "out")

    def tearDown(self):
        shutil.rmtree(self.tmp, ignore_errors=True)

    def test_one_file_lamsa_mat(self):
        r = run("run", MODEL, "-o", self.out, "--format", "mat")
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertEqual(os.listdir(self.out), ["lamsa.mat"])
        with open(os.path.join(self.out, "lamsa.mat"), "rb") as f:
            self.assertEqual(f.read(len(MAT_MAGIC)), MAT_MAGIC)

    def test_format_csv_is_the_default(self):
        r = run("run", MODEL, "-o", self.out, "--format", "csv")
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertEqual(sorted(os.listdir(self.out)),
                         ["metrics.json", "timeseries-direct.csv", "timeseries-lamsa.csv"])

    def test_isolate_writes_the_same_bytes(self):
        other = os.path.join(self.tmp, "isolated")
        self.assertEqual(run("run", MODEL, "-o", self.out, "--format", "mat").returncode, 0)
        r = run("run", MODEL, "-o", other, "--format", "mat", "--isolate")
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertTrue(filecmp.cmp(os.path.join(self.out, "lamsa.mat"),
                                    os.path.join(other, "lamsa.mat"), shallow=False))

    def test_bad_format_options(self):
        for args, message in ((["--format", "mat"], "--format needs -o DIR"),
                              (["-o", self.out, "--format", "xlsx"], "--format expects csv or mat")):
            r = run("run", MODEL, *args)
            self.assertEqual(r.returncode, 2, args)
            self.assertIn(message, r.stderr)
        self.assertFalse(os.path.exists(self.out))

    def test_unwritable_directory_is_a_message(self):
        blocker = os.path.join(self.tmp, "file")
        with open(blocker, "w") as f:
            f.write("not a directory")
        r = run("run", MODEL, "-o", blocker, "--format", "mat")
        self.assertEqual(r.returncode, 1)
        self.assertIn(blocker + ": error: cannot create the output directory", r.stderr)

    def test_write_errors_leave_nothing(self):
        # 3000 bytes: the time series fit, the .mat does not; 20000: they do not
        for limit, samples in ((3000, 10), (20000, 200)):
            r = run("run", MODEL, "-o", self.out, "--format", "mat",
                    "--set", "solver.samples=%d" % samples, limit=limit)
            self.assertEqual(r.returncode, 1, r.stderr)
            self.assertIn(os.path.join(self.out, "lamsa.mat") + ": error: cannot be written",
                          r.stderr)
            self.assertEqual(os.listdir(self.out), [])  # no final name, no temporaries


class SweepMat(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.mkdtemp()
        self.mat = os.path.join(self.tmp, "fig3.mat")

    def tearDown(self):
        shutil.rmtree(self.tmp, ignore_errors=True)

    def test_one_file_no_record(self):
        r = run("sweep", FIG3, "-o", self.mat, "--quiet")
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertEqual(r.stdout, "")
        self.assertEqual(os.listdir(self.tmp), ["fig3.mat"])  # provenance is inside

    def test_threads_and_isolate_write_the_same_bytes(self):
        self.assertEqual(run("sweep", FIG3, "-o", self.mat, "--threads", "1").returncode, 0)
        for args in (["--threads", "2"], ["--isolate", "--threads", "2"]):
            other = os.path.join(self.tmp, "other.MAT")  # any case of .mat
            r = run("sweep", FIG3, "-o", other, *args)
            self.assertEqual(r.returncode, 0, r.stderr)
            self.assertTrue(filecmp.cmp(self.mat, other, shallow=False), args)
            os.unlink(other)

    def test_existing_file_needs_force(self):
        with open(self.mat, "w") as f:
            f.write("precious")
        r = run("sweep", FIG3, "-o", self.mat)
        self.assertEqual(r.returncode, 2)
        self.assertIn(self.mat + ": error: exists: --force overwrites it", r.stderr)
        with open(self.mat) as f:
            self.assertEqual(f.read(), "precious")
        r = run("sweep", FIG3, "-o", self.mat, "--force")
        self.assertEqual(r.returncode, 0, r.stderr)
        with open(self.mat, "rb") as f:
            self.assertEqual(f.read(len(MAT_MAGIC)), MAT_MAGIC)
        self.assertEqual(os.listdir(self.tmp), ["fig3.mat"])

    def test_resume_is_refused(self):
        r = run("sweep", FIG3, "-o", self.mat, "--resume")
        self.assertEqual(r.returncode, 2)
        self.assertIn("--resume cannot continue " + self.mat, r.stderr)
        self.assertIn("sweep to a .csv file", r.stderr)
        self.assertEqual(os.listdir(self.tmp), [])

    def test_missing_directory_fails_before_the_sweep(self):
        mat = os.path.join(self.tmp, "no-such-dir", "fig3.mat")
        r = run("sweep", FIG3, "-o", mat)
        self.assertEqual(r.returncode, 2)
        self.assertIn(mat + ": error: cannot be written: No such file or directory", r.stderr)

    def test_write_error_leaves_nothing(self):
        r = run("sweep", FIG3, "-o", self.mat, limit=8000)
        self.assertEqual(r.returncode, 1)
        self.assertIn(self.mat + ": error: cannot be written", r.stderr)
        self.assertEqual(os.listdir(self.tmp), [])


if __name__ == "__main__":
    unittest.main(argv=sys.argv[:1], verbosity=2)
