/* -*- c++ -*- ----------------------------------------------------------
   granwave: adapter between Debian 12's LAMMPS headers and the system fmt.

   Debian's liblammps (29 Sep 2021) compiles its own fmt v7 into the library
   but ships no fmt headers; its utils.h and error.h include "fmt/format.h"
   and call fmt::make_args_checked, which fmt 9 no longer has. This header is
   force-included (see CMakeLists.txt) so that name exists before any LAMMPS
   header is parsed. The formatting back ends that the templates call
   (Error::_all and friends) are provided in lammps_fmt_compat.cpp, so styles
   can use LAMMPS's usual error->all(FLERR, "... {}", value) idiom.
------------------------------------------------------------------------- */

#ifndef GRANWAVE_LAMMPS_FMT_COMPAT_H
#define GRANWAVE_LAMMPS_FMT_COMPAT_H

#ifdef __cplusplus
#include <fmt/format.h>

namespace fmt {
template <typename... Args, typename S>
inline auto make_args_checked(const S &, const std::remove_reference_t<Args> &...args)
{
  return fmt::make_format_args(args...);
}
}    // namespace fmt
#endif

#endif
