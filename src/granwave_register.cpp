/* ----------------------------------------------------------------------
   granwave: registration of all styles
------------------------------------------------------------------------- */

#include "granwave_register.h"

#include "compute_contact_local.h"
#include "compute_wave_front.h"
#include "fix_energy_ledger.h"
#include "fix_front_speed.h"
#include "fix_gear5.h"
#include "fix_lattice_bonds.h"
#include "fix_lockin.h"
#include "fix_stability_guard.h"
#include "fix_wall_drive.h"
#include "pair_hertz_lattice.h"

#include "lammps.h"

using namespace LAMMPS_NS;

namespace {

template <class T> void *pair_creator(void *lmp)
{
  return new T(static_cast<LAMMPS *>(lmp));
}

template <class T> void *styled_creator(void *lmp, int narg, char **arg)
{
  return new T(static_cast<LAMMPS *>(lmp), narg, arg);
}

const char *const AUTHOR = "granwave developers";

}    // namespace

void granwave::register_styles(void *lmp, void *handle, lammpsplugin_regfunc regfunc)
{
  const char *version = static_cast<LAMMPS *>(lmp)->version;
  lammpsplugin_t plugin;

  auto add = [&](const char *style, const char *name, const char *info) {
    plugin.version = version;
    plugin.style = style;
    plugin.name = name;
    plugin.info = info;
    plugin.author = AUTHOR;
    plugin.handle = handle;
    (*regfunc)(&plugin, lmp);
  };

  plugin.creator.v2 = &styled_creator<FixGear5>;
  add("fix", "gear5", "granwave fifth-order Gear predictor-corrector with constrained components");

  plugin.creator.v2 = &styled_creator<FixWallDrive>;
  add("fix", "wall/drive", "granwave prescribed step or sine motion of a wall group");

  plugin.creator.v1 = &pair_creator<PairHertzLattice>;
  add("pair", "hertz/lattice", "granwave Hertz contacts with dissipation over a frozen bond topology");

  plugin.creator.v2 = &styled_creator<FixEnergyLedger>;
  add("fix", "energy/ledger", "granwave energy balance: work, dissipation, numerical residual");

  plugin.creator.v2 = &styled_creator<FixStabilityGuard>;
  add("fix", "stability/guard", "granwave time-step advice and guards against a run going bad");

  plugin.creator.v2 = &styled_creator<FixLatticeBonds>;
  add("fix", "LATTICE_BONDS", "granwave internal: frozen bond topology of pair hertz/lattice");

  plugin.creator.v2 = &styled_creator<ComputeWaveFront>;
  add("compute", "wave/front", "granwave per-layer position of the largest total energy");

  plugin.creator.v2 = &styled_creator<FixFrontSpeed>;
  add("fix", "front/speed", "granwave per-layer least-squares velocity of the wave front");

  plugin.creator.v2 = &styled_creator<FixLockin>;
  add("fix", "lockin", "granwave per-atom acceleration amplitude and phase at a drive frequency");

  plugin.creator.v2 = &styled_creator<ComputeContactLocal>;
  add("compute", "contact/local", "granwave per-bond overlap, force and direction of hertz/lattice");
}
