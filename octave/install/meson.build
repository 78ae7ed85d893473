# The installed MEX functions: the same sources as ../, linked with an
# rpath to the installed libdir instead of the build tree's core/, into
# <libdir>/lamsa/octave for Octave's addpath (docs/octave-matlab.md).
foreach function, sources : mex_sources
  custom_target(function + '.mex.installed',
    input : sources,
    output : function + '.mex',
    command : mex_command + ['-Wl,-rpath,' + get_option('prefix') / get_option('libdir')],
    depend_files : mex_depend_files,
    depends : [liblamsa, liblamsa_model],
    build_by_default : true,
    install : true,
    install_dir : octave_install_dir)
endforeach
