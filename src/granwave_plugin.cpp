/* ----------------------------------------------------------------------
   granwave: entry point for LAMMPS's `plugin load granwaveplugin.so`
------------------------------------------------------------------------- */

#include "granwave_register.h"

extern "C" void lammpsplugin_init(void *lmp, void *handle, void *regfunc)
{
  granwave::register_styles(lmp, handle, reinterpret_cast<lammpsplugin_regfunc>(regfunc));
}
