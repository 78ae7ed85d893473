# The YAML model-file loader (docs/model-format.md); built into liblamsa.
model_sources = files(
  'model.c',
  'number.c',
  'plugin_choice.c',
  'role_section.c',
  'set_option.c',
  'solver_section.c',
  'source.c',
  'suggest.c',
  'text.c',
  'toplevel.c',
  'value.c',
  'ydoc.c',
)
