/* -*- c++ -*- ----------------------------------------------------------
   granwave launcher: the `plugin` command with upstream LAMMPS's syntax
   (plugin load FILE ..., plugin list), for Debian's LAMMPS which is built
   without the PLUGIN package.
------------------------------------------------------------------------- */

#ifndef GRANWAVE_PLUGIN_H
#define GRANWAVE_PLUGIN_H

#include "lammps_command.h"
#include "lammpsplugin_abi.h"

namespace LAMMPS_NS {

class Plugin : public Command {
 public:
  Plugin(class LAMMPS *lmp) : Command(lmp) {}
  void command(int, char **) override;
};

// Registration callback with the lammpsplugin_regfunc signature: enters one
// style into the style tables of the LAMMPS instance ptr.
void plugin_register(lammpsplugin_t *plugin, void *ptr);

// dlopen FILE and call its lammpsplugin_init with plugin_register.
void plugin_load(const char *file, LAMMPS *lmp);

}    // namespace LAMMPS_NS

#endif
