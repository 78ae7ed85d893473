# Benchmark of one simulation (bench/README.md).  Not a test: run it with
#   meson test --benchmark -C BUILD        (or BUILD/bench/bench_simulate)

# The five built-in components, compiled a second time as static libraries
# from the same sources (builtin_plugins, plugins/meson.build) with the same
# flags, their entry symbols renamed so they can share one program.
bench_static_plugins = ['hill_muscle', 'linear_motor', 'exponential_spring',
                        'rounded_latch', 'point_mass']
bench_static_libs = []
foreach name : bench_static_plugins
  bench_static_libs += static_library('bench_' + name, builtin_plugins[name],
    include_directories : [inc, include_directories('../plugins/common')],
    c_args : ['-DLAMSA_PLUGIN_ENTRY=bench_entry_' + name],
    dependencies : m_dep,
    gnu_symbol_visibility : 'hidden',
    install : false)
endforeach

bench_model = meson.project_source_root() / 'models' / 'cook2022-table-a1.yaml'

bench_simulate = executable('bench_simulate', 'bench_simulate.c',
  dependencies : liblamsa_dep,
  link_with : bench_static_libs,
  c_args : [
    '-DLAMSA_BENCH_MODEL="' + bench_model + '"',
    '-DLAMSA_BENCH_PLUGIN_DIR="' + plugin_build_dir + '"',
    '-DLAMSA_BENCH_BUILDTYPE="' + get_option('buildtype') + '"',
  ],
  install : false)

bench_env = environment()
bench_env.set('LAMSA_PLUGIN_PATH', plugin_build_dir)
bench_env.set('LAMSA_BUILTIN_PLUGIN_DIR', '')

benchmark('simulate', bench_simulate,
  args : ['--model', bench_model],
  env : bench_env,
  depends : plugin_modules,
  timeout : 600,
  verbose : true)

# The contact solve per evaluation, Coulomb against friction laws
# (bench_contact.c); needs soft_friction_latch (built for the solver tests).
bench_contact = executable('bench_contact', 'bench_contact.c',
  dependencies : liblamsa_dep,
  c_args : ['-DLAMSA_BENCH_SOURCE_ROOT="' + meson.project_source_root() + '"'],
  install : false)
benchmark('contact', bench_contact,
  env : {'LAMSA_PLUGIN_PATH' : plugin_build_dir + ':' + meson.project_build_root() / 'tests' / 'solver',
         'LAMSA_BUILTIN_PLUGIN_DIR' : ''},
  depends : [plugin_modules, solver_test_plugins],
  timeout : 600,
  verbose : true)

# The floor (floor_table_a1.c): a hand-written DOPRI5 loop on the Table A1
# equations, checked against lamsa through the C API at the model's
# tolerances (rtol 1e-10).  It takes the steps lamsa's dopri5 backend takes,
# re-stepping to located ends as it does, so the two agree to 1e-9
# (measured: 3e-15); ARKODE's steps differ, and at rtol 1e-10 it is 1.2e-9
# from both in direct actuation's KE_max (its v_to 6e-10 from the value
# converged at rtol 1e-13, dopri5's 3e-11), so against arkode the limit is
# 1e-8.
floor_table_a1 = executable('floor_table_a1', 'floor_table_a1.c',
  dependencies : [liblamsa_model_public_dep, m_dep],
  c_args : ['-DLAMSA_BENCH_MODEL="' + bench_model + '"',
            '-DLAMSA_BENCH_PLUGIN_DIR="' + plugin_build_dir + '"'],
  install : false)
foreach method, limit : {'dopri5' : '1e-9', 'arkode' : '1e-8'}
  test('floor-' + method, floor_table_a1, args : ['--method', method, '--max-rel', limit],
    env : bench_env, depends : plugin_modules, suite : 'bench')
endforeach
