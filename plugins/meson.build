# Built-in component plugins.  Each is built exactly as a third party would
# build one: a shared module including only <lamsa/plugin.h>, hidden
# visibility (only LAMSA_PLUGIN_ENTRY exported), linking nothing of lamsa.
builtin_plugins = {
  'hill_muscle' : files('hill_muscle.c'),
  'linear_motor' : files('linear_motor.c'),
  'exponential_spring' : files('exponential_spring.c'),
  'rounded_latch' : files('rounded_latch.c', 'common/latch_common.c'),
  'point_mass' : files('point_mass.c'),
}

plugin_modules = []
foreach name, srcs : builtin_plugins
  plugin_modules += shared_module(name, srcs,
    name_prefix : '',
    include_directories : [inc, include_directories('common')],
    dependencies : m_dep,
    gnu_symbol_visibility : 'hidden',
    install : true,
    install_dir : plugin_install_dir)
endforeach
