# Unit tests of the built-in component plugins, and purpose-built broken
# plugins for the host loader's tests (broken/).  Each test program loads
# its plugins as the host does through one harness (plugin_harness.h).
subdir('broken')

# The descriptor contract (descriptor_rules.h), also held against the
# host's own rules by tests/host/test_validation.c.
descriptor_rules_dep = declare_dependency(
  link_with : static_library('descriptor_rules', 'descriptor_rules.c',
    include_directories : inc, dependencies : m_dep),
  include_directories : include_directories('.'))
plugin_harness = static_library('plugin_harness', 'plugin_harness.c',
  include_directories : inc,
  dependencies : [cmocka_dep, m_dep, dl_dep, descriptor_rules_dep])

# Every built-in's descriptor, one row of a table each; the same check
# rejects the broken modules.
test('descriptors', executable('test_descriptors', 'test_descriptors.c',
    include_directories : inc,
    c_args : ['-DPLUGIN_BUILD_DIR="' + plugin_build_dir + '"',
              '-DBROKEN_PLUGIN_DIR="' + broken_plugin_dir + '"'],
    link_with : plugin_harness,
    dependencies : [cmocka_dep, m_dep, dl_dep, descriptor_rules_dep]),
  depends : [plugin_modules, broken_plugin_modules],
  suite : 'plugins')
test_components = executable('test_components', 'test_components.c',
  include_directories : inc,
  link_with : plugin_harness,
  dependencies : [cmocka_dep, m_dep, descriptor_rules_dep])
test('components', test_components,
  env : test_env,
  depends : plugin_modules,
  suite : 'plugins')

# The springs and latch of the complete library.
test_springs_latches = executable('test_springs_latches',
  'test_springs_latches.c',
  include_directories : inc,
  link_with : plugin_harness,
  dependencies : [cmocka_dep, m_dep, descriptor_rules_dep])
test('springs_latches', test_springs_latches,
  env : test_env,
  depends : plugin_modules,
  suite : 'plugins')

# Each example model of these components runs to take-off, LaMSA and direct.
springs_latches_examples = []
foreach name : ['linear_spring', 'linear_elastic_extensional',
                'exponential_elastic_extensional', 'standard_linear_solid',
                'parabolic_latch']
  springs_latches_examples += meson.project_source_root() / 'models' / ('example-' + name + '.yaml')
endforeach
test('springs_latches_examples', find_program('sh'),
  args : [files('check_examples.sh'), lamsa_exe] + springs_latches_examples,
  env : test_env,
  depends : plugin_modules,
  suite : 'plugins')

# The motors and loads of the complete library.
test_motors_loads = executable('test_motors_loads', 'test_motors_loads.c',
  include_directories : inc,
  link_with : plugin_harness,
  dependencies : [cmocka_dep, m_dep, descriptor_rules_dep])
test('motors_loads', test_motors_loads,
  env : test_env,
  depends : plugin_modules,
  suite : 'plugins')
motors_loads_examples = []
foreach name : ['two_part_muscle', 'deactivating_motor', 'rotating_mass']
  motors_loads_examples += meson.project_source_root() / 'models' / ('example-' + name + '.yaml')
endforeach
test('motors_loads_examples', find_program('sh'),
  args : [files('check_examples.sh'), lamsa_exe] + motors_loads_examples,
  env : test_env,
  depends : plugin_modules,
  suite : 'plugins')
