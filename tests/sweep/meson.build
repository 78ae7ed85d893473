test('sweep', find_program('python3'),
  args : [files('test_sweep.py'), lamsa_exe, meson.project_source_root()],
  env : test_env, depends : plugin_modules,
  suite : ['sweep', 'script'], timeout : 600)
