# The MEX functions lamsa_run and lamsa_sweep (docs/octave-matlab.md), built
# by Octave's `mkoctfile --mex` (Debian octave-dev) against this build's
# liblamsa-model and liblamsa; skipped when mkoctfile is not installed.
# Here for the build tree (the tests), found through an rpath to core/;
# install/ builds the installed ones.
mkoctfile = find_program('mkoctfile', required : false)
mex_files = []
# Where `meson install` puts them (`pkg-config --variable=octavedir lamsa-model`).
octave_install_dir = get_option('libdir') / 'lamsa' / 'octave'
if mkoctfile.found()
  mex_warnings = ['-std=c17', '-Wall', '-Wextra', '-Wpedantic']
  if get_option('werror')
    mex_warnings += '-Werror'
  endif
  mex_sources = {'lamsa_run' : files('lamsa_run.c', 'lamsa_mex.c'),
                 'lamsa_sweep' : files('lamsa_sweep.c', 'lamsa_mex.c')}
  mex_depend_files = files('lamsa_mex.h', '../include/lamsa/lamsa.h',
                           '../include/lamsa/model.h', '../include/lamsa/plugin.h')
  build_core_dir = meson.project_build_root() / 'core'
  mex_command = [mkoctfile, '--mex', mex_warnings,
                 '-I' + meson.project_source_root() / 'include',
                 '-o', '@OUTPUT@', '@INPUT@',
                 '-L' + build_core_dir, '-llamsa-model', '-llamsa']
  foreach function, sources : mex_sources
    mex_files += custom_target(function + '.mex',
      input : sources,
      output : function + '.mex',
      command : mex_command + ['-Wl,-rpath,' + build_core_dir],
      depend_files : mex_depend_files,
      depends : [liblamsa, liblamsa_model],
      build_by_default : true)
  endforeach
  subdir('install')
endif
