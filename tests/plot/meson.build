# `lamsa plot` end to end (gnuplot; tests that need it are skipped without it).
test('plot', find_program('python3'),
  args : [files('test_plot.py'), lamsa_exe, meson.project_source_root(),
          meson.current_source_dir()],
  env : test_env,
  depends : plugin_modules,
  suite : ['plot', 'script'],
  timeout : 300)
