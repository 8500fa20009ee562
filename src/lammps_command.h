/* -*- c++ -*- ----------------------------------------------------------
   granwave: LAMMPS's Command interface. Debian does not ship command.h;
   this declaration has the same layout (one pure virtual, no destructor),
   which is what Input::execute_command() relies on when it creates, runs and
   deletes a command found in command_map.
------------------------------------------------------------------------- */

#ifndef GRANWAVE_LAMMPS_COMMAND_H
#define GRANWAVE_LAMMPS_COMMAND_H

#include "pointers.h"

namespace LAMMPS_NS {

class Command : protected Pointers {
 public:
  Command(class LAMMPS *lmp) : Pointers(lmp) {}
  virtual void command(int, char **) = 0;
};

}    // namespace LAMMPS_NS

#endif
