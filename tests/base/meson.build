# Tests of the engine's base layer (core/base).

test('diag', executable('test_diag', 'test_diag.c', dependencies : [liblamsa_dep, cmocka_dep]),
  suite : 'base', timeout : 30)
