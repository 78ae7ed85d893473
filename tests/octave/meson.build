# lamsa_run and lamsa_sweep (octave/) under octave-cli: test_lamsa.m adds
# the built MEX files to its path and compares with tests/reference/ and
# with the lamsa command's own JSON and CSV, and the .mat files the command
# writes, loaded by Octave's load.  Only where mkoctfile built them
# (octave/meson.build).
octave_cli = find_program('octave-cli', required : false)
if mex_files.length() > 0 and octave_cli.found()
  test('octave', octave_cli,
    args : ['--no-gui', '--norc', '--no-history', files('test_lamsa.m')],
    env : environment(test_env_vars + {
      'LAMSA_PLUGIN_PATH' : plugin_build_dir,
      'LAMSA_MEX_DIR' : meson.project_build_root() / 'octave',
      'LAMSA_EXE' : lamsa_exe.full_path(),
      'LD_LIBRARY_PATH' : meson.project_build_root() / 'core',
      'LAMSA_FAILING_PLUGIN_DIR' : failing_plugin_dir,
    }),
    depends : [mex_files, plugin_modules, failing_plugin_modules, lamsa_exe],
    suite : ['octave', 'script'], timeout : 120)
endif

# The installed MEX functions (test_installed.py): lamsa installed into a
# temporary prefix with its own build, then loaded by octave-cli from
# `pkg-config --variable=octavedir lamsa-model` alone.  TMPDIR: as for
# tests/sdk (plugins below /tmp are refused).
if mex_files.length() > 0 and octave_cli.found()
  test('octave_installed', find_program('python3'),
    args : [files('test_installed.py'), meson.project_source_root(), octave_cli.full_path()],
    env : environment({'MESON' : find_program('meson').full_path(),
                       'TMPDIR' : meson.current_build_dir()}),
    suite : ['octave', 'script'], timeout : 600)
endif
