fixture_lib = static_library('fixture', '../support/fixture.c',
  dependencies : [liblamsa_dep, cmocka_dep])
fixture_dep = declare_dependency(link_with : fixture_lib,
  include_directories : include_directories('../support'),
  dependencies : [liblamsa_dep, cmocka_dep])

foreach t : ['reference', 'invariants']
  test(t, executable('test_' + t, 'test_' + t + '.c', dependencies : fixture_dep),
    env : test_env, depends : plugin_modules, suite : 'solver', timeout : 300)
endforeach
