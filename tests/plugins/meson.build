# Unit tests of the built-in component plugins, and purpose-built broken
# plugins for the host loader's tests (broken/).
test_components = executable('test_components', 'test_components.c',
  include_directories : inc,
  dependencies : [cmocka_dep, m_dep, dl_dep])
test('components', test_components,
  env : test_env,
  depends : plugin_modules,
  suite : 'plugins')

subdir('broken')
