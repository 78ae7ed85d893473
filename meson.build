project('lamsa', 'c',
  version : '0.1.0',
  license : 'GPL-3.0-or-later',
  meson_version : '>= 1.0.0',
  default_options : ['c_std=c17', 'warning_level=3', 'buildtype=debugoptimized'])

cc = meson.get_compiler('c')

# ---- dependencies (all Debian packages; see README) ----
m_dep = cc.find_library('m')
dl_dep = cc.find_library('dl', required : false)
yaml_dep = dependency('yaml-0.1')
gsl_dep = dependency('gsl')

# SUNDIALS ships no pkg-config file on Debian: try its CMake package, then
# plain find_library, and fail with a message that says what to install.
sundials_dep = dependency('SUNDIALS', method : 'cmake',
  modules : ['SUNDIALS::arkode', 'SUNDIALS::nvecserial'],
  required : false)
if not sundials_dep.found()
  arkode_lib = cc.find_library('sundials_arkode', required : false)
  nvec_lib = cc.find_library('sundials_nvecserial', required : false)
  if not (arkode_lib.found() and nvec_lib.found()
          and cc.has_header('arkode/arkode_erkstep.h'))
    error('SUNDIALS ARKODE not found: install the Debian package libsundials-dev')
  endif
  sundials_dep = declare_dependency(dependencies : [arkode_lib, nvec_lib])
endif

# ---- where plugins live ----
plugin_subdir = 'lamsa-1'
plugin_install_dir = get_option('prefix') / get_option('libdir') / plugin_subdir
plugin_build_dir = meson.project_build_root() / 'plugins'
# lamsa's own modules (core/host/module.h: libmatio and libmpi, loaded
# when used), apart from the plugins: that directory is scanned for
# components.  In the build tree they sit beside the lamsa executable.
module_install_dir = get_option('prefix') / get_option('libdir') / 'lamsa' / 'modules'

inc = include_directories('include')
core_inc = include_directories('include', 'core')

subdir('plugins')
# The example plugins (examples/*, each also a standalone project built
# against an installed lamsa), installed beside the built-ins for users of
# an installed lamsa who build nothing themselves.
if get_option('examples')
  foreach name, src : {'q10_muscle' : 'examples/q10-muscle/q10_muscle.c',
                       'soft_friction_latch' : 'examples/soft-friction-latch/soft_friction_latch.c'}
    shared_module(name, src, name_prefix : '', include_directories : inc,
      dependencies : m_dep, gnu_symbol_visibility : 'hidden',
      install : true, install_dir : plugin_install_dir)
  endforeach
endif
subdir('core')
subdir('python')
subdir('octave')
if get_option('tests')
  subdir('tests')
  subdir('bench')
endif

install_headers('include/lamsa/plugin.h', 'include/lamsa/lamsa.h', 'include/lamsa/model.h',
  subdir : 'lamsa')
# The plugin SDK's header-only helpers (not part of the binary ABI).
install_headers('include/lamsa/sdk/instance.h', 'include/lamsa/sdk/activation.h',
  'include/lamsa/sdk/hill.h', 'include/lamsa/sdk/friction.h',
  'include/lamsa/sdk/latch_shape.h', subdir : 'lamsa/sdk')

# For third-party plugins: `pkg-config --cflags lamsa-plugin` and
# `pkg-config --variable=plugindir lamsa-plugin` (header-only: a plugin
# links nothing of lamsa).
pkg = import('pkgconfig')
pkg.generate(
  name : 'lamsa-plugin',
  filebase : 'lamsa-plugin',
  description : 'Build lamsa component plugins (ABI 1.2)',
  subdirs : [],
  variables : ['plugindir=${libdir}/' + plugin_subdir])
# For programs embedding the simulator: `pkg-config --cflags --libs lamsa`
# (<lamsa/lamsa.h>, -llamsa: components by name), and `lamsa-model` for
# model files (<lamsa/model.h>, -llamsa-model -llamsa).
pkg.generate(liblamsa,
  name : 'lamsa',
  filebase : 'lamsa',
  description : 'Embed the lamsa LaMSA simulator (C API <lamsa/lamsa.h>)')
# octavedir: the installed MEX functions lamsa_run, lamsa_sweep (octave/).
pkg.generate(liblamsa_model,
  name : 'lamsa-model',
  filebase : 'lamsa-model',
  requires : 'lamsa = ' + meson.project_version(),
  variables : ['octavedir=${prefix}/' + octave_install_dir],
  description : 'Run lamsa model files (C API <lamsa/model.h>)')
install_subdir('docs', install_dir : get_option('datadir') / 'doc' / 'lamsa',
  strip_directory : true)
install_subdir('models', install_dir : get_option('datadir') / 'lamsa' / 'models',
  strip_directory : true)

# `meson test --setup valgrind`: every compiled test under memcheck, leaks
# are errors (tests that are shell or Python scripts, suite 'script', would
# only check the interpreter, so they are left out; so is the fuzzer's
# corpus replay, suite 'fuzz', which has its own sanitizers and time limits).
add_test_setup('valgrind',
  exe_wrapper : ['valgrind', '--error-exitcode=99', '--leak-check=full',
                 '--errors-for-leak-kinds=definite', '--quiet'],
  exclude_suites : ['script', 'fuzz'],
  timeout_multiplier : 20)

# `meson test --setup asan`, in a build configured with
#   meson setup build-asan -Db_sanitize=address,undefined -Db_lundef=false
# (b_lundef=false: plugins are shared modules whose sanitizer symbols come
# from the executable that dlopens them).  Every compiled test, with leaks
# and undefined behaviour as errors; suite 'script' is left out as above.
# The executables are themselves sanitized, so no LD_PRELOAD is needed.
add_test_setup('asan',
  env : {
    'ASAN_OPTIONS' : 'detect_leaks=1:abort_on_error=1',
    'UBSAN_OPTIONS' : 'print_stacktrace=1:halt_on_error=1',
  },
  exclude_suites : ['script'],
  timeout_multiplier : 3)
