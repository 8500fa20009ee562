/* ----------------------------------------------------------------------
   granwave launcher: Debian's LAMMPS library plus granwave's styles.

   Accepts every command-line flag of lmp (the LAMMPS constructor parses
   them). Styles are registered through granwave::register_styles, the same
   function the plugin's lammpsplugin_init calls; GRANWAVE_NO_BUILTIN=1
   skips that, leaving `plugin load granwaveplugin.so` to provide them.
------------------------------------------------------------------------- */

#include "granwave_register.h"
#include "plugin.h"

#include "input.h"
#include "lammps.h"

#include <cstdlib>
#include <cstring>
#include <mpi.h>

using namespace LAMMPS_NS;

namespace {

Command *plugin_command_creator(LAMMPS *lmp)
{
  return new Plugin(lmp);
}

bool builtin_disabled()
{
  const char *env = std::getenv("GRANWAVE_NO_BUILTIN");
  return env && std::strcmp(env, "1") == 0;
}

}    // namespace

int main(int argc, char **argv)
{
  MPI_Init(&argc, &argv);

  auto lmp = new LAMMPS(argc, argv, MPI_COMM_WORLD);
  // command_map survives `clear`, so the plugin command stays available
  (*lmp->input->command_map)["plugin"] = &plugin_command_creator;
  if (!builtin_disabled()) granwave::register_styles(lmp, nullptr, &plugin_register);

  lmp->input->file();
  delete lmp;

  MPI_Barrier(MPI_COMM_WORLD);
  MPI_Finalize();
  return 0;
}
