/* ----------------------------------------------------------------------
   granwave: the entry points of granwaveplugin.so.

   lammpsplugin_init: for LAMMPS's `plugin load granwaveplugin.so` (a LAMMPS
   with the PLUGIN package, or lmp_granwave).

   granwave_register_styles: for a LAMMPS without PLUGIN driven from
   Python or C (Debian's python3-lammps, a lammps_open() handle): enters
   every granwave style into the instance's style tables, as lmp_granwave
   does for its built-in styles (python/granwave wraps it). `clear`
   recreates those tables: call it again after a clear.
------------------------------------------------------------------------- */

#include "granwave_register.h"
#include "launcher_plugin.h"

extern "C" void lammpsplugin_init(void *lmp, void *handle, void *regfunc)
{
  granwave::register_styles(lmp, handle, reinterpret_cast<lammpsplugin_regfunc>(regfunc));
}

extern "C" void granwave_register_styles(void *lmp)
{
  granwave::register_styles(lmp, nullptr, &granwave::plugin_register);
}
