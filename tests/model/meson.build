# Tests of the YAML model-file loader (core/model, docs/model-format.md).
#
# bad/*.yaml is a corpus of broken model files, one problem each; the first
# line of each is "# expect: <part of the error message, from :LINE:COL:>".
# The CLI's tests can run the same corpus (bad_model_dir) to check exit
# codes.
bad_model_dir = meson.current_source_dir() / 'bad'
good_model_dir = meson.current_source_dir() / 'good'

model_test_support = static_library('model_test_support', 'support.c',
  dependencies : [liblamsa_dep, cmocka_dep])

model_test_args = [
  '-DBAD_MODEL_DIR="' + bad_model_dir + '"',
  '-DGOOD_MODEL_DIR="' + good_model_dir + '"',
]

model_tests = {
  'model_units' : 'test_model_units.c',
  'model_good' : 'test_model_good.c',
  'model_bad_corpus' : 'test_model_bad.c',
  'model_robust' : 'test_model_robust.c',
  'model_sweep' : 'test_model_sweep.c',
  'model_limits' : 'test_model_limits.c',
  'model_with_units' : 'test_model_with_units.c',
}

foreach name, src : model_tests
  exe = executable('test_' + name, src,
    c_args : model_test_args,
    link_with : model_test_support,
    dependencies : [liblamsa_dep, cmocka_dep, dependency('threads')])
  test(name, exe,
    suite : 'model',
    env : test_env,
    depends : plugin_modules,
    timeout : 300)
endforeach
