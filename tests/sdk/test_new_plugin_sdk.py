#!/usr/bin/env python3
"""`lamsa new-plugin` end to end, out of tree: with lamsa installed
into a temporary prefix (sdk_prefix.py), each kind's scaffolded project
builds against `pkg-config lamsa-plugin` alone (gcc and clang,
warnings as errors), exports only lamsa_plugin_descriptor, passes its own
tests (which fail when its equations are changed), installs into a plugin
directory of one's own, and is found there through LAMSA_PLUGIN_PATH by
`lamsa plugins` and `lamsa run`.

The embedding API is checked the same way: a program built with
`pkg-config --cflags --libs lamsa` alone runs the installed default model
and matches the independent reference (tests/reference/table-a1.csv).

Usage: test_new_plugin_sdk.py SOURCE_ROOT REFERENCE_TABLE_A1_CSV
"""
import csv
import json
import os
import shutil
import subprocess
import sys
import tempfile
import unittest

sys.dont_write_bytecode = True  # no __pycache__ in the source tree
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import sdk_prefix  # noqa: E402

ROOT = os.path.abspath(sys.argv[1])
REFERENCE = os.path.abspath(sys.argv[2])
KINDS = ["motor", "spring", "latch", "load"]
INST = None
WORK = None


def run(cmd, cwd=None, env=None, check=True):
    r = subprocess.run(cmd, cwd=cwd, env=env or INST.env, capture_output=True, text=True,
                       timeout=300)
    if check and r.returncode != 0:
        raise AssertionError("%s exited %d\n%s\n%s" % (" ".join(cmd), r.returncode,
                                                      r.stdout, r.stderr))
    return r


def setUpModule():
    global INST, WORK
    WORK = tempfile.mkdtemp(prefix="lamsa-new-plugin-")  # mode 0700
    INST = sdk_prefix.install_lamsa(ROOT, WORK)
    INST.env["PATH"] = INST.bindir + os.pathsep + INST.env.get("PATH", "")


def tearDownModule():
    shutil.rmtree(WORK, ignore_errors=True)


def scaffold(kind, name, compiler="cc"):
    """The scaffolded project for kind, configured and built with compiler
    (-Dwerror=true -Dplugindir=WORK/plugins); its directory."""
    project = os.path.join(WORK, "projects", name)
    os.makedirs(os.path.dirname(project), exist_ok=True)
    run([INST.lamsa, "new-plugin", kind, name, project])
    env = dict(INST.env, CC=compiler)
    run([*sdk_prefix.meson_command(), "setup", "build", "-Dwerror=true",
         "-Dplugindir=" + os.path.join(WORK, "plugins")], cwd=project, env=env)
    run([*sdk_prefix.meson_command(), "compile", "-C", "build"], cwd=project)
    return project


class NewPluginOutOfTree(unittest.TestCase):
    def test_every_kind_builds_tests_installs_and_runs(self):
        for kind in KINDS:
            with self.subTest(kind=kind):
                name = "lab_" + kind
                project = scaffold(kind, name)
                module = os.path.join(project, "build", name + ".so")
                nm = run(["nm", "-D", "--defined-only", module]).stdout
                exported = [line.split()[-1] for line in nm.splitlines() if line.strip()]
                self.assertEqual(exported, ["lamsa_plugin_descriptor"])
                # Its own tests: the equations, and the model (lamsa is on PATH).
                r = run([*sdk_prefix.meson_command(), "test", "-C", "build"], cwd=project)
                self.assertIn("Ok:                 2", r.stdout)
                run([*sdk_prefix.meson_command(), "install", "-C", "build", "--quiet"],
                    cwd=project)
                installed = os.path.join(WORK, "plugins", name + ".so")
                self.assertTrue(os.path.isfile(installed))
                env = INST.env_with_plugins(os.path.join(WORK, "plugins"))
                listing = json.loads(run([INST.lamsa, "plugins", "--json"], env=env).stdout)
                found = [c for c in listing["components"] if c["name"] == name]
                self.assertEqual(len(found), 1)
                self.assertEqual(found[0]["kind"], kind)
                self.assertEqual(os.path.realpath(found[0]["file"]),
                                 os.path.realpath(installed))
                result = json.loads(run([INST.lamsa, "run", "--json",
                                         os.path.join(project, name + ".yaml")],
                                        env=env).stdout)
                self.assertEqual(result["lamsa"]["status"], "ok")
                self.assertEqual(result["direct"]["status"], "ok")

    def test_clang_builds_it_warning_free(self):
        if not shutil.which("clang"):
            self.skipTest("no clang")
        project = scaffold("latch", "clang_latch", compiler="clang")
        run([*sdk_prefix.meson_command(), "test", "-C", "build"], cwd=project)

    def test_its_test_fails_when_the_equations_change(self):
        project = scaffold("spring", "mutant_spring")
        source = os.path.join(project, "mutant_spring.c")
        with open(source, encoding="utf-8") as f:
            text = f.read()
        self.assertIn("(1.0 + r * r)", text)
        with open(source, "w", encoding="utf-8") as f:
            f.write(text.replace("(1.0 + r * r)", "(1.0 + 0.5 * r * r)"))
        r = run([*sdk_prefix.meson_command(), "test", "-C", "build", "mutant_spring"],
                cwd=project, check=False)
        self.assertNotEqual(r.returncode, 0, r.stdout)
        log = os.path.join(project, "build", "meson-logs", "testlog.txt")
        with open(log, encoding="utf-8") as f:
            self.assertIn("check failed", f.read())

    def test_its_model_test_fails_when_the_latch_sticks(self):
        project = scaffold("latch", "sticky_latch")
        model = os.path.join(project, "sticky_latch.yaml")
        with open(model, encoding="utf-8") as f:
            text = f.read()
        self.assertIn("mu: 0,", text)
        with open(model, "w", encoding="utf-8") as f:
            f.write(text.replace("mu: 0,", "mu: 10,"))  # friction holds the latch (model.md §3)
        r = run([*sdk_prefix.meson_command(), "test", "-C", "build", "run_model"],
                cwd=project, check=False)
        self.assertNotEqual(r.returncode, 0, r.stdout)


# Runs a simulation's two systems and prints their statuses and take-off
# velocities: the part both embedding programs share.
RUN_AND_PRINT_C = r"""
#include <stdio.h>

static int run_and_print(lamsa_context *ctx, lamsa_simulation *sim)
{
    lamsa_status lamsa, direct;
    double v_lamsa, v_direct;
    int ok = sim && lamsa_simulation_run(sim, LAMSA_SYSTEM_LAMSA, &lamsa) == 0 &&
             lamsa_simulation_run(sim, LAMSA_SYSTEM_DIRECT, &direct) == 0 &&
             lamsa_simulation_metric(sim, LAMSA_SYSTEM_LAMSA, "v_to", &v_lamsa) == 0 &&
             lamsa_simulation_metric(sim, LAMSA_SYSTEM_DIRECT, "v_to", &v_direct) == 0;
    for (size_t i = 0; ctx && i < lamsa_message_count(ctx); i++)
        fprintf(stderr, "%s\n", lamsa_message(ctx, i));
    if (ok)
        printf("%s %s %.17g %.17g\n", lamsa_status_name(lamsa), lamsa_status_name(direct),
               v_lamsa, v_direct);
    lamsa_simulation_free(sim);
    lamsa_context_free(ctx);
    return ok ? 0 : 1;
}
"""

# MODEL through liblamsa-model.
EMBED_C = "#include <lamsa/model.h>\n" + RUN_AND_PRINT_C + r"""
int main(int argc, char **argv)
{
    lamsa_context *ctx = argc == 2 ? lamsa_context_new(NULL) : NULL;
    return run_and_print(ctx, ctx ? lamsa_simulation_load(ctx, argv[1], NULL, 0) : NULL);
}
"""

# The same system from components by name, through liblamsa alone.
EMBED_ENGINE_C = "#include <lamsa/lamsa.h>\n" + RUN_AND_PRINT_C + r"""
static const struct { const char *name; double value; } values[] = {
    {"loading_motor.F_max", 20}, {"loading_motor.v_max", 5}, {"loading_motor.L_opt", 0.010},
    {"loading_motor.L_initial", 0.010}, {"loading_motor.r_act", 200},
    {"unlatching_motor.F_max", 0.25}, {"unlatching_motor.v_max", 1},
    {"unlatching_motor.range", 0.005}, {"spring.k0", 2000}, {"spring.l_c", 0.010},
    {"spring.F_max", 20}, {"spring.mass", 2.0e-5}, {"latch.radius", 2.0e-4},
    {"latch.mass", 0.003}, {"load.mass", 0.01}, {"solver.rtol", 1e-10}, {"solver.atol", 1e-14},
};

int main(void)
{
    lamsa_context *ctx = lamsa_context_new(NULL);
    const lamsa_components c = {"hill_muscle", "linear_motor", "exponential_spring",
                                "rounded_latch", "point_mass"};
    lamsa_simulation *sim = ctx ? lamsa_simulation_new(ctx, &c) : NULL;
    for (size_t i = 0; sim && i < sizeof values / sizeof *values; i++)
        if (lamsa_simulation_set(sim, values[i].name, values[i].value) != 0) {
            lamsa_simulation_free(sim);
            sim = NULL;
        }
    return run_and_print(ctx, sim);
}
"""


class EmbeddingOutOfTree(unittest.TestCase):
    def build_and_run(self, name, text, package, *args):
        source = os.path.join(WORK, name + ".c")
        with open(source, "w", encoding="utf-8") as f:
            f.write(text)
        flags = run(["pkg-config", "--cflags", "--libs", package]).stdout.split()
        program = os.path.join(WORK, name)
        run(["cc", "-std=c17", "-Wall", "-Wextra", "-Wpedantic", "-Werror", source,
             "-o", program, *flags])
        env = dict(INST.env, LD_LIBRARY_PATH=INST.libdir)  # a prefix of its own
        return run([program, *args], env=env).stdout.split()

    def assert_table_a1(self, out):
        self.assertEqual(out[:2], ["ok", "ok"])
        with open(REFERENCE, newline="") as f:
            row = next(r for r in csv.DictReader(f)
                       if float(r["load_mass"]) == 0.01 and r["motor"] == "fv+act")
        self.assertAlmostEqual(float(out[2]) / float(row["lamsa_v_to"]), 1.0, delta=1e-6)
        self.assertAlmostEqual(float(out[3]) / float(row["direct_v_to"]), 1.0, delta=1e-6)

    def test_a_program_built_with_pkg_config_lamsa_model_runs_the_default_model(self):
        self.assert_table_a1(self.build_and_run(
            "embed", EMBED_C, "lamsa-model",
            os.path.join(INST.models_dir, "cook2022-table-a1.yaml")))

    def test_a_program_built_with_pkg_config_lamsa_runs_components_by_name(self):
        self.assert_table_a1(self.build_and_run("embed_engine", EMBED_ENGINE_C, "lamsa"))


if __name__ == "__main__":
    unittest.main(argv=[sys.argv[0]], verbosity=2)
