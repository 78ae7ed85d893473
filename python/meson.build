# The Python package `lamsa` (docs/python.md): pure Python over liblamsa and
# liblamsa-model through ctypes, installed where the Python meson runs
# under (Debian's python3) finds packages (site_dir.py).  _config.py records the library
# directory the libraries are installed into, so an installed package finds
# them without LD_LIBRARY_PATH; in the build tree the tests point
# LAMSA_LIBRARY_DIR at core/ instead.
py = import('python').find_installation()
py_site_dir = run_command(py, files('site_dir.py'), get_option('prefix'), py.get_install_dir(),
  check : true).stdout().strip()
py_package_dir = meson.current_source_dir()
# (install_data: meson 1.0's py.install_sources takes no install_dir.)
install_data(files(
    'lamsa/__init__.py',
    'lamsa/_components.py',
    'lamsa/_context.py',
    'lamsa/_errors.py',
    'lamsa/_lib.py',
    'lamsa/_model.py',
    'lamsa/_progress.py',
    'lamsa/_run.py',
    'lamsa/_sweep.py',
    'lamsa/_tables.py',
  ), install_dir : py_site_dir / 'lamsa')
configure_file(input : 'lamsa/_config.py.in', output : '_config.py',
  configuration : {'LIBDIR' : get_option('prefix') / get_option('libdir')},
  install : true, install_dir : py_site_dir / 'lamsa')
