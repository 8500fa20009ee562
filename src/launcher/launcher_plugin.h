/* -*- c++ -*- ----------------------------------------------------------
   granwave launcher: the `plugin` command with upstream LAMMPS's syntax
   and behaviour (plugin load FILE ..., unload STYLE NAME, clear, list),
   for Debian's LAMMPS which is built without the PLUGIN package. In
   namespace granwave: a LAMMPS with PLUGIN has LAMMPS_NS::Plugin,
   plugin_load, plugin_register and plugin_clear of its own, which these
   must not interpose.
------------------------------------------------------------------------- */

#ifndef GRANWAVE_LAUNCHER_PLUGIN_H
#define GRANWAVE_LAUNCHER_PLUGIN_H

#include "lammps_command.h"
#include "lammpsplugin_abi.h"

namespace granwave {

class PluginCommand : public LAMMPS_NS::Command {
 public:
  PluginCommand(LAMMPS_NS::LAMMPS *lmp) : Command(lmp) {}
  void command(int, char **) override;
};

// Registration callback with the lammpsplugin_regfunc signature: enters one
// style into the style tables of the LAMMPS instance ptr.
void plugin_register(lammpsplugin_t *plugin, void *ptr);

// dlopen FILE and call its lammpsplugin_init with plugin_register; 0 (and
// a message) if FILE cannot be opened or has no lammpsplugin_init.
int plugin_load(const char *file, LAMMPS_NS::LAMMPS *lmp);

// unload every style loaded from a plugin (plugin clear)
void plugin_clear(LAMMPS_NS::LAMMPS *lmp);

// after the `clear` command: its style tables are new and its instances
// gone, so the plugins' styles are no longer loaded (as upstream's clear
// unloads them); their files are closed
void plugin_forget(LAMMPS_NS::LAMMPS *lmp);

}    // namespace granwave

#endif
