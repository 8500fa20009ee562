/* ----------------------------------------------------------------------
   granwave launcher: Debian's LAMMPS library plus granwave's styles.

   Accepts every command-line flag of lmp (the LAMMPS constructor parses
   them). Styles are registered through granwave::register_styles, the same
   function the plugin's lammpsplugin_init calls; GRANWAVE_NO_BUILTIN=1
   skips that, leaving `plugin load granwaveplugin.so` to provide them.

   `clear` recreates LAMMPS's style tables and no hook tells a library user,
   so the launcher reads the top-level input itself, line by line as
   Input::file() does, runs each command with Input::one() and registers
   the styles again whenever the style tables lost them.
------------------------------------------------------------------------- */

#include "granwave_register.h"
#include "plugin.h"

#include "force.h"
#include "input.h"
#include "lammps.h"

#include <cctype>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <mpi.h>
#include <string>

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

void register_builtin(LAMMPS *lmp)
{
  if (!builtin_disabled()) granwave::register_styles(lmp, nullptr, &plugin_register);
}

// A new Force may well sit at the old one's address: ask its table instead.
bool styles_lost(LAMMPS *lmp)
{
  return !builtin_disabled() && lmp->force->pair_map->count("hertz/lattice") == 0;
}

// Next command of the top-level input on rank 0, with LAMMPS's rules: a
// final '&' joins the next line, an odd number of triple quotes continues
// the text after one white-space character (the newline). False at end of
// file.
bool read_command(FILE *in, std::string &command)
{
  command.clear();
  char buf[4096];
  while (in && std::fgets(buf, sizeof(buf), in)) {
    command += buf;
    if (command.back() != '\n') continue;    // longer than buf
    size_t end = command.find_last_not_of(" \t\r\n\f\v");
    if (end != std::string::npos && command[end] == '&') {
      command.erase(end);
      continue;
    }
    size_t triples = 0;
    for (size_t p = command.find("\"\"\""); p != std::string::npos;
         p = command.find("\"\"\"", p + 3))
      ++triples;
    if (triples % 2) {
      command.erase(end + 2);
      continue;
    }
    command.erase(end == std::string::npos ? 0 : end + 1);
    return true;
  }
  return !command.empty();
}

void run_input(LAMMPS *lmp)
{
  int me;
  MPI_Comm_rank(lmp->world, &me);
  std::string command;
  while (true) {
    // lmp->infile follows jump; include reads its file with Input::file()
    int n = (me == 0 && read_command(lmp->infile, command)) ? command.size() + 1 : 0;
    MPI_Bcast(&n, 1, MPI_INT, 0, lmp->world);
    if (n == 0) break;
    command.resize(n - 1);
    MPI_Bcast(&command[0], n - 1, MPI_CHAR, 0, lmp->world);
    lmp->input->one(command);
    if (styles_lost(lmp)) register_builtin(lmp);
  }
  // at end of file: Input::file() reports a jump to a label never found
  lmp->input->file();
}

}    // namespace

int main(int argc, char **argv)
{
  MPI_Init(&argc, &argv);

  auto lmp = new LAMMPS(argc, argv, MPI_COMM_WORLD);
  // command_map survives `clear`, so the plugin command stays available
  (*lmp->input->command_map)["plugin"] = &plugin_command_creator;
  register_builtin(lmp);

  run_input(lmp);
  delete lmp;

  MPI_Barrier(MPI_COMM_WORLD);
  MPI_Finalize();
  return 0;
}
