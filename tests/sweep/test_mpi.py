#!/usr/bin/env python3
"""`mpirun -n N lamsa sweep`: the file is, byte for byte, the one of a
one-process run, for 2 and 4 ranks (on this machine's 2 cores:
--oversubscribe), with --resume after a kill or a cut-off row; and no
word from MPI on a run that goes well.

Usage: test_mpi.py LAMSA_EXE SOURCE_ROOT MPIRUN
"""
import os
import signal
import subprocess
import sys
import tempfile
import time
import unittest

LAMSA, ROOT, MPIRUN = sys.argv[1:4]
# Open MPI refuses to run as root (CI is root) unless told; no other setting.
ENV = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1")


def model(tmp, axes, name="m.yaml", replace=("", "")):
    path = os.path.join(tmp, name)
    with open(os.path.join(ROOT, "models", "cook2022-table-a1.yaml")) as f:
        base = f.read()
    with open(path, "w") as f:
        f.write(base.replace(*replace) + "sweep:\n" + axes)
    return path


def lamsa(*args):
    return subprocess.run([LAMSA, *args], capture_output=True, text=True, timeout=600)


def mpirun(ranks, *args):
    return subprocess.run([MPIRUN, "--oversubscribe", "-n", str(ranks), LAMSA, *args],
                          capture_output=True, text=True, timeout=600, env=ENV)


def read(path):
    with open(path, "rb") as f:
        return f.read()


class Mpi(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.mkdtemp()

    def one_process(self, m):
        ref = os.path.join(self.tmp, "ref.csv")
        r = lamsa("sweep", m, "-o", ref, "--force")
        self.assertEqual(r.returncode, 0, r.stderr)
        return ref

    def test_ranks_write_the_one_process_file(self):
        # a coupled parameter and a point out of range (bad_parameter) among 300
        m = model(self.tmp, "  s: [1, -1, 2]\n  load.mass: {logspace: [1.0e-4, 1.0e-1, 100]}\n",
                  replace=("radius: 2.0e-4", "radius: '= 2.0e-4 * s'"))
        ref = self.one_process(m)
        for ranks in (2, 4):
            with self.subTest(ranks=ranks):
                out = os.path.join(self.tmp, f"n{ranks}.csv")
                r = mpirun(ranks, "sweep", m, "-o", out, "--quiet")
                self.assertEqual(r.returncode, 0, r.stderr)
                self.assertEqual(r.stderr, "")  # no MPI noise, no rank's duplicate
                self.assertEqual(read(out), read(ref))  # cmp
                self.assertEqual(read(out + ".provenance.json"), read(ref + ".provenance.json"))
        r = mpirun(2, "sweep", m, "--threads", "1")  # standard output, rank 0's
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertEqual(r.stdout.encode(), read(ref))
        shard = lamsa("sweep", m, "--shard", "2/3")  # a shard's points, split between ranks
        r = mpirun(4, "sweep", m, "--shard", "2/3")
        self.assertEqual((r.returncode, r.stdout), (0, shard.stdout), r.stderr)

    def test_resume_a_cut_off_file_under_mpi(self):
        m = model(self.tmp, "  latch.mu: [0, 0.02, 0.2]\n  load.mass: {logspace: [1.0e-4, 1.0e-1, 70]}\n")
        ref = self.one_process(m)
        text = read(ref)
        for cut in (len(text) // 3, 2 * len(text) // 3):
            with self.subTest(cut=cut):
                out = os.path.join(self.tmp, "cut.csv")
                with open(out, "wb") as f:
                    f.write(text[:cut])  # mid-row, as a kill leaves it
                with open(out + ".provenance.json", "wb") as f:
                    f.write(read(ref + ".provenance.json"))
                r = mpirun(2, "sweep", m, "-o", out, "--resume", "--quiet")
                self.assertEqual(r.returncode, 0, r.stderr)
                self.assertIn("an incomplete last row", r.stderr)  # said once, by rank 0
                self.assertEqual(r.stderr.count("warning"), 1, r.stderr)
                self.assertEqual(read(out), text)

    def test_resume_after_killing_mpirun(self):
        m = model(self.tmp, "  load.mass: {logspace: [1.0e-4, 1.0e-1, 3000]}\n")
        out = os.path.join(self.tmp, "killed.csv")
        p = subprocess.Popen([MPIRUN, "--oversubscribe", "-n", "2", LAMSA, "sweep", m, "-o", out,
                              "--quiet"], stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL,
                             env=ENV)
        deadline = time.monotonic() + 120
        while p.poll() is None and time.monotonic() < deadline and \
                (not os.path.exists(out) or read(out).count(b"\n") < 200):
            time.sleep(0.01)
        p.send_signal(signal.SIGTERM)  # mpirun ends its ranks
        p.wait(timeout=60)
        r = mpirun(2, "sweep", m, "-o", out, "--resume", "--quiet")
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertEqual(read(out), read(self.one_process(m)))

    def test_bad_input_is_said_once(self):
        bad = os.path.join(self.tmp, "bad.yaml")
        with open(bad, "w") as f:
            f.write("name: x\nbad: [\n")
        m = model(self.tmp, "  latch.mu: [0, 0.02]\n")
        mat = os.path.join(self.tmp, "m.mat")
        for args, expect in (([bad], "bad.yaml:3:1: error: invalid YAML"),
                             ([m, "--shard", "3/2"], "--shard expects K/N"),
                             ([m, "-o", mat], "a .mat file is written by one process")):
            r = mpirun(2, "sweep", *args)
            self.assertEqual(r.returncode, 2, r.stderr)
            self.assertEqual(r.stderr.count(expect), 1, r.stderr)

    def test_a_rank_that_cannot_load_the_model_stops_all(self):
        m = model(self.tmp, "  latch.mu: [0, 0.02]\n")
        out = os.path.join(self.tmp, "none.csv")
        ranks = [["-x", "LAMSA_PLUGIN_PATH=" + os.environ["LAMSA_PLUGIN_PATH"]],
                 ["-x", "LAMSA_PLUGIN_PATH=" + self.tmp]]  # rank 1 finds no plugin
        command = [MPIRUN, "--oversubscribe"]
        for k, env in enumerate(ranks):
            command += ([":"] if k else []) + ["-n", "1", "-x", "LAMSA_BUILTIN_PLUGIN_DIR=", *env,
                                               LAMSA, "sweep", m, "-o", out]
        r = subprocess.run(command, capture_output=True, text=True, timeout=120, env=ENV)
        self.assertEqual(r.returncode, 2, r.stderr)
        self.assertIn("error: another MPI rank could not load the model", r.stderr)
        self.assertFalse(os.path.exists(out))

    def test_without_the_mpi_module_every_rank_stops(self):
        # libmpi is lamsa-mpi.so's (core/sweep/mpi_module.c): not found, an
        # error naming it, exit status 1 (lamsa's installation), no file
        m = model(self.tmp, "  latch.mu: [0, 0.02]\n")
        out = os.path.join(self.tmp, "none.csv")
        empty = os.path.join(self.tmp, "no-modules")
        os.mkdir(empty)
        r = subprocess.run([MPIRUN, "--oversubscribe", "-n", "2", "-x", "LAMSA_MODULE_DIR=" + empty,
                            LAMSA, "sweep", m, "-o", out], capture_output=True, text=True,
                           timeout=120, env=ENV)
        self.assertEqual(r.returncode, 1, r.stderr)
        self.assertEqual(r.stderr.count(os.path.join(empty, "lamsa-mpi.so") + ": error: lamsa's "
                                        "module cannot be loaded"), 1, r.stderr)
        self.assertFalse(os.path.exists(out))

    def test_isolate_is_refused_under_mpi(self):
        m = model(self.tmp, "  latch.mu: [0, 0.02]\n")
        r = mpirun(2, "sweep", m, "--isolate")
        self.assertNotEqual(r.returncode, 0)
        self.assertEqual(r.stderr.count("--isolate does not run under mpirun"), 1, r.stderr)


if __name__ == "__main__":
    unittest.main(argv=[sys.argv[0], "-v"])
