python = find_program('python3')
test('cli', python,
  args : [files('test_cli.py'), lamsa_exe, meson.project_source_root(), bad_model_dir,
          broken_plugin_dir],
  env : test_env,
  depends : [plugin_modules, broken_plugin_modules],
  suite : ['cli', 'script'],
  timeout : 300)

test('components_doc', find_program('sh'),
  args : [files('check_components_doc.sh'), lamsa_exe,
          meson.project_source_root() / 'docs' / 'components.md'],
  env : test_env, depends : plugin_modules, suite : ['cli', 'script'])

test('stdout', python,
  args : [files('test_stdout.py'), lamsa_exe, meson.project_source_root(), failing_plugin_dir],
  env : test_env, depends : [plugin_modules, failing_plugin_modules],
  suite : ['cli', 'script'], timeout : 120)

test('mat', python,
  args : [files('test_mat.py'), lamsa_exe, meson.project_source_root()],
  env : test_env, depends : [plugin_modules, lamsa_modules],
  suite : ['cli', 'script'], timeout : 120)
