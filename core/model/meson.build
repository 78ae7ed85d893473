# The YAML model-file loader (docs/model-format.md); built into liblamsa.
# Expression parameters are parsed and evaluated with muParser's C API (Debian
# package libmuparser-dev); model_deps is part of core_deps (core/meson.build).
model_deps = [dependency('muparser'), dependency('threads')]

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
  'value.c',
  'ydoc.c',
  'ylimits.c',
)
