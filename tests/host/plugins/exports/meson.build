# Test plugins of the exported-symbols check (check_exports.sh), in a
# directory of their own so no registry test loads them:
#   baseline      a minimal well-built plugin: what the toolchain alone puts
#                 into a module (the check's reference)
#   extra_export  default visibility: exports a helper and a global
#   links_lamsa   links the shared liblamsa (a NEEDED entry)
#   constructor   a constructor and a writable static
# The check must pass on baseline and fail on each of the others.
exports_cases = {
  'baseline' : {'vis' : 'hidden', 'deps' : []},
  'extra_export' : {'vis' : '', 'deps' : []},
  'links_lamsa' : {'vis' : 'hidden', 'deps' : [liblamsa_public_dep]},
  'constructor' : {'vis' : 'hidden', 'deps' : []},
}
exports_modules = {}
foreach name, how : exports_cases
  exports_modules += {name : shared_module(name, name + '.c',
    name_prefix : '',
    include_directories : [inc, include_directories('../../../plugins/broken')],
    dependencies : how['deps'],
    gnu_symbol_visibility : how['vis'])}
endforeach
