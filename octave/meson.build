# The MEX functions lamsa_run and lamsa_sweep (docs/octave-matlab.md), built
# by Octave's `mkoctfile --mex` (Debian octave-dev) against this build's
# liblamsa-model and liblamsa, found through an rpath to core/; skipped
# when mkoctfile is not installed.
mkoctfile = find_program('mkoctfile', required : false)
mex_files = []
if mkoctfile.found()
  mex_warnings = ['-std=c17', '-Wall', '-Wextra', '-Wpedantic']
  if get_option('werror')
    mex_warnings += '-Werror'
  endif
  build_core_dir = meson.project_build_root() / 'core'
  foreach function : ['lamsa_run', 'lamsa_sweep']
    mex_files += custom_target(function + '.mex',
      input : [function + '.c', 'lamsa_mex.c'],
      output : function + '.mex',
      command : [mkoctfile, '--mex', mex_warnings,
                 '-I' + meson.project_source_root() / 'include',
                 '-o', '@OUTPUT@', '@INPUT@',
                 '-L' + build_core_dir, '-llamsa-model', '-llamsa',
                 '-Wl,-rpath,' + build_core_dir],
      depend_files : files('lamsa_mex.h', '../include/lamsa/lamsa.h',
                           '../include/lamsa/model.h', '../include/lamsa/plugin.h'),
      depends : [liblamsa, liblamsa_model],
      build_by_default : true)
  endforeach
endif
