/* ----------------------------------------------------------------------
   granwave: fix gear5's 2d pass with two atoms per AVX2 vector, compiled
   with -mavx2 (CMakeLists.txt) and only called on CPUs that have AVX2.
   Everything it uses from gear5_atoms.h is inlined here, so no AVX2 code
   can stand in for a function the rest of the build also compiles (ctest
   avx2_objects_self_contained checks the object's symbols).
------------------------------------------------------------------------- */

#include "gear5_atoms.h"

namespace {

using granwave::Gear5Stage;
using granwave::Gear5Sweep;

template <Gear5Stage S> int atom_pairs(const Gear5Sweep &sweep, int nlocal)
{
  const Gear5Sweep s = sweep;
  int i = 0;
  for (; i + 1 < nlocal; i += 2) {
    const int two[2] = {i, i + 1};
    const bool in[2] = {granwave::gear5_ready<2, S>(s, i), granwave::gear5_ready<2, S>(s, i + 1)};
    if (in[0] && in[1])
      granwave::gear5_step_atoms<2, 2, S>(s, two);
    else
      for (int p = 0; p < 2; p++)
        if (in[p]) granwave::gear5_step_atoms<2, 1, S>(s, two + p);
  }
  return i;
}

}    // namespace

int granwave::gear5_atom_pairs_2d_avx2(Gear5Stage stage, const Gear5Sweep &sweep, int nlocal)
{
  switch (stage) {
    case Gear5Stage::PREDICT:
      return atom_pairs<Gear5Stage::PREDICT>(sweep, nlocal);
    case Gear5Stage::CORRECT:
      return atom_pairs<Gear5Stage::CORRECT>(sweep, nlocal);
    case Gear5Stage::CORRECT_GRAVITY:
      return atom_pairs<Gear5Stage::CORRECT_GRAVITY>(sweep, nlocal);
  }
  return 0;
}
