# solver_test_env: soft_friction_latch, for the loading_limit column.
test('sweep', find_program('python3'),
  args : [files('test_sweep.py'), lamsa_exe, meson.project_source_root()],
  env : solver_test_env, depends : [plugin_modules, solver_test_plugins],
  suite : ['sweep', 'script'], timeout : 600)

test('isolate', find_program('python3'),
  args : [files('test_isolate.py'), lamsa_exe, meson.project_source_root(), failing_plugin_dir],
  env : test_env, depends : [plugin_modules, failing_plugin_modules],
  suite : ['sweep', 'script'], timeout : 120)

test('pool', executable('test_pool', 'test_pool.c', dependencies : [liblamsa_dep, cmocka_dep]),
  suite : 'sweep', timeout : 60)

# `mpirun lamsa sweep` (2 and 4 ranks, --oversubscribe): where MPI was built in.
mpirun = find_program('mpirun', required : false)
if mpi_dep.found() and mpirun.found()
  test('mpi', find_program('python3'),
    args : [files('test_mpi.py'), lamsa_exe, meson.project_source_root(), mpirun.full_path()],
    env : test_env, depends : [plugin_modules, lamsa_modules],
    suite : ['sweep', 'script'], timeout : 600, is_parallel : false)
endif
