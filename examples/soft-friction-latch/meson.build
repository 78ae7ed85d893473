# soft_friction_latch, a lamsa plugin built out of tree: it needs only an installed
# lamsa, found through pkg-config (lamsa-plugin.pc: the headers and the
# plugin directory).  Plugins are header-only users of lamsa: they link
# nothing of it.
#   meson setup build && meson compile -C build && meson install -C build
# (PKG_CONFIG_PATH=<prefix>/lib/<arch>/pkgconfig for a lamsa installed
# elsewhere than /usr or /usr/local.)
project('soft-friction-latch', 'c',
  version : '1.0.0',
  license : 'MIT',
  meson_version : '>= 1.0.0',
  default_options : ['c_std=c17', 'warning_level=3', 'buildtype=release'])

lamsa_plugin = dependency('lamsa-plugin')
m_dep = meson.get_compiler('c').find_library('m', required : false)

# Where lamsa looks for its built-in plugins, unless -Dplugindir says else.
plugindir = get_option('plugindir')
if plugindir == ''
  plugindir = lamsa_plugin.get_variable(pkgconfig : 'plugindir')
endif

shared_module('soft_friction_latch', 'soft_friction_latch.c',
  name_prefix : '',                    # soft_friction_latch.so, not libsoft_friction_latch.so
  dependencies : [lamsa_plugin, m_dep],
  gnu_symbol_visibility : 'hidden',    # export only lamsa_plugin_descriptor
  install : true,
  install_dir : plugindir)
