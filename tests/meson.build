cmocka_dep = dependency('cmocka')
# The tests' environment, defined once: the source root, no built-in
# plugin directory, and a plugin path (the build's plugins; the solver suite
# adds its test plugins' directory).
test_env_vars = {
  'LAMSA_BUILTIN_PLUGIN_DIR' : '',
  'LAMSA_SOURCE_ROOT' : meson.project_source_root(),
}
test_env = environment(test_env_vars + {'LAMSA_PLUGIN_PATH' : plugin_build_dir})

subdir('base')
subdir('plugins')
subdir('model')
subdir('solver')
subdir('cli')
subdir('api')
subdir('python')
subdir('host')
subdir('sweep')
subdir('sensitivity')
subdir('plot')
subdir('scaffold')
subdir('fuzz')
subdir('sdk')
subdir('octave')

# No "issue N" notes in the tree; docs/solver.md's loading grid is the code's.
test('stale_text', find_program('sh'),
  args : [files('check_stale_text.sh'), meson.project_source_root()],
  suite : ['script'])
subdir('standalone')

# The layers of core/ (scripts/check_layers.py, also run at every build).
test('layers', find_program('python3'),
  args : [files('layers/test_layers.py'), meson.project_source_root()],
  suite : ['script'])
