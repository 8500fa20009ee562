/* -*- c++ -*- ----------------------------------------------------------
   granwave: one function that hands every granwave style to a LAMMPS
   plugin registration callback. Used by the plugin's lammpsplugin_init and
   by the lmp_granwave launcher, so both offer exactly the same styles.
------------------------------------------------------------------------- */

#ifndef GRANWAVE_REGISTER_H
#define GRANWAVE_REGISTER_H

#include "lammpsplugin_abi.h"

namespace granwave {

// Calls regfunc(&plugin, lmp) once per style; handle is the DSO handle
// (nullptr for styles compiled into the launcher).
void register_styles(void *lmp, void *handle, lammpsplugin_regfunc regfunc);

}    // namespace granwave

#endif
