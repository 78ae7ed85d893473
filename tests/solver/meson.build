fixture_lib = static_library('fixture', '../support/fixture.c',
  dependencies : [liblamsa_dep, cmocka_dep])
fixture_dep = declare_dependency(link_with : fixture_lib,
  include_directories : include_directories('../support'),
  dependencies : [liblamsa_dep, cmocka_dep])

# Test-only plugins, in a directory of their own added to the plugin path.
solver_test_plugins = []
foreach name : ['faulty_spring', 'point_mass_v1_0', 'declaring', 'hostile_latch',
             'rounded_latch_v1_1', 'deactivating_motor_v1_1']
  solver_test_plugins += shared_module(name, 'plugins/' + name + '.c',
    name_prefix : '', include_directories : inc, dependencies : m_dep,
    gnu_symbol_visibility : 'hidden')
endforeach
# The out-of-tree example latch (examples/soft-friction-latch), built here
# too so that the solver's tests can run it (tests/sdk builds it as a
# third party would).
solver_test_plugins += shared_module('soft_friction_latch',
  meson.project_source_root() / 'examples' / 'soft-friction-latch' / 'soft_friction_latch.c',
  name_prefix : '', include_directories : inc, dependencies : m_dep,
  gnu_symbol_visibility : 'hidden')
solver_test_env = environment(test_env_vars +
  {'LAMSA_PLUGIN_PATH' : plugin_build_dir + ':' + meson.current_build_dir()})

# Each suite runs with every integrator backend (LAMSA_TEST_METHOD sets
# solver.method for each model the fixture opens; the plain run is the
# default, dopri5).
solver_test_arkode_env = environment(test_env_vars +
  {'LAMSA_PLUGIN_PATH' : plugin_build_dir + ':' + meson.current_build_dir(),
   'LAMSA_TEST_METHOD' : 'arkode'})
foreach t : ['reference', 'invariants', 'components', 'random_models', 'regressions', 'friction',
           'component_limits']
  exe = executable('test_' + t, 'test_' + t + '.c', dependencies : fixture_dep)
  test(t, exe, env : solver_test_env, depends : [plugin_modules, solver_test_plugins],
    suite : 'solver', timeout : 300)
  test(t + '-arkode', exe, env : solver_test_arkode_env,
    depends : [plugin_modules, solver_test_plugins], suite : 'solver', timeout : 300)
endforeach

# tests/reference/friction.json through the command line (model.md §9).
test('friction_reference', find_program('python3'),
  args : [files('test_friction_reference.py'), lamsa_exe, meson.project_source_root()],
  env : solver_test_env, depends : [plugin_modules, solver_test_plugins],
  suite : ['solver', 'script'], timeout : 300)

# The backends against each other (sets solver.method itself).
test('backends', executable('test_backends', 'test_backends.c', dependencies : fixture_dep),
  env : solver_test_env, depends : [plugin_modules, solver_test_plugins],
  suite : 'solver', timeout : 300)

# The dopri5 backend on closed forms.
test('dopri5', executable('test_dopri5', 'test_dopri5.c', dependencies : fixture_dep),
  suite : 'solver', timeout : 60)
