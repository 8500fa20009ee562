"""granwave's styles in a LAMMPS instance driven from Python.

With Debian's python3-lammps (a LAMMPS without the PLUGIN package):

    from lammps import lammps
    import granwave
    lmp = lammps()
    granwave.register(lmp)          # pair hertz/lattice, fix gear5, ... now exist
    lmp.command("pair_style hertz/lattice")

register() loads granwaveplugin.so (the argument, else $GRANWAVE_PLUGIN,
else build/granwaveplugin.so of this checkout) and calls its C entry point
granwave_register_styles on the instance. LAMMPS's `clear` recreates the
style tables: call register() again after a clear. The plugin must be built
against the LAMMPS that python3-lammps loads (Debian 12's: build/). With a
LAMMPS that has PLUGIN, `lmp.command("plugin load granwaveplugin.so")`
does the same.

The package's other modules are the project's analysis (numpy, no LAMMPS):
granwave.io (the readers of the decks' outputs), granwave.analysis and
granwave.drive (the measures of Secs. III and IV), granwave.figures,
granwave.report and granwave.pipeline (tools/paper), and those of the
commands of tools/ (front, gaps, linear, modes, regime, dispersion, scan,
cli).
"""
import ctypes
import os

# the checkout this package is in (python/granwave/): its inputs/, build/, doc/
ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
_loaded = {}


def plugin_path(path=None):
    """The granwaveplugin.so that register() loads."""
    return os.path.abspath(path or os.environ.get("GRANWAVE_PLUGIN")
                           or os.path.join(ROOT, "build", "granwaveplugin.so"))


def register(lmp, plugin=None):
    """Enter every granwave style into the styles of lammps instance lmp."""
    if not getattr(lmp, "lmp", None):
        raise ValueError("granwave.register: this lammps instance is closed (or was never "
                         "opened); register with an open one")
    path = plugin_path(plugin)
    if path not in _loaded:
        if not os.path.isfile(path):
            raise FileNotFoundError("granwave: no plugin at %s (build granwave, or pass its "
                                    "path or set GRANWAVE_PLUGIN)" % path)
        # global symbols, as LAMMPS's own plugin loader opens plugins
        lib = ctypes.CDLL(path, mode=ctypes.RTLD_GLOBAL)
        lib.granwave_register_styles.argtypes = [ctypes.c_void_p]
        lib.granwave_register_styles.restype = None
        _loaded[path] = lib
    _loaded[path].granwave_register_styles(lmp.lmp)
