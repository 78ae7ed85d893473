# The Python package (python/lamsa) from the source tree against this
# build's libraries: `python3 -m unittest` under the Python meson runs
# under, which must have NumPy (python3-numpy); pandas is optional.
py_test = import('python').find_installation(modules : ['numpy'])
python_test_env = environment(test_env_vars + {
  'LAMSA_PLUGIN_PATH' : plugin_build_dir,
  'LAMSA_LIBRARY_DIR' : meson.project_build_root() / 'core',
  'LAMSA_TEST_PLUGIN_DIR' : meson.project_build_root() / 'tests' / 'solver',
  'LAMSA_COMMAND' : lamsa_exe.full_path(),
  'PYTHONPATH' : py_package_dir,
  'PYTHONDONTWRITEBYTECODE' : '1',  # no __pycache__ in the source tree
})
test('python', py_test,
  args : ['-m', 'unittest', '-v', 'test_lamsa'],
  workdir : meson.current_source_dir(),
  env : python_test_env,
  depends : [liblamsa, liblamsa_model, lamsa_exe, plugin_modules, solver_test_plugins],
  suite : ['python', 'script'], timeout : 300)
