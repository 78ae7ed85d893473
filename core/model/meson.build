# The YAML model-file loader (docs/model-format.md); built into liblamsa.
# Expression parameters are parsed and evaluated with muParser's C API (Debian
# package libmuparser-dev); values with units are converted by UDUNITS-2
# (libudunits2-dev, whose pkg-config file is udunits.pc; elsewhere the
# library is looked for by name).  model_deps is part of core_deps
# (core/meson.build); the engine does not use them.
udunits_dep = dependency('udunits', required : false)
if not udunits_dep.found()
  udunits_dep = cc.find_library('udunits2', has_headers : ['udunits2.h'])
endif
model_deps = [dependency('muparser'), udunits_dep, dependency('threads')]

model_sources = files(
  'evaluator.c',
  'expr_language.c',
  'expr_order.c',
  'expr_prepare.c',
  'expr_syntax.c',
  'expression.c',
  'model.c',
  'system_spec.c',
  'number.c',
  'plugin_choice.c',
  'point.c',
  'ref.c',
  'role_section.c',
  'set_option.c',
  'solver_section.c',
  'source.c',
  'sweep_resolve.c',
  'sweep_names.c',
  'sweep_section.c',
  'toplevel.c',
  'units.c',
  'value.c',
  'ydoc.c',
  'ylimits.c',
)
