subdir('model')

# The sources of each layer (scripts/check_layers.py draws the picture).
base_sources = files(
  'base/diag.c',
  'base/ident.c',
  'base/text.c',
  'base/suggest.c',
  'base/names.c',
  'base/json_string.c',
  'base/param_check.c',
)
host_sources = files(
  'host/registry.c',
  'host/search_path.c',
  'host/module.c',
  'host/trust.c',
  'host/dlopen_fd.c',
  'host/choose.c',
  'host/param_names.c',
)
system_sources = files(
  'system/system.c',
)
solver_sources = files(
  'solver/integrator.c',
  'solver/integrator_arkode.c',
  'solver/integrator_dopri5.c',
  'solver/extrema.c',
  'solver/roots.c',
  'solver/contact_law.c',
  'solver/phase.c',
  'solver/budget.c',
  'solver/loading.c',
  'solver/motor_hold.c',
  'solver/unlatching.c',
  'solver/actuation.c',
  'solver/lamsa.c',
  'solver/direct.c',
  'solver/report.c',
  'solver/properties.c',
  'solver/metrics.c',
  'solver/settings.c',
)
output_sources = files(
  'output/json.c',
  'output/provenance.c',
  'output/table.c',
  'output/csv.c',
  'output/atomic_file.c',
  'output/describe.c',
  'output/mat_file.c',
  'output/mat_result.c',
  'output/sample_spool.c',
)
sweep_sources = files(
  'sweep/sweep_columns.c',
  'sweep/sweep_csv.c',
  'sweep/sweep_mat.c',
  'sweep/sweep_record.c',
  'sweep/sweep_point.c',
  'sweep/direct_reuse.c',
  'sweep/sweep_loop.c',
  'sweep/isolate.c',
  'sweep/sweep_isolated.c',
  'sweep/isolated_run.c',
  'sweep/progress.c',
  'sweep/resume.c',
  'sweep/sweep_file.c',
  'sweep/sweep_merge.c',
  'sweep/mpi_launch.c',
)
sensitivity_sources = files(
  'sensitivity/sensitivity.c',
  'sensitivity/report.c',
)
plot_sources = files(
  'plot/csv_table.c',
  'plot/metric_names.c',
  'plot/gp_text.c',
  'plot/run_plot.c',
  'plot/json_read.c',
  'plot/sweep_grid.c',
  'plot/sweep_layout.c',
  'plot/line_script.c',
  'plot/map_script.c',
  'plot/contour.c',
  'plot/gnuplot.c',
)
liblamsa_sources = (base_sources + host_sources + system_sources + solver_sources
  + model_sources + output_sources + sweep_sources + sensitivity_sources + plot_sources)

# The build's settings, in one generated header (lamsa_config.h in the
# build tree's core/): version and where plugins and modules live.
lamsa_config = configuration_data()
lamsa_config.set_quoted('LAMSA_VERSION', meson.project_version())
lamsa_config.set_quoted('LAMSA_PLUGIN_INSTALL_DIR', plugin_install_dir)
lamsa_config.set_quoted('LAMSA_PLUGIN_BUILD_DIR', plugin_build_dir)
lamsa_config.set_quoted('LAMSA_BUILD_CORE_DIR', meson.current_build_dir())
lamsa_config.set_quoted('LAMSA_MODULE_INSTALL_DIR', module_install_dir)
lamsa_config.set_quoted('LAMSA_MODULE_BUILD_DIR', meson.current_build_dir())
configure_file(output : 'lamsa_config.h', configuration : lamsa_config)
core_args = []
threads_dep = dependency('threads') # a context's messages are locked; the sweep's threads
# Everything the layers use together (the fuzzer compiles them in one).
core_deps = [m_dep, dl_dep, yaml_dep, gsl_dep, sundials_dep, threads_dep] + model_deps

# One static library per layer, each linked to the layers below it only:
# the engine (base, host, system, solver, and the C API over them) knows
# no YAML, OpenMP or gnuplot.  The engine's symbols keep default
# visibility so that liblamsa can export them to liblamsa-model (its
# version script decides what is exported); the applications' are hidden.
engine_options = {'include_directories' : core_inc, 'c_args' : core_args, 'pic' : true}
layer_options = engine_options + {'gnu_symbol_visibility' : 'hidden'}
lamsa_base = static_library('lamsa_base', base_sources, kwargs : engine_options)
lamsa_host = static_library('lamsa_host', host_sources, link_with : lamsa_base,
  dependencies : [dl_dep], kwargs : engine_options)
lamsa_system = static_library('lamsa_system', system_sources, link_with : lamsa_host,
  dependencies : [m_dep], kwargs : engine_options)
lamsa_solver = static_library('lamsa_solver', solver_sources, link_with : lamsa_system,
  dependencies : [m_dep, gsl_dep, sundials_dep], kwargs : engine_options)
lamsa_api = static_library('lamsa_api', 'api/context.c', 'api/simulation.c', 'api/run.c',
  'api/components.c',
  link_with : lamsa_solver, dependencies : [m_dep, threads_dep], kwargs : engine_options)
engine_dep = declare_dependency(link_with : [lamsa_solver, lamsa_system, lamsa_host, lamsa_base],
  include_directories : core_inc, dependencies : [m_dep, dl_dep, gsl_dep, sundials_dep])

# The applications: model files, then outputs, then the commands' parts.
lamsa_model = static_library('lamsa_model', model_sources,
  dependencies : [engine_dep, yaml_dep] + model_deps, kwargs : layer_options)
model_dep = declare_dependency(link_with : lamsa_model,
  dependencies : [engine_dep, yaml_dep] + model_deps)
lamsa_output = static_library('lamsa_output', output_sources,
  dependencies : [model_dep], kwargs : layer_options)
output_dep = declare_dependency(link_with : lamsa_output, dependencies : [model_dep])
# MPI (meson option mpi) for `mpirun lamsa sweep`: the sweep layer alone
# calls it; a build without it has sweep_mpi_none.c's answers.
mpi_dep = dependency('mpi', language : 'c', required : get_option('mpi'))
sweep_sources += files(mpi_dep.found() ? 'sweep/sweep_mpi.c' : 'sweep/sweep_mpi_none.c')
lamsa_sweep = static_library('lamsa_sweep', sweep_sources,
  dependencies : [output_dep, threads_dep], kwargs : layer_options)

# lamsa's own modules (host/module.h): libmatio for .mat files (Debian
# libmatio-dev) and libmpi, each linked into a module that the output or
# sweep layer loads when a command needs it, never into lamsa or the
# shared libraries (tests/api/check_needed.sh).  Each holds its source
# file alone and exports its table's function alone.
module_options = {'include_directories' : core_inc, 'gnu_symbol_visibility' : 'hidden',
  'name_prefix' : '', 'name_suffix' : 'so', 'install' : true, 'install_dir' : module_install_dir}
matio_dep = dependency('matio')
mat_module = shared_module('lamsa-mat', 'output/mat_module.c', dependencies : matio_dep,
  kwargs : module_options)
lamsa_modules = [mat_module]
if mpi_dep.found()
  lamsa_modules += shared_module('lamsa-mpi', 'sweep/mpi_module.c', dependencies : mpi_dep,
    kwargs : module_options)
endif
lamsa_sensitivity = static_library('lamsa_sensitivity', sensitivity_sources,
  dependencies : output_dep, kwargs : layer_options)
lamsa_plot = static_library('lamsa_plot', plot_sources, dependencies : output_dep,
  kwargs : layer_options)

# The installed shared libraries.  liblamsa, the engine: the public API of
# <lamsa/lamsa.h> (api/) over base, host, system and solver; its version
# script exports lamsa_* (LAMSA_1) and, for liblamsa-model alone, the
# engine's lsa_* (LAMSA_PRIVATE: no stability promise, same version only).
# -Bsymbolic-functions keeps the engine's calls to itself direct.
liblamsa_map = meson.current_source_dir() / 'liblamsa.map'
liblamsa = shared_library('lamsa',
  link_whole : [lamsa_api, lamsa_solver, lamsa_system, lamsa_host, lamsa_base],
  link_args : ['-Wl,--version-script=' + liblamsa_map, '-Wl,-Bsymbolic-functions'],
  link_depends : files('liblamsa.map'),
  dependencies : [m_dep, dl_dep, gsl_dep, sundials_dep, threads_dep],
  version : meson.project_version(),
  install : true)

# liblamsa-model: model files, <lamsa/model.h>, over the shared liblamsa
# (no copy of the engine: the model layer's objects call liblamsa's).
liblamsa_model_map = meson.current_source_dir() / 'liblamsa-model.map'
liblamsa_model = shared_library('lamsa-model', 'model/model_api.c', 'model/sweep_api.c',
  objects : lamsa_model.extract_all_objects(recursive : false),
  include_directories : core_inc,
  link_with : liblamsa,
  link_args : ['-Wl,--version-script=' + liblamsa_model_map],
  link_depends : files('liblamsa-model.map'),
  dependencies : [m_dep, yaml_dep] + model_deps,
  c_args : core_args,
  gnu_symbol_visibility : 'hidden',
  version : meson.project_version(),
  install : true)

# The CLI, tests and benchmark use every layer's internal interfaces.
liblamsa_dep = declare_dependency(link_with : [lamsa_sweep, lamsa_sensitivity, lamsa_plot],
  dependencies : [output_dep, threads_dep])

# Users of the public API (tests/api) link the shared libraries.
liblamsa_public_dep = declare_dependency(link_with : liblamsa,
  include_directories : inc)
liblamsa_model_public_dep = declare_dependency(link_with : [liblamsa_model, liblamsa],
  include_directories : inc)

# `lamsa new-plugin`'s templates, compiled in (tests/scaffold builds and
# runs them as they are).
scaffold_template_files = files(
  'scaffold/templates/meson.build', 'scaffold/templates/meson_options.txt',
  'scaffold/templates/README.md', 'scaffold/templates/gitignore',
  'scaffold/templates/harness.h',
  'scaffold/templates/my_motor.c', 'scaffold/templates/my_motor.yaml',
  'scaffold/templates/test_my_motor.c',
  'scaffold/templates/my_spring.c', 'scaffold/templates/my_spring.yaml',
  'scaffold/templates/test_my_spring.c',
  'scaffold/templates/my_latch.c', 'scaffold/templates/my_latch.yaml',
  'scaffold/templates/test_my_latch.c',
  'scaffold/templates/my_load.c', 'scaffold/templates/my_load.yaml',
  'scaffold/templates/test_my_load.c')
scaffold_templates_c = custom_target('scaffold_templates',
  input : ['scaffold/embed.py'] + scaffold_template_files,
  output : 'scaffold_templates.c',
  command : [find_program('python3'), '@INPUT0@', '@OUTPUT@', scaffold_template_files])

lamsa_exe = executable('lamsa', 'cli/main.c', 'cli/cli_common.c', 'cli/stdout_stream.c',
  'cli/cmd_sweep.c', 'cli/cmd_sensitivity.c', 'cli/cmd_plot.c', 'cli/cmd_plugins.c',
  'cli/cmd_new_plugin.c', 'scaffold/scaffold.c', scaffold_templates_c,
  dependencies : liblamsa_dep,
  install : true)

# `ninja components-doc` regenerates docs/components.md from the built-in
# plugins' parameter tables (tests/cli checks it is current).
run_target('components-doc',
  command : ['sh', '-c', 'LAMSA_BUILTIN_PLUGIN_DIR= LAMSA_PLUGIN_PATH="$1" "$2" describe --markdown > "$3"',
             'sh', plugin_build_dir, lamsa_exe, meson.project_source_root() / 'docs' / 'components.md'],
  depends : plugin_modules)

# The layers' direction (scripts/check_layers.py): an include of a higher
# layer's header stops the build.
custom_target('layer_check',
  input : meson.project_source_root() / 'scripts' / 'check_layers.py',
  output : 'layers.ok',
  command : [find_program('python3'), '@INPUT@', meson.current_source_dir(), '@OUTPUT@'],
  build_by_default : true,
  build_always_stale : true)
