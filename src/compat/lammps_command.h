/* -*- c++ -*- ----------------------------------------------------------
   granwave: LAMMPS's Command interface. Debian 12 does not ship command.h;
   this declaration has the same layout (one pure virtual, no destructor),
   which is what Input::execute_command() relies on when it creates, runs and
   deletes a command found in command_map. A LAMMPS that installs command.h
   (GRANWAVE_LAMMPS_COMMAND_H, CMakeLists.txt) is used as it is.
------------------------------------------------------------------------- */

#ifndef GRANWAVE_LAMMPS_COMMAND_H_INCLUDED
#define GRANWAVE_LAMMPS_COMMAND_H_INCLUDED

#if defined(GRANWAVE_LAMMPS_COMMAND_H)
#include "command.h"
#else
#include "pointers.h"

namespace LAMMPS_NS {

class Command : protected Pointers {
 public:
  Command(class LAMMPS *lmp) : Pointers(lmp) {}
  virtual void command(int, char **) = 0;
};

}    // namespace LAMMPS_NS
#endif

#endif
