/* ----------------------------------------------------------------------
   granwave: registration of all styles
------------------------------------------------------------------------- */

#include "granwave_register.h"

#include "compute_contact_local.h"
#include "compute_linear_modes.h"
#include "compute_linear_response.h"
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
  lammpsplugin_t plugin;
  // the LAMMPS this build was compiled against (CMakeLists.txt): a loader
  // of another version says so, as upstream's plugin loader does
  plugin.version = GRANWAVE_LAMMPS_VERSION_STRING;
  plugin.author = AUTHOR;
  plugin.handle = handle;

  auto add = [&](const char *style, const char *name, const char *info) {
    plugin.style = style;
    plugin.name = name;
    plugin.info = info;
    (*regfunc)(&plugin, lmp);
  };
  // pairs are created from (lmp), fixes and computes from (lmp, narg, arg)
  auto pair = [&](lammpsplugin_factory1 *creator, const char *name, const char *info) {
    plugin.creator.v1 = creator;
    add("pair", name, info);
  };
  auto styled = [&](const char *style, lammpsplugin_factory2 *creator, const char *name,
                    const char *info) {
    plugin.creator.v2 = creator;
    add(style, name, info);
  };

  pair(&pair_creator<PairHertzLattice>, "hertz/lattice",
       "granwave Hertz contacts with dissipation over a frozen bond topology");
  styled("fix", &styled_creator<FixLatticeBonds>, "LATTICE_BONDS",
         "granwave internal: frozen bond topology of pair hertz/lattice");
  styled("fix", &styled_creator<FixGear5>, "gear5",
         "granwave fifth-order Gear predictor-corrector with constrained components");
  styled("fix", &styled_creator<FixWallDrive>, "wall/drive",
         "granwave prescribed step or sine motion of a wall group");
  styled("compute", &styled_creator<ComputeWaveFront>, "wave/front",
         "granwave per-layer position of the largest total energy");
  styled("fix", &styled_creator<FixFrontSpeed>, "front/speed",
         "granwave per-layer least-squares velocity of the wave front");
  styled("fix", &styled_creator<FixLockin>, "lockin",
         "granwave per-atom acceleration amplitude and phase at a drive frequency");
  styled("compute", &styled_creator<ComputeLinearModes>, "linear/modes",
         "granwave normal modes of the frozen lattice near a frequency");
  styled("compute", &styled_creator<ComputeLinearResponse>, "linear/response",
         "granwave frequency-domain response of the frozen lattice to a sine drive");
  styled("compute", &styled_creator<ComputeContactLocal>, "contact/local",
         "granwave per-bond overlap, force and direction of hertz/lattice");
  styled("fix", &styled_creator<FixEnergyLedger>, "energy/ledger",
         "granwave energy balance: work, dissipation, numerical residual");
  styled("fix", &styled_creator<FixStabilityGuard>, "stability/guard",
         "granwave time-step advice and guards against a run going bad");
}
