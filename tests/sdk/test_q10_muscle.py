#!/usr/bin/env python3
"""The plugin SDK out of tree: install lamsa into a temporary
prefix, build examples/q10-muscle against the installation with meson and
with a plain Makefile using nothing but pkg-config, load it through
LAMSA_PLUGIN_PATH (and from the installed Python package), and check what
temperature does to LaMSA and to direct actuation.

Usage: test_q10_muscle.py SOURCE_ROOT
(LAMSA_SDK_KEEP=1 keeps the temporary directory and prints its name.)

Every expected number is derived from physics — docs/model.md's
loading equilibrium (model.md §2, §6.1, §6.2), energy balance (§8), the Q10
definition, dimensional analysis — and the test's own inputs (pinned with
--set), never copied from lamsa's output.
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
EXAMPLE = os.path.join(ROOT, "examples", "q10-muscle")
TIMEOUT = 120

# ---- the test's inputs: the Table A1 system (Cook et al. 2022), pinned
# with --set so that the predictions below use exactly what lamsa runs ----
HILL = {"F_max": 20.0, "v_max": 5.0, "L_opt": 0.010, "L_initial": 0.010,
        "r_act": 200.0, "a_L": 2.08, "b_L": -2.89, "s": -0.75}
T_REF = 293.15                        # K, 20 °C
Q10 = {"F_max": 1.2, "v_max": 2.0, "r_act": 2.5}
SPRING = {"k0": 2000.0, "l_c": 0.010, "F_max": 20.0, "mass": 2.0e-5}
LOAD_MASS = 0.01
M_EFF = LOAD_MASS + SPRING["mass"] / 3  # model.md §1


def sets(section, values):
    return [a for k, v in values.items()
            for a in ("--set", f"{section}.{k}={v!r}")]


HILL_SETS = sets("loading_motor", HILL) + sets("spring", SPRING) + \
    ["--set", f"load.mass={LOAD_MASS!r}"]


def q10_sets(T=None, T_ref=T_REF, q10=Q10):
    extra = {"T_ref": T_ref, **{"Q10_" + k: v for k, v in q10.items()}}
    if T is not None:
        extra["T"] = T
    return HILL_SETS + sets("loading_motor", extra)


def factor(q10, T, T_ref=T_REF):
    """Q10^((T - T_ref)/10 K): the Q10 definition (Bennett 1984)."""
    return q10 ** ((T - T_ref) / 10.0)


# ---- the loading equilibrium, independently (model.md §2, §6.1, §6.2) ----
def muscle_isometric(x, f_max):
    """Hill muscle at t = ∞, ẋ = 0: F_max exp(-|(L^b - 1)/s|^a)."""
    L = (HILL["L_initial"] - x) / HILL["L_opt"]
    if not 0.7 <= L <= 1.3:
        return 0.0
    return f_max * math.exp(-abs((L ** HILL["b_L"] - 1) / HILL["s"]) ** HILL["a_L"])


def spring_force(x):
    """Exponential spring at y = -x: min(l_c k0 (e^(x/l_c) - 1), F_max)."""
    lc, k0 = SPRING["l_c"], SPRING["k0"]
    return min(lc * k0 * math.expm1(x / lc), SPRING["F_max"])


def loaded(T):
    """(x0 = -y0, E_spring) of the spring loaded quasi-statically by the
    muscle at temperature T: the root of F_muscle(x) = F_sp(x) (model.md §2),
    by bisection, and E = ∫ F_sp dx = l_c k0 (l_c (e^(x0/l_c) - 1) - x0)."""
    f_max = HILL["F_max"] * factor(Q10["F_max"], T)
    lo, hi = 0.0, HILL["L_initial"] - 0.7 * HILL["L_opt"]  # the muscle's range
    assert muscle_isometric(hi, f_max) < spring_force(hi)
    for _ in range(200):
        mid = 0.5 * (lo + hi)
        if muscle_isometric(mid, f_max) > spring_force(mid):
            lo = mid
        else:
            hi = mid
    x0 = 0.5 * (lo + hi)
    assert spring_force(x0) < SPRING["F_max"]  # not saturated: formula holds
    lc, k0 = SPRING["l_c"], SPRING["k0"]
    return x0, lc * k0 * (lc * math.expm1(x0 / lc) - x0)


# ---- running things ----
def run(cmd, env, cwd=None, check=True):
    r = subprocess.run([str(c) for c in cmd], env=env, cwd=cwd,
                       capture_output=True, text=True, timeout=TIMEOUT)
    if check and r.returncode != 0:
        raise AssertionError(f"{' '.join(map(str, cmd))} exited {r.returncode}"
                             f"\n--- stdout\n{r.stdout}\n--- stderr\n{r.stderr}")
    return r


def rel(a, b):
    return abs(a - b) / max(abs(b), 1e-300)


def copy_example(dst):
    """A copy of examples/q10-muscle at dst that no one else can write:
    copytree keeps the checkout's modes, which may be group-writable, and
    the loader refuses such directories (plugin ABI §17)."""
    shutil.copytree(EXAMPLE, dst)
    for d, _, files in os.walk(dst):
        for p in [d] + [os.path.join(d, f) for f in files]:
            os.chmod(p, os.stat(p).st_mode & ~0o022)
    return dst


W = {}  # what setUpModule built: install, example copies and builds


def setUpModule():
    os.umask(0o022)  # the loader refuses plugins others can write
    W["tmp"] = tempfile.mkdtemp(prefix="lamsa-sdk-")
    W["inst"] = inst = sdk_prefix.install_lamsa(ROOT, W["tmp"])
    env = inst.env

    def copy(name):
        return copy_example(os.path.join(W["tmp"], name))

    # (a) meson, finding lamsa through PKG_CONFIG_PATH only; -Werror.
    meson = sdk_prefix.meson_command()
    W["meson_src"] = copy("src-meson")
    W["meson_build"] = os.path.join(W["tmp"], "build-meson")
    run([*meson, "setup", W["meson_build"], W["meson_src"],
         "-Dwarning_level=3", "-Dwerror=true"], env)
    run([*meson, "compile", "-C", W["meson_build"]], env)
    W["meson_stage"] = os.path.join(W["tmp"], "stage-meson")
    run([*meson, "install", "-C", W["meson_build"], "--destdir",
         W["meson_stage"]], env)
    # (b) make, pkg-config only; warnings are errors.
    W["make_src"] = copy("src-make")
    W["make_log"] = run(["make", "-C", W["make_src"],
                         "CFLAGS=-std=c17 -O2 -Wall -Wextra -Wpedantic -Werror"],
                        env).stdout
    W["make_stage"] = os.path.join(W["tmp"], "stage-make")
    run(["make", "-C", W["make_src"], "install", "DESTDIR=" + W["make_stage"]], env)
    W["make_plugindir"] = os.path.join(W["tmp"], "own-plugindir")
    run(["make", "-C", W["make_src"], "install", "PLUGINDIR=" + W["make_plugindir"]],
        env)
    W["plugin_dirs"] = {"meson": W["meson_build"], "make": W["make_src"]}


def tearDownModule():
    if os.environ.get("LAMSA_SDK_KEEP"):
        print("kept", W.get("tmp"), file=sys.stderr)
    elif "tmp" in W:
        shutil.rmtree(W["tmp"], ignore_errors=True)


def lamsa(*args, plugins=None, check=True):
    inst = W["inst"]
    env = inst.env if plugins is None else inst.env_with_plugins(plugins)
    return run([inst.lamsa, *args], env, check=check)


def run_json(model, *args, plugins=None):
    r = lamsa("run", model, "--json", *args, plugins=plugins)
    return json.loads(r.stdout)


def q10_model(src=None):
    return os.path.join(src or W["meson_src"], "q10-muscle.yaml")


def table_a1():
    return os.path.join(W["inst"].models_dir, "cook2022-table-a1.yaml")


class Installation(unittest.TestCase):
    """meson install gives headers, lamsa-plugin.pc and the built-ins."""

    def test_pkg_config(self):
        inst = W["inst"]
        plugindir = inst.pkg_config("--variable=plugindir")
        self.assertEqual(plugindir, inst.plugindir)
        self.assertEqual(os.path.dirname(plugindir), inst.libdir)
        self.assertTrue(plugindir.startswith(inst.prefix + os.sep), plugindir)
        self.assertEqual(inst.pkg_config("--cflags"), "-I" + inst.includedir)
        self.assertEqual(inst.pkg_config("--libs"), "")  # header-only
        for h in ("plugin.h", "lamsa.h", "sdk/instance.h", "sdk/activation.h",
                  "sdk/hill.h"):
            self.assertTrue(os.path.isfile(os.path.join(inst.includedir, "lamsa", h)), h)

    def test_builtins_found_without_plugin_path(self):
        inst = W["inst"]
        self.assertNotIn("LAMSA_PLUGIN_PATH", inst.env)
        doc = json.loads(lamsa("plugins", "--json").stdout)
        self.assertEqual(doc["rejected"], [])
        files = {c["file"] for c in doc["components"]}
        installed = {os.path.join(inst.plugindir, f)
                     for f in os.listdir(inst.plugindir) if f.endswith(".so")}
        self.assertEqual(files, installed)
        names = {c["name"] for c in doc["components"]}
        self.assertIn("hill_muscle", names)
        self.assertNotIn("q10_muscle", names)
        res = run_json(table_a1())
        self.assertEqual((res["lamsa"]["status"], res["direct"]["status"]), ("ok", "ok"))


class Builds(unittest.TestCase):
    """Both build systems: one exported symbol, installed where asked."""

    def test_standalone(self):
        # Built from copies outside the source tree; the build files name no
        # path of it either.
        for name in ("meson.build", "meson_options.txt", "Makefile", "q10_muscle.c"):
            with open(os.path.join(EXAMPLE, name), encoding="utf-8") as f:
                text = f.read()
            for bad in ("../", "LAMSA_SOURCE_ROOT", "include_directories"):
                self.assertNotIn(bad, text, name)

    def test_hidden_visibility(self):
        # Both builds compile with -fvisibility=hidden (what keeps helpers
        # a plugin forgets to make static from being exported).
        self.assertIn("-fvisibility=hidden", W["make_log"])
        with open(os.path.join(W["meson_build"], "compile_commands.json")) as f:
            commands = [c["command"] for c in json.load(f)
                        if c["file"].endswith("q10_muscle.c")]
        self.assertEqual(len(commands), 1)
        self.assertIn("-fvisibility=hidden", commands[0])

    def test_one_exported_symbol(self):
        for how, d in W["plugin_dirs"].items():
            with self.subTest(build=how):
                out = run(["nm", "-D", "--defined-only",
                           os.path.join(d, "q10_muscle.so")], W["inst"].env).stdout
                symbols = [line.split()[-1] for line in out.splitlines() if line.strip()]
                self.assertEqual(symbols, ["lamsa_plugin_descriptor"], out)

    def test_installs_into_plugindir(self):
        pd = W["inst"].plugindir.lstrip(os.sep)
        for stage in (W["meson_stage"], W["make_stage"]):
            self.assertTrue(os.path.isfile(os.path.join(stage, pd, "q10_muscle.so")),
                            stage)
        self.assertTrue(os.path.isfile(os.path.join(W["make_plugindir"], "q10_muscle.so")))
        self.assertFalse(os.path.exists(os.path.join(W["inst"].plugindir,
                                                     "q10_muscle.so")))

    def test_clang_warning_free(self):
        if not shutil.which("clang"):
            self.skipTest("clang not installed")
        src = copy_example(os.path.join(W["tmp"], "src-clang"))
        run(["make", "-C", src, "CC=clang",
             "CFLAGS=-std=c17 -Wall -Wextra -Wpedantic -Werror"], W["inst"].env)
        self.assertTrue(os.path.isfile(os.path.join(src, "q10_muscle.so")))

    def test_listed_through_plugin_path(self):
        for how, d in W["plugin_dirs"].items():
            with self.subTest(build=how):
                doc = json.loads(lamsa("plugins", "--json", plugins=d).stdout)
                self.assertEqual(doc["rejected"], [])
                q10 = [c for c in doc["components"] if c["name"] == "q10_muscle"]
                self.assertEqual(len(q10), 1)
                self.assertEqual(q10[0]["kind"], "motor")
                self.assertEqual(os.path.realpath(q10[0]["file"]),
                                 os.path.realpath(os.path.join(d, "q10_muscle.so")))
                self.assertIn("hill_muscle", {c["name"] for c in doc["components"]})


def metrics_close(test, a, b, tol, systems=("lamsa", "direct")):
    for system in systems:
        test.assertEqual(a[system]["status"], "ok", a[system])
        test.assertEqual(b[system]["status"], "ok", b[system])
        ma, mb = a[system]["metrics"], b[system]["metrics"]
        test.assertEqual(set(ma), set(mb))
        for k in ma:
            test.assertLessEqual(rel(ma[k], mb[k]), tol, f"{system}.{k}: {ma[k]} vs {mb[k]}")


class Identities(unittest.TestCase):
    """Closed identities: no tolerance beyond rounding or the solver's."""

    @classmethod
    def setUpClass(cls):
        cls.hill = run_json(table_a1(), *HILL_SETS)

    def test_T_ref_is_hill_muscle(self):
        # Q10^0 = 1: at T = T_ref, whatever T_ref is, q10_muscle is the
        # built-in Hill muscle, for both builds.
        for how, d in W["plugin_dirs"].items():
            for t_ref in (T_REF, 303.15):
                with self.subTest(build=how, T_ref=t_ref):
                    res = run_json(q10_model(), *q10_sets(T=t_ref, T_ref=t_ref), plugins=d)
                    metrics_close(self, res, self.hill, 1e-12)

    def test_lamsa_depends_only_on_isometric_force(self):
        # Loading is quasi-static (model.md §2, §8): v_max and r_act, whatever
        # their temperature, leave every LaMSA metric unchanged ...
        d = W["meson_build"]
        cold = run_json(q10_model(), *q10_sets(T=T_REF - 10), plugins=d)
        no_kinetics = run_json(q10_model(), *q10_sets(
            T=T_REF - 10, q10=dict(Q10, v_max=1.0, r_act=1.0)), plugins=d)
        metrics_close(self, cold, no_kinetics, 1e-12, systems=("lamsa",))
        self.assertGreater(rel(cold["direct"]["metrics"]["v_to"],
                               no_kinetics["direct"]["metrics"]["v_to"]), 0.1)
        # ... and with a temperature-independent isometric force (Q10 = 1,
        # as Deban & Richardson 2011 found for elastic projection) LaMSA is
        # exactly the T_ref system.
        elastic = run_json(q10_model(), *q10_sets(
            T=T_REF - 10, q10=dict(Q10, F_max=1.0)), plugins=d)
        metrics_close(self, elastic, self.hill, 1e-12, systems=("lamsa",))

    def test_direct_actuation_is_self_similar(self):
        # Dimensional analysis of m ÿ = F_max f(y, ẏ/v_max, r_act t): the
        # muscle with F_max σ², v_max σ, r_act σ moves as y(σ t), so v_to
        # scales by σ and t_to by 1/σ.  Q10s (4, 2, 2) make σ = 1/2 at
        # T_ref - 10 K.
        d = W["meson_build"]
        similar = {"F_max": 4.0, "v_max": 2.0, "r_act": 2.0}
        base = run_json(q10_model(), *q10_sets(T=T_REF, q10=similar), plugins=d)
        cold = run_json(q10_model(), *q10_sets(T=T_REF - 10, q10=similar), plugins=d)
        b, c = base["direct"]["metrics"], cold["direct"]["metrics"]
        self.assertLess(rel(c["v_to"], b["v_to"] / 2), 1e-6, (c, b))
        self.assertLess(rel(c["t_to"], 2 * b["t_to"]), 1e-6, (c, b))
        self.assertLess(rel(c["a_max"], b["a_max"] / 4), 1e-6, (c, b))


class Temperature(unittest.TestCase):
    """The example's sweep, 5-35 °C: LaMSA nearly temperature-independent,
    direct actuation slowing with cooling (Deban & Richardson 2011)."""

    rows = None

    @classmethod
    def setUpClass(cls):
        out = os.path.join(W["tmp"], "q10-sweep.csv")
        lamsa("sweep", os.path.join(W["meson_src"], "q10-sweep.yaml"), "-o", out,
              "--quiet", *q10_sets(), plugins=W["meson_build"])
        rows = {}
        with open(out, newline="") as f:
            for r in csv.DictReader(f):
                T = float(r["loading_motor.T [K]"])
                rows[T] = {k.split(" ")[0]: (v if k.endswith("status") else float(v))
                           for k, v in r.items() if k.split(" ")[0] in (
                               "lamsa.status", "direct.status", "lamsa.v_to",
                               "lamsa.y0", "lamsa.E_spring", "lamsa.W_um",
                               "direct.v_to", "direct.t_to")}
        Temperature.rows = rows

    def at(self, T):
        T_found = min(self.rows, key=lambda t: abs(t - T))
        self.assertLess(abs(T_found - T), 1e-9)
        return self.rows[T_found]

    def test_statuses(self):
        self.assertGreaterEqual(len(self.rows), 3)
        for T, r in self.rows.items():
            self.assertEqual((r["lamsa.status"], r["direct.status"]), ("ok", "ok"), T)

    def test_run_agrees_with_sweep(self):
        # `lamsa run --set loading_motor.T=...` is the sweep's point.
        T = min(self.rows, key=lambda t: abs(t - (T_REF - 10)))
        res = run_json(q10_model(), *q10_sets(T=T), plugins=W["meson_build"])
        for system in ("lamsa", "direct"):
            self.assertLessEqual(rel(res[system]["metrics"]["v_to"],
                                     self.rows[T][system + ".v_to"]), 1e-15)

    def test_loading_follows_isometric_force(self):
        # The spring is loaded to where the muscle's isometric force at T
        # meets the spring force (model.md §2): y0 and E_spring from the
        # independent equilibrium, at every temperature.
        for T, r in self.rows.items():
            x0, energy = loaded(T)
            self.assertLess(rel(-r["lamsa.y0"], x0), 1e-9, T)
            self.assertLess(rel(r["lamsa.E_spring"], energy), 1e-8, T)
            # §8 (μ = 0): ½ m_eff v_to² + ½ m_L ẋ_L² = E_spring + W_um, so
            # the load's share cannot exceed the energy put in.
            ke = 0.5 * M_EFF * r["lamsa.v_to"] ** 2
            self.assertLessEqual(ke, (r["lamsa.E_spring"] + r["lamsa.W_um"]) * (1 + 1e-8), T)

    def check_lamsa(self, T):
        ref, other = self.at(T_REF), self.at(T)
        q = factor(Q10["F_max"], T)  # F_max(T)/F_max(T_ref)
        # The loaded force changes by less than F_max does (the muscle
        # meets the spring further down its force-length curve when
        # stronger): between 1 and q.
        f_ratio = spring_force(-other["lamsa.y0"]) / spring_force(-ref["lamsa.y0"])
        self.assertTrue(min(1, q) <= f_ratio <= max(1, q), (T, f_ratio, q))
        # Take-off velocity: v ∝ sqrt(stored energy) with the latch's
        # share nearly constant (latch, unlatching motor and spring do not
        # depend on T): within 1% of sqrt(E(T)/E(T_ref)) of the
        # independent equilibrium, and so within the F_max scaling ...
        v_ratio = other["lamsa.v_to"] / ref["lamsa.v_to"]
        predicted = math.sqrt(loaded(T)[1] / loaded(T_REF)[1])
        self.assertLess(abs(v_ratio - predicted), 0.01, (T, v_ratio, predicted))
        self.assertTrue(min(1, q) <= v_ratio <= max(1, q), (T, v_ratio, q))
        # ... which over 10 K is a few per cent.
        self.assertLess(abs(v_ratio - 1), 0.05, (T, v_ratio))
        return v_ratio

    def check_direct(self, T):
        ref, other = self.at(T_REF), self.at(T)
        # Bounds from self-similarity (test_direct_actuation_is_self_similar):
        # a muscle with F_max σ², v_max σ, r_act σ gives v_to σ, t_to / σ.
        # The muscle at T is bracketed by σ = the weakest and the strongest
        # of sqrt(F_max), v_max and r_act's scalings.
        scal = [math.sqrt(factor(Q10["F_max"], T)), factor(Q10["v_max"], T),
                factor(Q10["r_act"], T)]
        lo, hi = min(scal), max(scal)
        v_ratio = other["direct.v_to"] / ref["direct.v_to"]
        t_ratio = other["direct.t_to"] / ref["direct.t_to"]
        self.assertTrue(lo <= v_ratio <= hi, (T, v_ratio, lo, hi))
        self.assertTrue(1 / hi <= t_ratio <= 1 / lo, (T, t_ratio, lo, hi))
        return v_ratio

    def test_cooling_by_10_K(self):
        T = T_REF - 10
        lamsa_ratio, direct_ratio = self.check_lamsa(T), self.check_direct(T)
        # Direct actuation slows clearly: by more than its isometric force
        # alone would explain (sqrt(1/Q10_F_max) ≈ 0.91), ...
        self.assertLess(direct_ratio, math.sqrt(factor(Q10["F_max"], T)) - 0.05)
        # ... and LaMSA's change is a small fraction of direct's.
        self.assertLess(abs(math.log(lamsa_ratio)), abs(math.log(direct_ratio)) / 4)

    def test_warming_by_10_K(self):
        T = T_REF + 10
        lamsa_ratio, direct_ratio = self.check_lamsa(T), self.check_direct(T)
        self.assertLess(abs(math.log(lamsa_ratio)), abs(math.log(direct_ratio)) / 4)

    def test_direct_below_v_max_and_monotonic(self):
        # The force-velocity factor is 0 at v_max(T): the muscle cannot push
        # the load faster.  Warmer is faster for both systems.
        temps = sorted(self.rows)
        for T in temps:
            self.assertLess(self.rows[T]["direct.v_to"], HILL["v_max"] * factor(Q10["v_max"], T))
        for a, b in zip(temps, temps[1:]):
            for system in ("lamsa", "direct"):
                self.assertLess(self.rows[a][system + ".v_to"], self.rows[b][system + ".v_to"])


# Run by the installed Python package (docs/python.md) in a process of its
# own: the third party's environment, PYTHONPATH naming the prefix's
# package directory (python3 does not search a temporary prefix).
PACKAGE_SCRIPT = """
import json, os, sys
import lamsa, lamsa._config
r = lamsa.run(sys.argv[1], set=json.loads(sys.argv[2]), plugin_path=sys.argv[3], series=False)
table = lamsa.sweep(sys.argv[1], set={"loading_motor.T": 283.15}, plugin_path=sys.argv[3],
                    progress=False)
print(json.dumps({"libdir": lamsa._config.LIBDIR, "file": lamsa.__file__,
                  "lamsa": {"status": r.status, "metrics": r.metrics},
                  "direct": {"status": r.direct.status, "metrics": r.direct.metrics},
                  "plugin": r.provenance["components"]["loading_motor"]["file"],
                  "sweep_v_to": float(table["lamsa.v_to [m/s]"][0])}))
"""


class PythonPackage(unittest.TestCase):
    """`meson install` puts the package and a _config.py naming the
    installed libdir: it finds liblamsa without LAMSA_LIBRARY_DIR or
    LD_LIBRARY_PATH, and loads the third-party plugin from plugin_path."""

    def test_installed_package_runs_the_q10_muscle(self):
        python = os.environ.get("SDK_PYTHON")
        if not python:
            self.skipTest("SDK_PYTHON (a python3 with NumPy) not set")
        inst = W["inst"]
        found = [d for d, _, files in os.walk(inst.prefix)
                 if os.path.basename(d) == "lamsa" and "_config.py" in files]
        self.assertEqual(len(found), 1, found)
        env = dict(inst.env, PYTHONPATH=os.path.dirname(found[0]))
        env.pop("LD_LIBRARY_PATH", None)
        values = {a.split("=", 1)[0]: float(a.split("=", 1)[1])
                  for a in q10_sets(T=T_REF - 10) if a != "--set"}
        out = run([python, "-c", PACKAGE_SCRIPT, q10_model(), json.dumps(values),
                   W["meson_build"]], env, cwd=W["tmp"]).stdout
        got = json.loads(out)
        self.assertEqual(got["libdir"], inst.libdir)
        self.assertTrue(got["file"].startswith(inst.prefix + os.sep), got["file"])
        self.assertEqual(os.path.realpath(got["plugin"]),
                         os.path.realpath(os.path.join(W["meson_build"], "q10_muscle.so")))
        want = run_json(q10_model(), *q10_sets(T=T_REF - 10), plugins=W["meson_build"])
        for system in ("lamsa", "direct"):
            self.assertEqual(got[system], want[system], system)
        swept = run_json(q10_model(), "--set", "loading_motor.T=283.15",
                         plugins=W["meson_build"])
        self.assertEqual(got["sweep_v_to"], swept["lamsa"]["metrics"]["v_to"])


if __name__ == "__main__":
    unittest.main(argv=sys.argv[:1], verbosity=2)
