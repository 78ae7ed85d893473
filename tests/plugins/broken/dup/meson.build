# Two valid plugins that both define a component named duplicate_name.
dup_plugin_modules = []
foreach name : ['dup_a', 'dup_b']
  dup_plugin_modules += shared_module(name, name + '.c',
    name_prefix : '',
    include_directories : [inc, include_directories('..')],
    gnu_symbol_visibility : 'hidden')
endforeach
dup_plugin_dir = meson.current_build_dir()
