# Springs that crash, abort, exit, hang, print to stdout or warn (failing_spring.c),
# for the tests of --isolate and of lamsa's stdout:
#   failing_plugin_dir      <build>/tests/plugins/broken/failing
#   failing_plugin_modules  its modules (for depends)
failing_plugin_modules = []
foreach name, failure : {'segfault_spring' : 'SEGFAULT', 'abort_spring' : 'ABORT',
                         'exit_spring' : 'EXIT', 'hang_spring' : 'HANG',
                         'print_spring' : 'PRINT', 'warn_spring' : 'WARN'}
  failing_plugin_modules += shared_module(name, 'failing_spring.c',
    name_prefix : '',
    include_directories : inc,
    c_args : ['-DFAILURE=' + failure, '-DCOMPONENT="' + name + '"'],
    gnu_symbol_visibility : 'hidden')
endforeach
failing_plugin_dir = meson.current_build_dir()
