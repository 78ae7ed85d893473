# Tests of the plugin host (core/host): the loader over purpose-built
# broken plugins (tests/plugins/broken) and the built-ins, every
# descriptor rule, the search path, the descriptor-size rule, the example
# plugin of docs/plugin-abi.md, <lamsa/plugin.h> self-containment, and the
# build rules checked on the built modules (exports, NEEDED, constructors,
# writable data).

# The example plugin of docs/plugin-abi.md, built as its text tells a third
# party to: a shared module, hidden visibility, libm, nothing of lamsa.
# Alone in this directory (example_plugin_dir).
example_plugin = shared_module('example_spring', 'example_spring.c',
  name_prefix : '',
  include_directories : inc,
  dependencies : m_dep,
  gnu_symbol_visibility : 'hidden')
example_plugin_dir = meson.current_build_dir()

subdir('plugins') # host_plugin_modules, host_plugin_dir, exports_modules

host_test_lib = static_library('host_test', 'host_test.c',
  dependencies : [liblamsa_dep, cmocka_dep])

host_test_args = [
  '-DBROKEN_PLUGIN_DIR="' + broken_plugin_dir + '"',
  '-DDUP_PLUGIN_DIR="' + dup_plugin_dir + '"',
  '-DPLUGIN_BUILD_DIR="' + plugin_build_dir + '"',
  '-DPLUGIN_INSTALL_DIR="' + plugin_install_dir + '"',
  '-DHOST_PLUGIN_DIR="' + host_plugin_dir + '"',
  '-DLYING_PLUGIN_DIR="' + lying_plugin_dir + '"',
  '-DEXAMPLE_PLUGIN_DIR="' + example_plugin_dir + '"',
  '-DSCRATCH_PARENT="' + meson.current_build_dir() + '"',
]
if cxx_plugin_modules.length() > 0
  host_test_args += '-DCXX_PLUGIN_DIR="' + cxx_plugin_dir + '"'
endif
host_test_depends = [plugin_modules, broken_plugin_modules, host_plugin_modules,
                     example_plugin, cxx_plugin_modules]

host_tests = {
  'host_registry' : ['test_registry.c'],
  'host_validation' : ['test_validation.c'],
  'host_search_path' : ['test_search_path.c'],
  # the example is also linked in, its entry renamed (plugin.h allows it)
  'host_example' : ['test_example.c', 'example_spring.c'],
}
foreach name, srcs : host_tests
  exe = executable('test_' + name, srcs,
    c_args : host_test_args + (name == 'host_example'
      ? ['-DLAMSA_PLUGIN_ENTRY=example_entry'] : []),
    link_with : host_test_lib,
    dependencies : [liblamsa_dep, cmocka_dep, m_dep, descriptor_rules_dep])
  test(name, exe,
    env : test_env,
    depends : host_test_depends,
    suite : 'host',
    timeout : 120)
endforeach

# <lamsa/plugin.h> on its own, first, with -Wall -Wextra -Wpedantic -Werror
# (warning_level=3 + werror, whatever the project was configured with) and
# stricter warnings, as C99 and C17.  A failure breaks the build.
header_check_args = cc.get_supported_arguments(['-Wmissing-prototypes',
  '-Wstrict-prototypes', '-Wshadow', '-Wcast-qual', '-Wundef', '-Wconversion',
  '-Wmissing-variable-declarations', '-Wredundant-decls', '-Wold-style-definition'])
foreach std : ['c99', 'c17']
  static_library('plugin_h_' + std, 'header_selfcontained.c',
    include_directories : inc,
    c_args : header_check_args,
    implicit_include_directories : false,
    override_options : ['c_std=' + std, 'warning_level=3', 'werror=true'])
endforeach

# The SDK's header-only helpers likewise, each on its own.
foreach header : ['instance', 'activation', 'hill']
  foreach std : ['c99', 'c17']
    static_library('sdk_' + header + '_h_' + std, 'sdk_header_selfcontained.c',
      include_directories : inc,
      c_args : header_check_args + ['-DSDK_HEADER=<lamsa/sdk/' + header + '.h>'],
      implicit_include_directories : false,
      override_options : ['c_std=' + std, 'warning_level=3', 'werror=true'])
  endforeach
endforeach

# Build rules on the built modules (check_exports.sh): the built-ins, the
# example and the C++ test plugin pass; each deliberately broken module fails.
sh = find_program('sh')
nm = find_program('nm')
readelf = find_program('readelf')
objdump = find_program('objdump')
exports_env = environment()
exports_env.set('NM', nm.full_path())
exports_env.set('READELF', readelf.full_path())
exports_env.set('OBJDUMP', objdump.full_path())
check_exports = files('check_exports.sh')
test('host_exports_builtin', sh,
  args : [check_exports, '--baseline', exports_modules['baseline'], plugin_modules,
          example_plugin, cxx_plugin_modules],
  env : exports_env,
  suite : ['host', 'script'])
# Each broken module must fail for its own reason (--expect TEXT).
exports_rejects = {
  'extra_export' : [exports_modules['extra_export'],
                    'exports more than lamsa_plugin_descriptor'],
  'links_lamsa' : [exports_modules['links_lamsa'], 'links liblamsa'],
  'constructor' : [exports_modules['constructor'],
                   '.init_array is'],
  'writable_static' : [exports_modules['constructor'],
                       'has writable globals or statics'],
  'no_entry' : [broken_plugin_dir / 'no_entry.so',
                'does not export lamsa_plugin_descriptor as a function'],
}
foreach name, what : exports_rejects
  test('host_exports_rejects_' + name, sh,
    args : [check_exports, '--expect', what[1],
            '--baseline', exports_modules['baseline'], what[0]],
    env : exports_env,
    depends : broken_plugin_modules,
    suite : ['host', 'script'])
endforeach

# The doc's example is this directory's example_spring.c, byte for byte;
# docs/writing-plugins.md's is examples/q10-muscle/q10_muscle.c.
test('host_doc_example', sh,
  args : [files('check_doc_example.sh'),
          meson.project_source_root() / 'docs' / 'plugin-abi.md',
          files('example_spring.c'), 'tests/host/example_spring.c'],
  suite : ['host', 'script'])
test('writing_plugins_doc_example', sh,
  args : [files('check_doc_example.sh'),
          meson.project_source_root() / 'docs' / 'writing-plugins.md',
          meson.project_source_root() / 'examples' / 'q10-muscle' / 'q10_muscle.c',
          'examples/q10-muscle/q10_muscle.c'],
  suite : ['host', 'script'])

# The ABI version plugin.h defines is the one its comment and the doc state.
test('host_abi_version', sh,
  args : [files('check_abi_version.sh'),
          meson.project_source_root() / 'include' / 'lamsa' / 'plugin.h',
          meson.project_source_root() / 'docs' / 'plugin-abi.md'],
  suite : ['host', 'script'])

# Who may have written a plugin, with files and directories of other users:
# as root and, through setpriv, as `nobody` (skipped unless run as root).
test('host_trust', find_program('python3'),
  args : [files('test_trust.py'), lamsa_exe, plugin_build_dir, broken_plugin_dir,
          meson.current_build_dir()],
  env : test_env,
  depends : [plugin_modules, broken_plugin_modules],
  suite : ['host', 'script'],
  timeout : 120)
