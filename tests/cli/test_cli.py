#!/usr/bin/env python3
"""End-to-end tests of the `lamsa` command line.

Usage: test_cli.py LAMSA_EXE SOURCE_ROOT BAD_MODEL_DIR BROKEN_PLUGIN_DIR
Expected numbers come from tests/reference/table-a1.csv (an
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
LAMSA = os.path.abspath(LAMSA)  # some tests run it in another directory
MODEL = os.path.join(ROOT, "models", "cook2022-table-a1.yaml")
MODEL_WITH_UNITS = os.path.join(ROOT, "tests", "model", "good", "table-a1-units.yaml")
REFERENCE = os.path.join(ROOT, "tests", "reference")
sys.dont_write_bytecode = True  # no __pycache__ in the source tree
sys.path.insert(0, os.path.join(ROOT, "tests", "support"))
from fsize_limit import small_files_only  # noqa: E402


def run(*args, cwd=None, env=None):
    return subprocess.run([LAMSA, *args], capture_output=True, text=True, cwd=cwd,
                          timeout=120, env=env)


def reference_row(load_mass, motor):
    with open(os.path.join(REFERENCE, "table-a1.csv"), newline="") as f:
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


class RequireOk(unittest.TestCase):
    """--require-ok (for tests, e.g. a scaffolded plugin's): exit 3 when a
    system's status is not ok, the result printed all the same."""

    def test_exit_status(self):
        self.assertEqual(run("run", MODEL, "--require-ok").returncode, 0)
        # μ = 10 > F_um/F_sp: the latch cannot start (model.md §3), a physical result.
        r = run("run", MODEL, "--json", "--set", "latch.mu=10")
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertEqual(json.loads(r.stdout)["lamsa"]["status"], "latch_stuck")
        r = run("run", MODEL, "--json", "--require-ok", "--set", "latch.mu=10")
        self.assertEqual(r.returncode, 3, r.stderr)
        self.assertEqual(json.loads(r.stdout)["lamsa"]["status"], "latch_stuck")


class FuzzRegressions(unittest.TestCase):
    """The inputs the fuzzer work turned up (tests/fuzz/regressions/, each
    once slow for minutes) are refused by this build too, with exit 2 and
    a message, within the subprocess time limit."""

    def test_refused(self):
        files = sorted(glob.glob(os.path.join(ROOT, "tests", "fuzz", "regressions", "*")))
        self.assertGreaterEqual(len(files), 2)
        for path in files:
            with self.subTest(file=os.path.basename(path)):
                r = run("run", path)
                self.assertEqual(r.returncode, 2, r.stderr[-500:])
                self.assertIn(path + ":", r.stderr)
                self.assertEqual(r.stdout, "")


class Run(unittest.TestCase):
    def test_json_is_one_object_matching_reference(self):
        r = run("run", MODEL, "--json")
        self.assertEqual(r.returncode, 0, r.stderr)
        doc = json.loads(r.stdout)  # exactly one JSON document
        self.assertEqual(set(doc), {"model", "lamsa", "direct", "provenance"})
        self.assertEqual(doc["model"], "Cook et al. 2022, Table A1")
        self.assert_metrics_match(doc, reference_row(0.01, "fv+act"))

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

    def assert_metrics_match(self, doc, ref):
        for system in ("lamsa", "direct"):
            self.assertEqual(doc[system]["status"], "ok")
            metrics = doc[system]["metrics"]
            for key, value in ref.items():
                if key.startswith(system + "_"):
                    name = key[len(system) + 1:]
                    self.assertIn(name, metrics)
                    self.assertTrue(close(metrics[name], float(value), 1e-6),
                                    f"{system}.{name}: {metrics[name]} vs {value}")

    def test_model_with_units_matches_reference(self):
        """Table A1 written in g, mm, mN, N/mm: the reference's metrics (SI)."""
        r = run("run", MODEL_WITH_UNITS, "--json")
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assert_metrics_match(json.loads(r.stdout), reference_row(0.01, "fv+act"))

    def test_set_with_unit_matches_reference(self):
        r = run("run", MODEL, "--json", "--set", "load.mass=1 g",
                "--set", "loading_motor.r_act=.inf")
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assert_metrics_match(json.loads(r.stdout), reference_row(0.001, "fv_only"))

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


class SweepWithUnits(unittest.TestCase):
    """A sweep axis written in grams: the CSV is in SI (kg, named in the
    header) and each point's metrics are the reference's."""

    def test_axis_in_grams(self):
        with open(MODEL_WITH_UNITS, encoding="utf-8") as f:
            text = f.read() + "sweep: {load.mass: [1 g, 10 g]}\n"
        with tempfile.TemporaryDirectory() as tmp:
            model = os.path.join(tmp, "grams.yaml")
            out = os.path.join(tmp, "grams.csv")
            with open(model, "w", encoding="utf-8") as f:
                f.write(text)
            r = run("sweep", model, "-o", out, "--quiet")
            self.assertEqual(r.returncode, 0, r.stderr)
            with open(out, newline="", encoding="utf-8") as f:
                rows = list(csv.DictReader(f))
        self.assertEqual([float(row["load.mass [kg]"]) for row in rows], [0.001, 0.01])
        for row in rows:
            ref = reference_row(float(row["load.mass [kg]"]), "fv+act")
            for key in ("lamsa_t_to", "lamsa_v_to", "direct_v_to", "direct_P_max"):
                system, name = key.split("_", 1)
                column = next(c for c in row if c.startswith(f"{system}.{name} ["))
                self.assertTrue(close(float(row[column]), float(ref[key]), 1e-6),
                                f"{column}: {row[column]} vs {ref[key]}")


class Provenance(unittest.TestCase):
    """--json and metrics.json say what produced the numbers: lamsa's
    version, the model file, the solver settings, and per role the plugin
    with every parameter value used — those of the file, of --set, and the
    defaults of the plugin's table (here Table A1 / model.md §6.1's)."""

    def test_run_records_plugins_and_every_value(self):
        r = run("run", MODEL, "--json", "--set", "latch.mu=0.05")
        self.assertEqual(r.returncode, 0, r.stderr)
        prov = json.loads(r.stdout)["provenance"]
        version = run("--version").stdout.split()
        self.assertEqual(prov["lamsa"], version[1])
        self.assertEqual(prov["model_file"], MODEL)
        self.assertEqual(prov["solver"]["rtol"], 1e-10)  # the file's solver section
        self.assertEqual(set(prov["components"]),
                         {"loading_motor", "unlatching_motor", "spring", "latch", "load"})
        motor = prov["components"]["loading_motor"]
        self.assertEqual(motor["plugin"], "hill_muscle")
        self.assertEqual(motor["abi"], "1.2")
        self.assertTrue(os.path.isfile(motor["file"]))
        self.assertEqual(motor["parameters"]["F_max"], 20)         # from the file
        self.assertEqual(motor["parameters"]["a_L"], 2.08)         # default, Table A1
        latch = prov["components"]["latch"]["parameters"]
        self.assertEqual(latch["mu"], 0.05)                        # from --set
        self.assertEqual(latch["max_latching_dist"], "inf")        # JSON has no ∞
        described = run("describe", "hill_muscle").stdout
        self.assertIn(motor["version"], described.splitlines()[0])

    def test_records_the_integrator_method(self):
        """solver.method (docs/solver.md) is in the provenance and its
        fingerprint; both backends match the reference."""
        docs = {}
        for method in ("arkode", "dopri5"):
            r = run("run", MODEL, "--json", "--set", "solver.method=" + method)
            self.assertEqual(r.returncode, 0, r.stderr)
            docs[method] = json.loads(r.stdout)
            self.assertEqual(docs[method]["provenance"]["solver"]["method"], method)
            ref = reference_row(0.01, "fv+act")
            self.assertTrue(close(docs[method]["lamsa"]["metrics"]["v_to"],
                                  float(ref["lamsa_v_to"]), 1e-6))
        self.assertNotEqual(docs["arkode"]["provenance"]["fingerprint"],
                            docs["dopri5"]["provenance"]["fingerprint"])
        default = json.loads(run("run", MODEL, "--json").stdout)
        self.assertEqual(default["provenance"]["solver"]["method"], "dopri5")
        r = run("run", MODEL, "--set", "solver.method=rk4")
        self.assertEqual(r.returncode, 2)
        self.assertIn("method in solver: expected one of arkode, dopri5, got 'rk4'", r.stderr)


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

    def test_full_disk_is_a_message_and_leaves_nothing(self):
        out = os.path.join(self.tmp, "out")
        os.mkdir(out)
        r = subprocess.run([LAMSA, "run", MODEL, "-o", out], capture_output=True, text=True,
                           timeout=120, preexec_fn=small_files_only(20000))
        self.assertEqual(r.returncode, 1, r.stderr)
        self.assertIn(os.path.join(out, "timeseries-lamsa.csv") +
                      ": error: cannot be written: File too large", r.stderr)
        self.assertEqual(os.listdir(out), [])  # no final names, no temporaries

    def test_planted_files_at_temporary_names_are_not_followed(self):
        out = os.path.join(self.tmp, "out")
        os.mkdir(out)
        victim = os.path.join(self.tmp, "victim")
        with open(victim, "w") as f:
            f.write("precious")
        names = ("metrics.json", "timeseries-lamsa.csv", "timeseries-direct.csv")
        for name in names:  # what a fixed temporary name of each would be
            os.symlink(victim, os.path.join(out, ".tmp-" + name))
        r = run("run", MODEL, "-o", out)
        self.assertEqual(r.returncode, 0, r.stderr)
        with open(victim) as f:
            self.assertEqual(f.read(), "precious")
        for name in names:
            self.assertFalse(os.path.islink(os.path.join(out, name)), name)
            self.assertTrue(os.path.islink(os.path.join(out, ".tmp-" + name)), name)
        with open(os.path.join(out, "metrics.json")) as f:
            self.assertEqual(json.load(f)["lamsa"]["status"], "ok")
        self.assertEqual(sorted(n for n in os.listdir(out) if not n.startswith(".tmp-")),
                         sorted(names))
        self.assertEqual(len(os.listdir(out)), 6)  # no temporary of its own left

    def test_two_runs_into_one_directory_do_not_mix(self):
        out = os.path.join(self.tmp, "out")
        masses = ("0.001", "0.002", "0.003", "0.004")
        runs = [subprocess.Popen([LAMSA, "run", MODEL, "-o", out, "--set", "load.mass=" + m],
                                 stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
                for m in masses]
        for p in runs:
            _, err = p.communicate(timeout=120)
            self.assertEqual(p.returncode, 0, err)
        with open(os.path.join(out, "metrics.json")) as f:
            doc = json.load(f)
        self.assertIn(str(doc["provenance"]["components"]["load"]["parameters"]["mass"]), masses)
        for system in ("lamsa", "direct"):  # each series is the one metrics.json describes
            with open(os.path.join(out, f"timeseries-{system}.csv")) as f:
                lines = f.read().splitlines()
            self.assertEqual(lines.count(lines[0]), 1, system)  # one header: one writer
            self.assertTrue(all(len(line.split(",")) == 13 for line in lines), system)
            self.assertTrue(close(float(lines[-1].split(",")[0]),
                                  doc[system]["metrics"]["t_to"], 1e-9), system)
        self.assertEqual(sorted(os.listdir(out)),
                         ["metrics.json", "timeseries-direct.csv", "timeseries-lamsa.csv"])


class Utf8Json(unittest.TestCase):
    """Paths and plugin strings in another encoding: JSON still valid UTF-8,
    the bytes replaced by U+FFFD."""

    def setUp(self):
        # in the build tree: plugins below /tmp, which others can write, are refused
        self.tmp = tempfile.mkdtemp(dir=os.path.dirname(BROKEN_DIR))

    def tearDown(self):
        shutil.rmtree(self.tmp, ignore_errors=True)

    def test_model_path_not_utf8_and_control_characters(self):
        # 'modèle' in Latin-1, then in UTF-8 (kept), an overlong '/', a surrogate, > U+10FFFF
        model = os.path.join(self.tmp.encode(),
                             b"mod\xe8le-mod\xc3\xa8le-\xc0\xaf-\xed\xa0\x80-\xf4\x90\x80\x80.yaml")
        with open(MODEL) as f, open(model, "w") as g:
            g.write(f.read().replace("name: Cook et al. 2022, Table A1",
                                     'name: "tab\\there, \\x01 and \\x7f"'))
        r = subprocess.run([LAMSA.encode(), b"run", model, b"--json"], capture_output=True,
                           timeout=120)
        self.assertEqual(r.returncode, 0, r.stderr)
        doc = json.loads(r.stdout.decode("utf-8"))  # strict: fails on a raw 0xE8
        self.assertTrue(doc["provenance"]["model_file"].endswith(
            "mod\ufffdle-mod\u00e8le-" + "\ufffd" * 2 + "-" + "\ufffd" * 3 + "-" + "\ufffd" * 4
            + ".yaml"), doc["provenance"]["model_file"])
        self.assertEqual(doc["model"], "tab\there, \x01 and \x7f")
        self.assertIn(b'"tab\\there, \\u0001 and \\u007f"', r.stdout)  # control characters escaped
        out = os.path.join(self.tmp.encode(), b"out\xff")
        r = subprocess.run([LAMSA.encode(), b"run", model, b"-o", out], capture_output=True,
                           timeout=120)
        self.assertEqual(r.returncode, 0, r.stderr)
        with open(os.path.join(out, b"metrics.json"), "rb") as f:
            json.loads(f.read().decode("utf-8"))

    def test_plugin_file_in_latin1(self):
        plugins = os.path.join(self.tmp.encode(), b"plug\xe9")
        os.mkdir(plugins, 0o755)
        shutil.copy(os.path.join(BROKEN_DIR.encode(), b"good_extra.so"), plugins)
        r = subprocess.run([LAMSA.encode(), b"plugins", b"--json", b"--plugin-path", plugins],
                           capture_output=True, timeout=120)
        self.assertEqual(r.returncode, 0, r.stderr)
        doc = json.loads(r.stdout.decode("utf-8"))
        files = [c["file"] for c in doc["components"] if c["name"] == "test_extra_spring"]
        self.assertEqual(files, [os.path.join(self.tmp, "plug\ufffd", "good_extra.so")])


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


BUILTINS = {"hill_muscle": "motor", "linear_motor": "motor", "exponential_spring": "spring",
            "rounded_latch": "latch", "point_mass": "load"}
# each broken module of tests/plugins/broken and the reason it is rejected
BROKEN_REASONS = {
    "no_entry.so": "not a lamsa plugin: no exported symbol 'lamsa_plugin_descriptor'",
    "wrong_major.so": "ABI major version mismatch",
    "newer_minor.so": "built against a newer ABI minor version",
    "short_struct.so": "descriptor struct_size too small",
    "null_create.so": "create or destroy is NULL",
    "wrong_kind_table.so": "kind spring but no spring table",
}


def plugins_json(*args, **kw):
    r = run("plugins", "--json", *args, **kw)
    if r.returncode != 0:
        raise AssertionError(f"exit {r.returncode}: {r.stderr}")
    doc = json.loads(r.stdout)  # exactly one JSON document
    return doc, r


class PluginsCommand(unittest.TestCase):
    """`lamsa plugins [--json]`: components with kind, version, ABI, file;
    rejected files with why."""

    def test_json_builtins_and_broken(self):
        doc, r = plugins_json("--plugin-path", BROKEN_DIR)
        self.assertEqual(set(doc), {"components", "rejected"})
        by_name = {c["name"]: c for c in doc["components"]}
        for c in doc["components"]:
            self.assertEqual(set(c), {"name", "kind", "version", "abi", "file"})
            self.assertRegex(c["abi"], r"^1\.\d+$")
            self.assertRegex(c["version"], r"^\d+\.\d+")
            self.assertTrue(os.path.isabs(c["file"]) and os.path.exists(c["file"]), c)
        for name, kind in BUILTINS.items():
            self.assertIn(name, by_name)
            self.assertEqual(by_name[name]["kind"], kind)
            self.assertEqual(os.path.basename(by_name[name]["file"]), name + ".so")
        self.assertEqual(by_name["test_extra_spring"]["file"],
                         os.path.join(BROKEN_DIR, "good_extra.so"))
        rejected = {os.path.basename(x["file"]): x["reason"] for x in doc["rejected"]}
        for x in doc["rejected"]:
            self.assertEqual(set(x), {"file", "reason"})
            self.assertEqual(os.path.dirname(x["file"]), BROKEN_DIR)
        self.assertEqual(set(rejected), set(BROKEN_REASONS))
        for name, why in BROKEN_REASONS.items():
            self.assertIn(why, rejected[name])
        self.assertIn("'?', ABI 99.", rejected["wrong_major.so"])

    def test_json_without_rejected(self):
        doc, _ = plugins_json()
        self.assertEqual(doc["rejected"], [])
        self.assertTrue(set(BUILTINS) <= {c["name"] for c in doc["components"]})
        self.assertNotIn("test_extra_spring", {c["name"] for c in doc["components"]})

    def test_text(self):
        r = run("plugins", "--plugin-path", BROKEN_DIR)
        self.assertEqual(r.returncode, 0, r.stderr)
        for name, kind in BUILTINS.items():
            line = next(l for l in r.stdout.splitlines() if f" {name} " in l)
            self.assertEqual(line.split()[0], kind)
            self.assertRegex(line, r" 1\.\d+ +/\S+/" + name + r"\.so$")
        self.assertIn("6 rejected:", r.stdout)
        for name, why in BROKEN_REASONS.items():
            self.assertIn(os.path.join(BROKEN_DIR, name) + ": ", r.stdout)
            self.assertIn(why, r.stdout)

    def test_bad_options(self):
        self.assertEqual(run("plugins", "--frobnicate").returncode, 2)
        self.assertEqual(run("plugins", "extra").returncode, 2)
        self.assertEqual(run("plugins", "--plugin-path").returncode, 2)
        r = run("plugins", "--help")
        self.assertEqual(r.returncode, 0)
        self.assertIn("--allow-insecure-plugins", r.stdout)


class InsecurePlugins(unittest.TestCase):
    """Plugins other users could have written, and relative entries of
    $LAMSA_PLUGIN_PATH, are refused; --allow-insecure-plugins loads them
    (docs/plugin-abi.md, section 17; tests/host/test_trust.py has the rest)."""

    def setUp(self):
        # 0700, in the build tree: not below /tmp, which others can write
        self.tmp = tempfile.mkdtemp(dir=os.path.dirname(BROKEN_DIR))
        shutil.copy(os.path.join(BROKEN_DIR, "good_extra.so"),
                    os.path.join(self.tmp, "extra.so"))
        os.chmod(os.path.join(self.tmp, "extra.so"), 0o755)
        self.file = os.path.join(self.tmp, "extra.so")

    def tearDown(self):
        os.chmod(self.tmp, 0o700)
        shutil.rmtree(self.tmp, ignore_errors=True)

    def names(self, doc):
        return {c["name"] for c in doc["components"]}

    def test_world_writable_directory(self):
        doc, _ = plugins_json("--plugin-path", self.tmp)
        self.assertIn("test_extra_spring", self.names(doc))
        os.chmod(self.tmp, 0o777)
        doc, _ = plugins_json("--plugin-path", self.tmp)
        self.assertNotIn("test_extra_spring", self.names(doc))
        self.assertEqual(len(doc["rejected"]), 1)
        self.assertEqual(doc["rejected"][0]["file"], self.tmp)
        self.assertIn("plugin directory refused: directory %s is writable by other users "
                      "(mode 0777)" % self.tmp, doc["rejected"][0]["reason"])
        doc, _ = plugins_json("--plugin-path", self.tmp, "--allow-insecure-plugins")
        self.assertIn("test_extra_spring", self.names(doc))
        self.assertEqual(doc["rejected"], [])

    def test_group_writable_file_on_every_command(self):
        os.chmod(self.file, 0o775)
        r = run("list", "--plugin-path", self.tmp)
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertNotIn("test_extra_spring", r.stdout)
        self.assertIn(self.file + ": warning: plugin refused: the file is writable by other "
                      "users (mode 0775)", r.stderr)
        r = run("list", "--plugin-path", self.tmp, "--allow-insecure-plugins")
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertIn("test_extra_spring", r.stdout)
        self.assertEqual(r.stderr, "")
        r = run("describe", "test_extra_spring", "--plugin-path", self.tmp)
        self.assertEqual(r.returncode, 2)
        self.assertIn("plugin refused", r.stderr)
        r = run("describe", "test_extra_spring", "--plugin-path", self.tmp,
                "--allow-insecure-plugins")
        self.assertEqual(r.returncode, 0, r.stderr)
        r = run("run", MODEL, "--json", "--plugin-path", self.tmp)
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertIn("plugin refused", r.stderr)
        r = run("run", MODEL, "--json", "--plugin-path", self.tmp, "--allow-insecure-plugins")
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertNotIn("plugin refused", r.stderr)
        for cmd in ("sweep", "sensitivity"):
            r = run(cmd, "--help")
            self.assertEqual(r.returncode, 0, cmd)
            self.assertIn("--allow-insecure-plugins", r.stdout, cmd)
        r = run("sensitivity", MODEL, "--param", "load.mass", "--json",
                "--plugin-path", self.tmp, "--allow-insecure-plugins")
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertNotIn("plugin refused", r.stderr)

    def test_relative_entry_only_when_named(self):
        env = dict(os.environ, LAMSA_PLUGIN_PATH=os.environ.get("LAMSA_PLUGIN_PATH", "") + ":.")
        doc, _ = plugins_json(cwd=self.tmp, env=env)
        self.assertNotIn("test_extra_spring", self.names(doc))
        self.assertEqual([x["file"] for x in doc["rejected"]], ["."])
        self.assertIn("'.' is relative", doc["rejected"][0]["reason"])
        doc, _ = plugins_json("--plugin-path", ".", cwd=self.tmp, env=env)
        self.assertIn("test_extra_spring", self.names(doc))
        self.assertEqual(doc["rejected"], [])
        doc, _ = plugins_json("--allow-insecure-plugins", cwd=self.tmp, env=env)
        self.assertIn("test_extra_spring", self.names(doc))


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
