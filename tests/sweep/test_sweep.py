#!/usr/bin/env python3
"""Tests of `lamsa sweep`: the grid in order, numbers against
tests/reference (fig3.csv, fig3-crossovers.csv), thread-count
independence, resuming after a kill, failures as rows.

Usage: test_sweep.py LAMSA_EXE SOURCE_ROOT
"""
import csv
import io
import json
import math
import os
import signal
import subprocess
import sys
import tempfile
import time
import unittest

LAMSA, ROOT = sys.argv[1:3]
REFERENCE = os.path.join(ROOT, "tests", "reference")
FIG3 = os.path.join(ROOT, "models", "cook2022-fig3.yaml")
sys.dont_write_bytecode = True  # no __pycache__ in the source tree
sys.path.insert(0, os.path.join(ROOT, "tests", "support"))
from fsize_limit import small_files_only  # noqa: E402
import friction_cases  # noqa: E402


def run(*args, **kw):
    return subprocess.run([LAMSA, *args], capture_output=True, text=True, timeout=600, **kw)


def rows(text):
    return list(csv.DictReader(io.StringIO(text)))


def column(row, prefix):
    for key, value in row.items():
        if key == prefix or key.startswith(prefix + " "):
            return value
    raise KeyError(prefix)


def small_model(tmp, extra=""):
    path = os.path.join(tmp, "small.yaml")
    with open(os.path.join(ROOT, "models", "cook2022-table-a1.yaml")) as f:
        base = f.read()
    with open(path, "w") as f:
        f.write(base + "sweep:\n  latch.mu: [0, 0.02, 0.2]\n"
                "  load.mass: {logspace: [1.0e-4, 1.0e-1, 7]}\n" + extra)
    return path


def table_a1_with(tmp, old, new, axis):
    """Table A1 with `old` replaced by `new` and a one-axis sweep."""
    path = os.path.join(tmp, "variant.yaml")
    with open(os.path.join(ROOT, "models", "cook2022-table-a1.yaml")) as f:
        base = f.read()
    with open(path, "w") as f:
        f.write(base.replace(old, new) + "sweep:\n  " + axis + "\n")
    return path


class Fig3(unittest.TestCase):
    """models/cook2022-fig3.yaml against tests/reference/."""

    @classmethod
    def setUpClass(cls):
        r = run("sweep", FIG3, "--quiet")
        assert r.returncode == 0, r.stderr
        cls.rows = rows(r.stdout)

    def curve(self, vmax, ract):
        out = []
        for row in self.rows:
            if float(column(row, "loading_motor.v_max")) == vmax and \
                    float(column(row, "loading_motor.r_act")) == ract:
                out.append((float(column(row, "load.mass")), float(column(row, "lamsa.P_max")),
                            float(column(row, "direct.P_max"))))
        return out

    def test_grid_order_and_size(self):
        self.assertEqual(len(self.rows), 2 * 2 * 41)
        self.assertEqual([int(r["point"]) for r in self.rows], list(range(164)))
        masses = [float(column(r, "load.mass")) for r in self.rows[:41]]
        for k, m in enumerate(masses):  # logspace: 1e-5 * 1e5^(k/40)
            self.assertAlmostEqual(math.log10(m), -5 + 5 * k / 40, places=12)

    def test_reference_power_curves(self):
        ref = list(csv.DictReader(open(os.path.join(REFERENCE, "fig3.csv"))))
        conditions = {"fv+act": (5.0, 200.0), "act_only": (math.inf, 200.0),
                      "fv_only": (5.0, math.inf)}
        for name, (vmax, ract) in conditions.items():
            curve = {round(math.log10(m) * 8): (p_l, p_d) for m, p_l, p_d in self.curve(vmax, ract)}
            for row in ref:
                k = round(math.log10(float(row["load_mass"])) * 8)
                self.assertIn(k, curve)  # the reference's quarter decades are on the grid
                p_l, p_d = curve[k]
                self.assertLess(abs(p_l / float(row["lamsa_P_max"]) - 1), 1e-6)
                self.assertLess(abs(p_d / float(row["direct_" + name + "_P_max"]) - 1), 1e-6)

    def test_crossovers_within_one_percent(self):
        ref = {r["motor"]: float(r["crossover_load_mass"]) for r in
               csv.DictReader(open(os.path.join(REFERENCE, "fig3-crossovers.csv")))}
        conditions = {"fv+act": (5.0, 200.0), "act_only": (math.inf, 200.0),
                      "fv_only": (5.0, math.inf)}
        for name, (vmax, ract) in conditions.items():
            curve = self.curve(vmax, ract)
            found = None
            for (m0, l0, d0), (m1, l1, d1) in zip(curve, curve[1:]):
                g0, g1 = math.log(l0 / d0), math.log(l1 / d1)
                if g0 > 0 >= g1 or g0 < 0 <= g1:  # log-log linear interpolation
                    x = math.log(m0) + (math.log(m1) - math.log(m0)) * g0 / (g0 - g1)
                    found = math.exp(x)
                    break
            self.assertIsNotNone(found, name)
            self.assertLess(abs(found / ref[name] - 1), 0.01, f"{name}: {found} vs {ref[name]}")


def slow_model(tmp, points=3000):
    """A sweep of many points, each of milliseconds (Table A1's tolerances)."""
    path = os.path.join(tmp, "slow.yaml")
    with open(os.path.join(ROOT, "models", "cook2022-table-a1.yaml")) as f:
        base = f.read()
    with open(path, "w") as f:
        f.write(base + f"sweep:\n  load.mass: {{logspace: [1.0e-4, 1.0e-1, {points}]}}\n")
    return path


def start_sweep(model, out, *args):
    """A sweep writing `out`, returned once the file is there."""
    p = subprocess.Popen([LAMSA, "sweep", model, "-o", out, "--threads", "1", *args],
                         stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    deadline = time.monotonic() + 60
    while not os.path.exists(out) and p.poll() is None and time.monotonic() < deadline:
        time.sleep(0.0005)
    return p


def stop(p):
    p.send_signal(signal.SIGKILL)
    p.wait()


class OutputFile(unittest.TestCase):
    """The sweep's file: locked while written, its header and record there
    before any point runs, every kept row checked by --resume."""

    def setUp(self):
        self.tmp = tempfile.mkdtemp()

    def test_killed_at_once_resumes(self):
        model = small_model(self.tmp)
        out = os.path.join(self.tmp, "o.csv")
        stop(start_sweep(model, out))
        with open(out) as f:
            self.assertTrue(f.read().startswith("point,"))  # the header, at least
        self.assertTrue(os.path.exists(out + ".provenance.json"))
        r = run("sweep", model, "-o", out, "--resume")
        self.assertEqual(r.returncode, 0, r.stderr)
        ref = os.path.join(self.tmp, "ref.csv")
        self.assertEqual(run("sweep", model, "-o", ref).returncode, 0)
        with open(out) as f, open(ref) as g:
            self.assertEqual(f.read(), g.read())

    def test_second_writer_is_refused_and_touches_nothing(self):
        model = slow_model(self.tmp)
        out = os.path.join(self.tmp, "o.csv")
        p = start_sweep(model, out)
        try:
            with open(out + ".provenance.json") as f:
                record = f.read()
            for args in (["--resume"], ["--force"], ["--force", "--set", "latch.mu=0.01"]):
                r = run("sweep", model, "-o", out, *args)
                self.assertEqual(r.returncode, 2, args)
                self.assertIn(out + ": error: another lamsa sweep is writing this file",
                              r.stderr)
                with open(out + ".provenance.json") as f:
                    self.assertEqual(f.read(), record)
            self.assertIsNone(p.poll())  # still running, its file its own
        finally:
            stop(p)
        r = run("sweep", model, "-o", out, "--resume")
        self.assertEqual(r.returncode, 0, r.stderr)
        data = rows(open(out).read())
        self.assertEqual([int(x["point"]) for x in data], list(range(3000)))

    def test_sweeps_started_at_once_on_one_file_are_one_sweep(self):
        model = small_model(self.tmp)
        out = os.path.join(self.tmp, "once.csv")
        sweeps = [subprocess.Popen([LAMSA, "sweep", model, "-o", out, "--threads", "1",
                                    "--set", f"unlatching_motor.F_max={0.25 + 0.01 * k}"],
                                   stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
                  for k in range(4)]
        results = [(p.wait(timeout=120), p.stderr.read()) for p in sweeps]
        self.assertEqual(sorted(rc for rc, _ in results), [0, 2, 2, 2], results)
        for rc, err in results:
            if rc == 2:
                self.assertTrue("exists" in err or "another lamsa sweep" in err, err)
        winner = [k for k, (rc, _) in enumerate(results) if rc == 0][0]
        with open(out + ".provenance.json") as f:  # the winner's record, not a loser's
            motor = json.load(f)["components"]["unlatching_motor"]["parameters"]
        self.assertAlmostEqual(motor["F_max"], 0.25 + 0.01 * winner)
        self.assertEqual([int(x["point"]) for x in rows(open(out).read())], list(range(21)))

    def damaged(self, change, *args):
        """A finished sweep's file with change(lines) applied, resumed."""
        model = small_model(self.tmp)
        out = os.path.join(self.tmp, "d.csv")
        if not os.path.exists(out):
            self.assertEqual(run("sweep", model, "-o", out).returncode, 0)
            with open(out) as f:
                self.text = f.read()
        lines = self.text.split("\n")
        change(lines)
        with open(out, "w") as f:
            f.write("\n".join(lines))
        with open(out) as f:
            before = f.read()
        r = run("sweep", model, "-o", out, "--resume", *args)
        with open(out) as f:
            after = f.read()
        return r, before, after

    def test_resume_checks_every_kept_row(self):
        def field(k, value):
            def change(lines):
                cells = lines[6].split(",")
                cells[k] = value
                lines[6] = ",".join(cells)
            return change

        def replace(text):
            def change(lines):
                lines[6] = text
            return change

        cases = [  # line 7 is the row of point 5; the column of the damaged field
            (replace("5,garbage"), ":7: error: cannot resume: the row of point 5 has 2 fields, "
                                  "the header "),
            (field(0, "6"), ":7:1: error: cannot resume: row of point 5: field 1 '6': the "
                            "point number is not the next point's"),
            (field(1, "0.5"), ":7:3: error: cannot resume: row of point 5: field 2 '0.5': "
                              "the coordinate is not this point's"),
            (field(3, "okay"), "field 4 'okay': not a status name"),
            (field(8, "1.2.3"), "field 9 '1.2.3': not a number"),
            (field(8, "nan"), "field 9 'nan': not a number"),
            (field(5, "motors"), "field 6 'motors': not a loading limit's name"),
            (lambda lines: lines.insert(3, ""), ":4: error: cannot resume: the row of point 2 "
                                                "has 1 field,"),
            (lambda lines: lines.insert(22, lines[21]), ":23: error: cannot resume: more "
                                                        "rows than the sweep's 21 points"),
        ]
        for change, expect in cases:
            with self.subTest(expect=expect):
                r, before, after = self.damaged(change)
                self.assertEqual(r.returncode, 2, r.stderr)
                self.assertIn("d.csv" if expect[0] == ":" else "d.csv:7:", r.stderr)
                self.assertIn(expect, r.stderr)
                self.assertEqual(after, before)

    def test_resume_cuts_only_a_partial_last_row(self):
        def cut(lines):  # as a kill while writing the last row leaves it
            del lines[-1]
            lines[-1] = lines[-1][:30]
        r, _, after = self.damaged(cut)
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertIn("d.csv:22: warning: an incomplete last row", r.stderr)
        self.assertEqual(after, self.text)

    def test_refused_resume_does_not_cut_the_partial_row(self):
        def cut(lines):
            del lines[-1]
            lines[-1] = lines[-1][:30]
        r, before, after = self.damaged(cut, "--set", "unlatching_motor.F_max=0.3")
        self.assertEqual(r.returncode, 2, r.stderr)
        self.assertIn("the sweep was started with other settings", r.stderr)
        self.assertEqual(after, before)

    def test_resume_an_empty_file(self):
        model = small_model(self.tmp)
        out = os.path.join(self.tmp, "e.csv")
        open(out, "w").close()  # what a kill before the header left (older versions)
        r = run("sweep", model, "-o", out, "--resume")
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertEqual(len(rows(open(out).read())), 21)

    def test_full_disk_is_a_message_naming_the_file(self):
        model = small_model(self.tmp)
        out = os.path.join(self.tmp, "f.csv")
        r = subprocess.run([LAMSA, "sweep", model, "-o", out], capture_output=True, text=True,
                           timeout=120, preexec_fn=small_files_only(4096))
        self.assertEqual(r.returncode, 1, r.stderr)
        self.assertIn(out + ": error: cannot be written: File too large", r.stderr)
        r = run("sweep", model, "-o", out, "--resume")  # what was written resumes
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertEqual(len(rows(open(out).read())), 21)

    def test_planted_symlink_at_a_temporary_name_is_not_followed(self):
        model = small_model(self.tmp)
        out = os.path.join(self.tmp, "s.csv")
        victim = os.path.join(self.tmp, "victim")
        with open(victim, "w") as f:
            f.write("precious")
        os.symlink(victim, os.path.join(self.tmp, ".tmp-s.csv.provenance.json"))
        r = run("sweep", model, "-o", out)
        self.assertEqual(r.returncode, 0, r.stderr)
        with open(victim) as f:
            self.assertEqual(f.read(), "precious")
        self.assertFalse(os.path.islink(out + ".provenance.json"))
        with open(out + ".provenance.json") as f:
            json.load(f)


class Shards(unittest.TestCase):
    """--shard K/N and --merge: N shard files merged are the one-process
    file byte for byte; merge refuses what is not one whole sweep."""

    def setUp(self):
        self.tmp = tempfile.mkdtemp()
        self.model = small_model(self.tmp)  # 21 points: shards of 3 are 0-6, 7-13, 14-20
        self.ref = os.path.join(self.tmp, "ref.csv")
        self.assertEqual(run("sweep", self.model, "-o", self.ref).returncode, 0)

    def shard(self, k, n=3, *args):
        out = os.path.join(self.tmp, f"s{k}of{n}.csv")
        r = run("sweep", self.model, "--shard", f"{k}/{n}", "-o", out, "--quiet", *args)
        self.assertEqual(r.returncode, 0, r.stderr)
        return out

    def merge(self, out, *shards):
        return run("sweep", "--merge", "-o", os.path.join(self.tmp, out), *shards)

    def read(self, name):
        with open(os.path.join(self.tmp, name), "rb") as f:
            return f.read()

    def test_merged_shards_are_the_one_process_file(self):
        for n in (3, 5):
            shards = [self.shard(k, n) for k in range(1, n + 1)]
            r = self.merge(f"m{n}.csv", *reversed(shards))  # any order
            self.assertEqual(r.returncode, 0, r.stderr)
            self.assertEqual(self.read(f"m{n}.csv"), self.read("ref.csv"))
            self.assertEqual(self.read(f"m{n}.csv.provenance.json"),
                             self.read("ref.csv.provenance.json"))
        points = [int(x["point"]) for x in rows(self.read("s2of3.csv").decode())]
        self.assertEqual(points, list(range(7, 14)))  # a contiguous part of the grid
        r = run("sweep", self.model, "--shard", "2/3", "--isolate", "--quiet")
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertEqual(r.stdout.encode(), self.read("s2of3.csv"))

    def test_a_shard_resumes(self):
        out = self.shard(2)
        whole = self.read("s2of3.csv")
        with open(out, "wb") as f:
            f.write(whole[:whole.index(b"\n", len(whole) // 2) + 9])  # mid-row
        r = run("sweep", self.model, "--shard", "2/3", "-o", out, "--resume")
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertEqual(self.read("s2of3.csv"), whole)
        r = run("sweep", self.model, "--shard", "3/3", "-o", out, "--resume")  # not its rows
        self.assertEqual(r.returncode, 2)
        self.assertIn("the point number is not the next point's", r.stderr)

    def test_merge_refuses_what_is_not_one_whole_sweep(self):
        s1, s2, s3 = (self.shard(k) for k in (1, 2, 3))
        other = os.path.join(self.tmp, "other.csv")
        self.assertEqual(run("sweep", self.model, "--shard", "2/3", "-o", other, "--set",
                             "unlatching_motor.F_max=0.3").returncode, 0)
        cut = os.path.join(self.tmp, "cut.csv")
        with open(s3, "rb") as f, open(cut, "wb") as g:
            g.write(f.read()[:-20])  # a shard killed while writing
        with open(s3 + ".provenance.json", "rb") as f, open(cut + ".provenance.json", "wb") as g:
            g.write(f.read())
        cases = [
            ((s1, s3), "points 7 to 13 are in none of the shards given"),
            ((s1, s2), "points 14 to 20 are in none of the shards given"),
            ((s1, other, s3), "other.csv: error: a shard of another sweep than"),
            ((s1, s2, s2, s3), "row of point 7 where point 14 belongs: the shards overlap"),
            ((s1, s2, cut), "cut.csv:8: error: an incomplete last row"),
            ((s1, s2, os.path.join(self.tmp, "none.csv")), "none.csv: error: cannot be opened"),
            ((s1, self.model), "missing or not a sweep's record"),
        ]
        for shards, expect in cases:
            with self.subTest(expect=expect):
                r = self.merge("bad.csv", *shards)
                self.assertEqual(r.returncode, 2, r.stderr)
                self.assertIn(expect, r.stderr)
                self.assertFalse(os.path.exists(os.path.join(self.tmp, "bad.csv")))
                self.assertFalse(os.path.exists(os.path.join(self.tmp, "bad.csv.provenance.json")))
        self.assertEqual(self.merge("ok.csv", s1, s2, s3).returncode, 0)
        r = self.merge("ok.csv", s1, s2, s3)
        self.assertEqual(r.returncode, 2)
        self.assertIn("ok.csv: error: exists: --force overwrites it", r.stderr)
        r = run("sweep", "--merge", "--force", "-o", os.path.join(self.tmp, "ok.csv"), s1, s2, s3)
        self.assertEqual(r.returncode, 0, r.stderr)

    def test_bad_arguments(self):
        cases = [
            (["sweep", self.model, "--shard", "3/2"], "--shard expects K/N"),
            (["sweep", self.model, "--shard", "x"], "--shard expects K/N"),
            (["sweep", self.model, "--shard", "0/2"], "--shard expects K/N"),
            (["sweep", self.model, "--shard", "1/2x"], "--shard expects K/N"),
            (["sweep", "--merge", "a.csv"], "--merge needs --output FILE"),
            (["sweep", "--merge", "-o", "m.csv"], "--merge needs --output FILE"),
            (["sweep", "--merge", "--shard", "1/2", "-o", "m.csv", "a.csv"], "it takes no --shard"),
            (["sweep", "--merge", "-o", "m.mat", "a.csv"], "--merge writes the CSV"),
            (["sweep", self.model, "--shard", "1/2", "-o", "p.mat"], "--shard writes a part of the CSV"),
        ]
        for args, expect in cases:
            with self.subTest(args=args):
                r = run(*args)
                self.assertEqual(r.returncode, 2, r.stderr)
                self.assertIn(expect, r.stderr)


class LoadingLimit(unittest.TestCase):
    """The lamsa.loading_limit column against tests/reference/friction.json:
    its fingersnap cases differ in the latch's friction coefficient alone,
    one limited by friction, the other by the motor."""

    def test_column_is_the_references(self):
        cases = {c["name"]: c for c in friction_cases.load(ROOT)}
        low, high = cases["fingersnap-mu0.07"], cases["fingersnap-mu0.09"]
        want = [low["lamsa"]["loading_limit"], high["lamsa"]["loading_limit"]]
        self.assertEqual(sorted(want), ["friction", "motor"])
        with tempfile.TemporaryDirectory() as tmp:
            model = os.path.join(tmp, "fingersnap.yaml")
            with open(model, "w") as f:
                f.write(friction_cases.model_text(low, {"latch.mu_s": '"= mu"', "latch.mu_k": '"= mu"'}) +
                        "sweep:\n  mu: [0.07, 0.09, -1]\n")
            out = os.path.join(tmp, "o.csv")
            r = run("sweep", model, "-o", out, "--quiet")
            self.assertEqual(r.returncode, 0, r.stderr)
            header = open(out).readline().strip().split(",")
            self.assertEqual(header.index("lamsa.loading_limit"), header.index("direct.status") + 1)
            data = rows(open(out).read())
            self.assertEqual([x["lamsa.loading_limit"] for x in data[:2]], want)
            # a negative friction coefficient: not a point (bad_parameter), no limit
            self.assertEqual(data[2]["lamsa.status"], "bad_parameter")
            self.assertEqual(data[2]["lamsa.loading_limit"], "")
            r = run("sweep", model, "-o", out, "--resume", "--quiet")  # its cells resume
            self.assertEqual(r.returncode, 0, r.stderr)


class DirectReuse(unittest.TestCase):
    """Points that share the loading motor and the load share one direct
    simulation (core/sweep/direct_reuse.h): the file is the one that
    simulating every point writes, byte for byte, with the direct system
    varied by an axis, a free variable through a coupled parameter, and a
    component state (the muscle's) on its inner axes and the LaMSA-only
    spring on the outer one."""

    MODEL = """\
name: direct reuse
loading_motor: {plugin: hill_muscle, F_max: '= 20 * s', v_max: 5, L_opt: 0.010, L_initial: 0.010, r_act: 200}
unlatching_motor: {plugin: linear_motor, F_max: 0.25, v_max: 1, range: 0.005}
spring: {plugin: exponential_spring, k0: 2000, l_c: 0.010, F_max: 20, mass: 2.0e-5}
latch: {plugin: rounded_latch, radius: 2.0e-4, mass: 0.003}
load: {plugin: point_mass, mass: 0.01}
sweep:
  spring.k0: [1000, 2000, 4000]
  s: [0.5, 1, -1]
  loading_motor.r_act: [100, .inf]
  load.mass: {logspace: [1.0e-4, 1.0e-1, 4]}
"""

    def test_the_file_of_simulating_every_point(self):
        with tempfile.TemporaryDirectory() as tmp:
            model = os.path.join(tmp, "reuse.yaml")
            with open(model, "w") as f:
                f.write(self.MODEL)
            out = {}
            for name, extra in (("reuse-1", ["--threads", "1"]), ("reuse-2", ["--threads", "2"]),
                                ("every", ["--threads", "2", "--no-direct-reuse"])):
                out[name] = os.path.join(tmp, name + ".csv")
                p = run("sweep", model, "-o", out[name], *extra)
                self.assertEqual(p.returncode, 0, p.stderr)
            text = {}
            for name, path in out.items():
                with open(path) as f:
                    text[name] = f.read()
            every = text["every"]
            self.assertEqual(text["reuse-1"], every)
            self.assertEqual(text["reuse-2"], every)
            data = rows(every)
            self.assertEqual(len(data), 3 * 3 * 2 * 4)
            self.assertTrue(any(r["direct.status"] == "ok" for r in data))
            # s = -1: F_max < 0 is a bad parameter, no simulation
            self.assertTrue(all(r["lamsa.status"] == "bad_parameter"
                                for r in data if column(r, "s") == "-1"))
            # the direct system differs between masses, r_act and s
            ok = [r for r in data if r["direct.status"] == "ok"]
            self.assertEqual(len({column(r, "direct.v_to") for r in ok}), 2 * 2 * 4)


class Behaviour(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.mkdtemp()

    def test_threads_give_identical_files(self):
        model = small_model(self.tmp)
        one, two = os.path.join(self.tmp, "1.csv"), os.path.join(self.tmp, "2.csv")
        self.assertEqual(run("sweep", model, "-o", one, "--threads", "1").returncode, 0)
        self.assertEqual(run("sweep", model, "-o", two, "--threads", "2").returncode, 0)
        self.assertEqual(open(one).read(), open(two).read())
        data = rows(open(one).read())
        self.assertEqual(len(data), 21)
        # friction 0.2 > F_um/F_sp: the latch never starts (model.md §3), a row with its status
        stuck = [r for r in data if float(column(r, "latch.mu")) == 0.2]
        self.assertTrue(all(r["lamsa.status"] == "latch_stuck" for r in stuck))
        self.assertTrue(all(column(r, "lamsa.t_to") == "" for r in stuck))
        self.assertTrue(all(r["direct.status"] == "ok" for r in stuck))
        ok = [r for r in data if r["lamsa.status"] == "ok"]
        for r in ok:  # ratio columns: LaMSA/direct, direct/LaMSA for t_to
            self.assertAlmostEqual(float(r["ratio.P_max"]),
                                   float(column(r, "lamsa.P_max")) / float(column(r, "direct.P_max")))
            self.assertAlmostEqual(float(r["ratio.t_to"]),
                                   float(column(r, "direct.t_to")) / float(column(r, "lamsa.t_to")))

    def test_resume_after_partial_row(self):
        model = small_model(self.tmp)
        full, part = os.path.join(self.tmp, "full.csv"), os.path.join(self.tmp, "part.csv")
        self.assertEqual(run("sweep", model, "-o", full).returncode, 0)
        text = open(full).read()
        cut = text.index("\n", len(text) // 2) + 17  # mid-row, as a kill would leave it
        with open(part, "w") as f:
            f.write(text[:cut])
        r = run("sweep", model, "-o", part, "--resume")
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertEqual(open(part).read(), text)

    def test_resume_after_kill(self):
        model = os.path.join(self.tmp, "big.yaml")
        with open(os.path.join(ROOT, "models", "cook2022-table-a1.yaml")) as f:
            base = f.read()
        with open(model, "w") as f:
            f.write(base.replace("rtol: 1.0e-10", "rtol: 1.0e-8").replace("atol: 1.0e-14", "atol: 1.0e-12")
                    + "sweep:\n  load.mass: {logspace: [1.0e-4, 1.0e-1, 12000]}\n")
        out = os.path.join(self.tmp, "killed.csv")
        p = subprocess.Popen([LAMSA, "sweep", model, "-o", out, "--threads", "2"],
                             stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        time.sleep(0.5)
        p.send_signal(signal.SIGKILL)
        p.wait()
        r = run("sweep", model, "-o", out, "--resume")
        self.assertEqual(r.returncode, 0, r.stderr)
        data = rows(open(out).read())
        self.assertEqual([int(x["point"]) for x in data], list(range(12000)))
        ref = os.path.join(self.tmp, "ref.csv")
        self.assertEqual(run("sweep", model, "-o", ref).returncode, 0)
        self.assertEqual(open(out).read(), open(ref).read())

    def test_refuses_to_overwrite_and_wrong_resume(self):
        model = small_model(self.tmp)
        out = os.path.join(self.tmp, "o.csv")
        self.assertEqual(run("sweep", model, "-o", out).returncode, 0)
        r = run("sweep", model, "-o", out)
        self.assertEqual(r.returncode, 2)
        self.assertIn("--resume", r.stderr)
        other = small_model(self.tmp, "  spring.k0: [1000, 2000]\n")
        r = run("sweep", other, "-o", out, "--resume")
        self.assertEqual(r.returncode, 2)
        self.assertIn("header", r.stderr)

    def test_provenance_beside_the_csv(self):
        model = small_model(self.tmp)
        out = os.path.join(self.tmp, "p.csv")
        self.assertEqual(run("sweep", model, "-o", out).returncode, 0)
        with open(out + ".provenance.json") as f:
            text = f.read()
        prov = json.loads(text)
        self.assertEqual(prov["model_file"], model)
        parts = prov["components"]
        self.assertEqual(parts["loading_motor"]["plugin"], "hill_muscle")
        # The values at point 0: the axes' first values, the file's others.
        self.assertEqual(parts["latch"]["parameters"]["mu"], 0)
        self.assertAlmostEqual(parts["load"]["parameters"]["mass"], 1.0e-4, delta=1e-18)
        self.assertEqual(parts["spring"]["parameters"]["k0"], 2000)
        # The grid: the axes in order, their kinds and every value, full precision.
        grid = prov["sweep"]
        self.assertEqual((grid["grid"], grid["order"], grid["points"]), ("product", "row-major", 21))
        self.assertEqual([(a["name"], a["column"], a["unit"], a["kind"], a["count"])
                          for a in grid["axes"]],
                         [("latch.mu", "latch.mu [-]", "-", "list", 3),
                          ("load.mass", "load.mass [kg]", "kg", "logspace", 7)])
        self.assertEqual(grid["axes"][0]["values"], [0, 0.02, 0.2])
        masses = [float(column(row, "load.mass")) for row in rows(open(out).read())[:7]]
        self.assertEqual(grid["axes"][1]["values"], masses)  # the rows' values, bit for bit
        self.assertEqual(grid["coupled"], [])
        # `run` simulates point 0 but has no grid: the sweep's fingerprint hashes it too.
        r = run("run", model, "--json")
        self.assertNotEqual(json.loads(r.stdout)["provenance"]["fingerprint"], prov["fingerprint"])
        # Paths are not part of it: the model copied elsewhere resumes fine.
        moved = os.path.join(self.tmp, "moved.yaml")
        with open(model) as f, open(moved, "w") as g:
            g.write(f.read())
        r = run("sweep", moved, "-o", out, "--resume")
        self.assertEqual(r.returncode, 0, r.stderr)
        # Another value would mix two settings in one file: refused, nothing added.
        with open(out) as f:
            rows_before = f.read()
        r = run("sweep", model, "-o", out, "--resume", "--set", "unlatching_motor.F_max=0.3")
        self.assertEqual(r.returncode, 2, r.stderr)
        self.assertIn("p.csv.provenance.json: error: the sweep was started with other settings",
                      r.stderr)
        with open(out) as f:
            self.assertEqual(f.read(), rows_before)
        with open(out + ".provenance.json") as f:
            self.assertEqual(f.read(), text)
        # --force starts again, with a new record.
        r = run("sweep", model, "-o", out, "--force", "--set", "unlatching_motor.F_max=0.3")
        self.assertEqual(r.returncode, 0, r.stderr)
        with open(out + ".provenance.json") as f:
            again = json.load(f)
        self.assertNotEqual(again["fingerprint"], prov["fingerprint"])
        self.assertEqual(again["components"]["unlatching_motor"]["parameters"]["F_max"], 0.3)

    def test_record_names_the_coupled_columns(self):
        model = table_a1_with(self.tmp, "mass: 2.0e-5}", 'mass: "= load.mass / 500"}',
                              "load.mass: [1.0e-3, 1.0e-2]\n  s: [1, .inf]")
        out = os.path.join(self.tmp, "c.csv")
        r = run("sweep", model, "-o", out, "--quiet")
        self.assertEqual(r.returncode, 0, r.stderr)
        with open(out + ".provenance.json") as f:
            grid = json.load(f)["sweep"]
        self.assertEqual(grid["coupled"], [{"name": "spring.mass", "column": "spring.mass [kg]",
                                            "unit": "kg", "expression": "load.mass / 500"}])
        self.assertEqual([(a["column"], a["values"]) for a in grid["axes"]],
                         [("load.mass [kg]", [1.0e-3, 1.0e-2]), ("s [-]", [1, "inf"])])
        header = open(out).readline().strip().split(",")
        self.assertEqual(header[1:4], ["load.mass [kg]", "s [-]", "spring.mass [kg]"])

    def test_resume_with_other_axes_is_refused(self):
        # Rows 0..5 of the first grid are rows 0..5 of the second too (the
        # first axis varies slowest): only the record tells the grids apart.
        def variant(name, mu, mass_expr):
            path = table_a1_with(self.tmp, "mass: 2.0e-5}", f'mass: "{mass_expr}"}}',
                                 f"latch.mu: {mu}\n  load.mass: {{logspace: [1.0e-3, 1.0e-1, 3]}}")
            os.replace(path, os.path.join(self.tmp, name))
            return os.path.join(self.tmp, name)
        first = variant("a.yaml", "[0, 0.02]", "= load.mass / 500")
        out = os.path.join(self.tmp, "g.csv")
        self.assertEqual(run("sweep", first, "-o", out, "--quiet").returncode, 0)
        with open(out) as f, open(out + ".provenance.json") as g:
            before = (f.read(), g.read())
        for other in (variant("b.yaml", "[0, 0.02, 0.2]", "= load.mass / 500"),  # more values
                      variant("d.yaml", "[0, 0.02]", "= load.mass / 500 + latch.mu")):  # expression
            r = run("sweep", other, "-o", out, "--resume", "--quiet")
            self.assertEqual(r.returncode, 2, other + ": " + r.stderr)
            self.assertIn("g.csv.provenance.json: error: the sweep was started with other "
                          "settings", r.stderr)
            with open(out) as f, open(out + ".provenance.json") as g:
                self.assertEqual((f.read(), g.read()), before)
        r = run("sweep", first, "-o", out, "--resume", "--quiet")  # the same grid: fine
        self.assertEqual(r.returncode, 0, r.stderr)

    def test_record_that_cannot_be_written_stops_before_any_row(self):
        model = small_model(self.tmp)
        out = os.path.join(self.tmp, "x" * 245 + ".csv")  # the record's name is too long
        r = run("sweep", model, "-o", out)
        self.assertEqual(r.returncode, 2, r.stderr)
        self.assertIn(".provenance.json: error: cannot be written: File name too long", r.stderr)
        self.assertFalse(os.path.exists(out))

    def test_subnormal_coupled_value_is_a_bad_parameter_row(self):
        model = table_a1_with(self.tmp, "mass: 0.003}", 'mass: 0.003, mu: "= load.mass * 1.0e-306"}',
                              "load.mass: [0.001, 100]")
        r = run("sweep", model, "--quiet")
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertIn("which is subnormal", r.stderr)  # the warning about point 0
        data = rows(r.stdout)
        self.assertEqual([x["lamsa.status"] for x in data], ["bad_parameter", "ok"])

    def test_point_out_of_budget_is_a_row(self):
        """A point that exhausts its work budget (docs/solver.md) is a
        solver_failed row; the sweep goes on to the points after it."""
        model = table_a1_with(self.tmp, "atol: 1.0e-14}", "atol: 1.0e-14, max_evaluations: 1200}",
                              "unlatching_motor.v_max: [1, 1.0e-3, 1]")
        r = run("sweep", model, "--quiet")
        self.assertEqual(r.returncode, 0, r.stderr)
        data = rows(r.stdout)
        self.assertEqual([x["point"] for x in data], ["0", "1", "2"])
        self.assertEqual([x["lamsa.status"] for x in data], ["ok", "solver_failed", "ok"])
        self.assertEqual(data[0]["lamsa.v_to [m/s]"], data[2]["lamsa.v_to [m/s]"])

    def test_no_sweep_section_and_bad_threads(self):
        r = run("sweep", os.path.join(ROOT, "models", "cook2022-table-a1.yaml"))
        self.assertEqual(r.returncode, 2)
        self.assertIn("no sweep", r.stderr)
        self.assertEqual(run("sweep", FIG3, "--threads", "0").returncode, 2)

    def test_progress_line_on_a_terminal(self):
        import pty
        model = small_model(self.tmp)
        master, slave = pty.openpty()
        p = subprocess.Popen([LAMSA, "sweep", model, "-o", os.path.join(self.tmp, "p.csv")],
                             stdout=subprocess.DEVNULL, stderr=slave)
        os.close(slave)
        seen = b""
        while True:
            try:
                chunk = os.read(master, 4096)
            except OSError:
                break
            if not chunk:
                break
            seen += chunk
        p.wait()
        os.close(master)
        self.assertEqual(p.returncode, 0)
        text = seen.decode(errors="replace")
        self.assertIn("sweep: 21/21 (100.0%)", text)  # done/total
        self.assertIn("points/s", text)                 # rate
        self.assertIn("ETA", text)
        self.assertIn("7 failed", text)                 # the latch_stuck row of mu = 0.2
        r = run("sweep", model, "-o", os.path.join(self.tmp, "q.csv"), "--quiet")
        self.assertEqual(r.stderr, "")

    def test_no_progress_when_not_a_terminal(self):
        model = small_model(self.tmp)
        r = run("sweep", model)
        self.assertEqual(r.returncode, 0)
        self.assertEqual(r.stderr, "")


if __name__ == "__main__":
    unittest.main(argv=[sys.argv[0], "-v"])
