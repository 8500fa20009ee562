/* ----------------------------------------------------------------------
   granwave: formatting back ends for LAMMPS's variadic error/log templates.

   The templates in error.h and utils.h forward to these functions with
   fmt::string_view / fmt::format_args of the fmt version granwave compiles
   against. liblammps only has them for its private fmt v7, so the symbols
   are defined here: format with the system fmt, then call the std::string
   entry points that liblammps does export.
------------------------------------------------------------------------- */

#include "error.h"
#include "utils.h"

using namespace LAMMPS_NS;

void Error::_all(const std::string &file, int line, fmt::string_view format,
                 fmt::format_args args)
{
  all(file, line, fmt::vformat(format, args));
}

void Error::_one(const std::string &file, int line, fmt::string_view format,
                 fmt::format_args args)
{
  one(file, line, fmt::vformat(format, args));
}

void Error::_warning(const std::string &file, int line, fmt::string_view format,
                     fmt::format_args args)
{
  warning(file, line, fmt::vformat(format, args));
}

void Error::_message(const std::string &file, int line, fmt::string_view format,
                     fmt::format_args args)
{
  message(file, line, fmt::vformat(format, args));
}

void utils::fmtargs_logmesg(LAMMPS *lmp, fmt::string_view format, fmt::format_args args)
{
  logmesg(lmp, fmt::vformat(format, args));
}
