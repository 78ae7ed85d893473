test('api', executable('test_api', 'test_api.c',
    dependencies : [liblamsa_public_dep, cmocka_dep, m_dep]),
  env : test_env, depends : plugin_modules, suite : 'api')

# liblamsa exports the public API and nothing else.
test('api_exports', find_program('sh'),
  args : [files('check_exports.sh'), liblamsa],
  suite : ['api', 'script'])
