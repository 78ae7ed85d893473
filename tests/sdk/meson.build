# The plugin SDK out of tree: install lamsa from this source tree
# into a temporary prefix (sdk_prefix.py), build examples/q10-muscle against
# it with meson and with a plain Makefile using only pkg-config, load it
# through LAMSA_PLUGIN_PATH and check its physics.  It builds its own lamsa,
# so it depends on nothing of this build; it strips every LAMSA_* and
# PKG_CONFIG_* variable, so it needs no test_env.  MESON: the meson running
# this build, for the inner builds; SDK_PYTHON: a python3 with NumPy, for
# the installed Python package.  TMPDIR: its work directories go in
# the build tree, not /tmp: lamsa refuses plugins below a directory others
# can write, a sticky one like /tmp included (docs/plugin-abi.md §17).
sdk_python = find_program('python3')
sdk_env = environment({'MESON' : find_program('meson').full_path(),
                       'TMPDIR' : meson.current_build_dir(),
                       'SDK_PYTHON' : py_test.full_path()})

test('sdk_q10_muscle', sdk_python,
  args : [files('test_q10_muscle.py'), meson.project_source_root()],
  env : sdk_env,
  suite : ['sdk', 'script'],
  timeout : 300)

# `lamsa new-plugin`'s projects, built and installed against that prefix,
# and a program embedding liblamsa through `pkg-config lamsa`.
test('sdk_new_plugin', sdk_python,
  args : [files('test_new_plugin_sdk.py'), meson.project_source_root(),
          meson.project_source_root() / 'tests' / 'reference' / 'table-a1.csv'],
  env : sdk_env,
  suite : ['sdk', 'script'],
  timeout : 300)
