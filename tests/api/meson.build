# Model files through liblamsa-model; components through liblamsa alone.
test('api', executable('test_api', 'test_api.c',
    dependencies : [liblamsa_model_public_dep, cmocka_dep, m_dep]),
  env : test_env, depends : plugin_modules, suite : 'api')
test('sweep_api', executable('test_sweep_api', 'test_sweep_api.c',
    dependencies : [liblamsa_model_public_dep, cmocka_dep, m_dep, dependency('threads')]),
  env : test_env, depends : plugin_modules, suite : 'api', timeout : 120)
test('engine_api', executable('test_engine_api', 'test_engine_api.c',
    dependencies : [liblamsa_public_dep, cmocka_dep, m_dep]),
  env : test_env, depends : plugin_modules, suite : 'api')

# Concurrent simulations of one context (faulty_spring of tests/solver),
# also under helgrind (not in a sanitized build: valgrind cannot run one):
# their messages must not race.  Suite 'script', as the memcheck and asan
# setups must not wrap valgrind in valgrind.
api_threads = executable('test_api_threads', 'test_api_threads.c',
  dependencies : [liblamsa_public_dep, cmocka_dep, dependency('threads')])
test('api_threads', api_threads,
  env : solver_test_env, depends : [plugin_modules, solver_test_plugins], suite : 'api')
valgrind = find_program('valgrind', required : false)
if valgrind.found() and get_option('b_sanitize') == 'none'
  test('api_threads_helgrind', valgrind,
    args : ['--tool=helgrind', '--error-exitcode=99', '--quiet', api_threads],
    env : solver_test_env, depends : [plugin_modules, solver_test_plugins],
    suite : ['api', 'script'], timeout : 120)
endif

# liblamsa exports its API (and the engine for liblamsa-model), and needs
# no YAML, OpenMP, muParser or matio; liblamsa-model exports its API only and
# holds no copy of the engine.
test('api_exports', find_program('sh'),
  args : [files('check_exports.sh'), liblamsa, liblamsa_model],
  suite : ['api', 'script'])

# libmatio and libmpi in lamsa's modules only (core/host/module.h): the
# command and the shared libraries do not need them.
test('api_needed', find_program('sh'),
  args : [files('check_needed.sh'), lamsa_exe, liblamsa, liblamsa_model, lamsa_modules],
  suite : ['api', 'script'])
