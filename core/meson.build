subdir('model')

liblamsa_sources = files(
  'diag.c',
  'host/registry.c',
  'host/search_path.c',
  'system/system.c',
  'solver/integrator_arkode.c',
  'solver/roots.c',
  'solver/phase.c',
  'solver/loading.c',
  'solver/unlatching.c',
  'solver/actuation.c',
  'solver/lamsa.c',
  'solver/direct.c',
  'solver/report.c',
  'solver/metrics.c',
  'output/json.c',
  'output/table.c',
  'output/csv.c',
) + model_sources

liblamsa = shared_library('lamsa', liblamsa_sources,
  include_directories : core_inc,
  dependencies : [m_dep, dl_dep, yaml_dep, gsl_dep, sundials_dep],
  c_args : [
    '-DLAMSA_PLUGIN_INSTALL_DIR="' + plugin_install_dir + '"',
    '-DLAMSA_PLUGIN_BUILD_DIR="' + plugin_build_dir + '"',
    '-DLAMSA_BUILD_CORE_DIR="' + meson.current_build_dir() + '"',
    '-DLAMSA_VERSION="' + meson.project_version() + '"',
  ],
  version : meson.project_version(),
  install : true)

liblamsa_dep = declare_dependency(link_with : liblamsa,
  include_directories : core_inc,
  dependencies : [m_dep, gsl_dep, sundials_dep])

lamsa_exe = executable('lamsa', 'cli/main.c',
  dependencies : liblamsa_dep,
  c_args : ['-DLAMSA_VERSION="' + meson.project_version() + '"'],
  install : true)
