/* ----------------------------------------------------------------------
   granwave: fix gear5, fifth-order (six-value) Gear predictor-corrector.

   Positions and velocities live in atom->x and atom->v; the four higher
   derivatives of every component are per-atom state of this fix that
   migrates with the atoms, follows atom sorting and is written to restart
   files, so a run continues exactly where it stopped.
------------------------------------------------------------------------- */

#include "fix_gear5.h"

#include "fix_lookup.h"
#include "gear5_atoms.h"
#include "simd.h"

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "force.h"
#include "group.h"
#include "group_overlap.h"
#include "memory.h"
#include "modify.h"
#include "update.h"

#include <cstring>

using namespace LAMMPS_NS;
using namespace FixConst;

/* ---------------------------------------------------------------------- */

FixGear5::FixGear5(LAMMPS *lmp, int narg, char **arg) :
    Fix(lmp, narg, arg), dimension(domain->dimension),
    nrow((1 + granwave::GEAR5_NHIGH) * domain->dimension), c0(granwave::GEAR5_C0_3_20),
    gravity(nullptr), gvec(nullptr), gravity_unchecked(false), state(nullptr),
    initialised(nullptr), avx2(0)
{
#if defined(GRANWAVE_AVX2)
  avx2 = granwave::use_avx2() ? 1 : 0;
#endif
  time_integrate = 1;
  restart_peratom = 1;
  create_attribute = 1;
  peratom_flag = 1;
  // LAMMPS reads a per-atom array with a stride of size_peratom_cols
  // (atom-style variables, dump thresholds): the output is the whole row
  size_peratom_cols = nrow;
  peratom_freq = 1;
  maxexchange = nrow + 1;

  constrained_bits[0] = constrained_bits[1] = constrained_bits[2] = 0;

  int iarg = 3;
  while (iarg < narg) {
    if (strcmp(arg[iarg], "constrain") == 0) {
      if (iarg + 3 > narg)
        error->all(FLERR, "Illegal fix gear5 command: constrain needs a group and dimensions");
      const int jgroup = group->find(arg[iarg + 1]);
      if (jgroup < 0)
        error->all(FLERR, "Fix gear5 constrain group {} does not exist", arg[iarg + 1]);
      const std::string dims = arg[iarg + 2];
      if (dims != "x" && dims != "y" && dims != "z" && dims != "xy" && dims != "xz" &&
          dims != "yz" && dims != "xyz")
        error->all(FLERR, "Illegal fix gear5 constrain dimensions {}: use x, y, z, xy, xz, yz or xyz",
                   dims);
      if (dimension == 2 && dims.find('z') != std::string::npos)
        error->all(FLERR, "Fix gear5 cannot constrain z for a 2d simulation: z is not integrated");
      for (int d = 0; d < 3; d++)
        if (dims.find("xyz"[d]) != std::string::npos) constrained_bits[d] |= group->bitmask[jgroup];
      iarg += 3;
    } else if (strcmp(arg[iarg], "c0") == 0) {
      if (iarg + 2 > narg) error->all(FLERR, "Illegal fix gear5 command: c0 needs a value");
      if (strcmp(arg[iarg + 1], "3/20") == 0)
        c0 = granwave::GEAR5_C0_3_20;
      else if (strcmp(arg[iarg + 1], "3/16") == 0)
        c0 = granwave::GEAR5_C0_3_16;
      else
        error->all(FLERR, "Illegal fix gear5 c0 {}: use 3/20 or 3/16", arg[iarg + 1]);
      iarg += 2;
    } else if (strcmp(arg[iarg], "gravity") == 0) {
      if (iarg + 2 > narg)
        error->all(FLERR, "Illegal fix gear5 command: gravity needs the ID of a fix gravity");
      id_gravity = arg[iarg + 1];
      iarg += 2;
    } else
      error->all(FLERR, "Illegal fix gear5 command: unknown keyword {}", arg[iarg]);
  }

  FixGear5::grow_arrays(atom->nmax);
  atom->add_callback(Atom::GROW);
  atom->add_callback(Atom::RESTART);
  for (int i = 0; i < atom->nlocal; i++) FixGear5::set_arrays(i);
}

/* ---------------------------------------------------------------------- */

FixGear5::~FixGear5()
{
  atom->delete_callback(id, Atom::GROW);
  atom->delete_callback(id, Atom::RESTART);
  memory->destroy(state);
  memory->destroy(initialised);
}

/* ---------------------------------------------------------------------- */

int FixGear5::setmask()
{
  int mask = 0;
  mask |= INITIAL_INTEGRATE;
  mask |= FINAL_INTEGRATE;
  return mask;
}

/* ---------------------------------------------------------------------- */

void FixGear5::init()
{
  if (utils::strmatch(update->integrate_style, "^respa"))
    error->all(FLERR, "Fix gear5 does not support run_style respa");
  reset_dt();

  // a second integrator of the same atoms moves them twice per step, and
  // LAMMPS only warns
  for (int m = 0; m < modify->nfix; m++) {
    const Fix *other = modify->fix[m];
    if (other == this || !other->time_integrate) continue;
    const bigint n = granwave::group_overlap(lmp, groupbit, other->groupbit);
    if (n > 0)
      error->all(FLERR,
                 "Fix gear5 {}: fix {} {} also integrates {} of its atoms; unfix one of them, or "
                 "give them groups that do not overlap",
                 id, other->id, other->style, n);
  }

  // the prescribers of this run (fix wall/drive) hold their components
  // again from their setup_pre_exchange(), after every fix's init()
  for (int d = 0; d < 3; d++) {
    prescribed_bits[d] = 0;
    held_bits[d] = constrained_bits[d];
  }

  gravity = nullptr;
  gvec = nullptr;
  if (!id_gravity.empty()) {
    const int ifix = modify->find_fix(id_gravity);
    if (ifix < 0) error->all(FLERR, "Fix gear5 gravity fix {} does not exist", id_gravity);
    gravity = modify->fix[ifix];
    if (!utils::strmatch(gravity->style, "^gravity"))
      error->all(FLERR, "Fix gear5 gravity fix {} is a fix {}, not a fix gravity", id_gravity,
                 gravity->style);
    int dim;
    gvec = static_cast<const double *>(gravity->extract("gvec", dim));
  }
}

/* ----------------------------------------------------------------------
   once per run, after the post_force of a step. fix gravity has no query
   for its keyword disable, but its scalar -sum m g.x is computed only by
   the force it applies and stays exactly 0 when it is disabled: the fix
   used here must be disabled (else gravity counts twice), and a disabled
   one that no fix gear5 uses acts on nothing.
------------------------------------------------------------------------- */

void FixGear5::check_gravity()
{
  gravity_unchecked = false;
  for (int m = 0; m < modify->nfix; m++) {
    Fix *fix = modify->fix[m];
    if (!utils::strmatch(fix->style, "^gravity")) continue;
    const bool applies = fix->compute_scalar() != 0.0;
    if (fix == gravity && applies)
      error->all(FLERR,
                 "Fix gear5 gravity {}: fix {} applies its force itself, which would count "
                 "gravity twice; define it with the keyword disable",
                 id_gravity, id_gravity);
    bool used = false;
    for (const FixGear5 *gear5 : granwave::fixes_of<FixGear5>(modify))
      used = used || gear5->gravity == fix;
    int dim;
    const auto g = static_cast<const double *>(fix->extract("gvec", dim));
    const bool field = g && (g[0] != 0.0 || g[1] != 0.0 || g[2] != 0.0);
    if (!applies && !used && field && comm->me == 0)
      error->warning(FLERR,
                     "Fix gear5 {}: fix {} applies no force (keyword disable) and no fix "
                     "gear5 adds its gravity (keyword gravity {})",
                     id, fix->id, fix->id);
  }
}

/* ----------------------------------------------------------------------
   the dt factors are in the coefficients, not in the stored derivatives,
   so a new time step needs nothing else
------------------------------------------------------------------------- */

void FixGear5::reset_dt()
{
  coeffs = granwave::gear5_coeffs(update->dt, c0);
}

/* ----------------------------------------------------------------------
   atoms seen for the first time start from a = f/m and zero higher
   derivatives; the others keep their state, so a new run continues the
   old one. Constrained components are put at rest at every run, unless
   fix wall/drive moves them.
------------------------------------------------------------------------- */

void FixGear5::setup(int /*vflag*/)
{
  gravity_unchecked = true;
  double **v = atom->v;
  int *mask = atom->mask;
  const int nlocal = atom->nlocal;

  for (int i = 0; i < nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;
    if (!initialised[i]) initialise(i);
    for (int d = 0; d < dimension; d++)
      if ((mask[i] & constrained_bits[d]) && !(mask[i] & prescribed_bits[d])) {
        v[i][d] = 0.0;
        for (int order = 2; order <= 5; order++) state[i][column(d, order)] = 0.0;
      }
  }
}

/* ---------------------------------------------------------------------- */

void FixGear5::initialise(int i)
{
  if (dimension == 2)
    granwave::gear5_initialise<2>(sweep(), i);
  else
    granwave::gear5_initialise<3>(sweep(), i);
}

/* ---------------------------------------------------------------------- */

void FixGear5::initial_integrate(int /*vflag*/)
{
  using granwave::Gear5Stage;
  if (dimension == 2)
    pass<2, Gear5Stage::PREDICT>();
  else
    pass<3, Gear5Stage::PREDICT>();
}

/* ---------------------------------------------------------------------- */

void FixGear5::final_integrate()
{
  using granwave::Gear5Stage;
  if (gravity_unchecked) check_gravity();
  if (dimension == 2) {
    if (gravity)
      pass<2, Gear5Stage::CORRECT_GRAVITY>();
    else
      pass<2, Gear5Stage::CORRECT>();
  } else {
    if (gravity)
      pass<3, Gear5Stage::CORRECT_GRAVITY>();
    else
      pass<3, Gear5Stage::CORRECT>();
  }
}

/* ----------------------------------------------------------------------
   the constants of a pass, as a plain struct for gear5_atoms.h
------------------------------------------------------------------------- */

granwave::Gear5Sweep FixGear5::sweep() const
{
  granwave::Gear5Sweep s;
  s.x = atom->x[0];
  s.v = atom->v[0];
  s.f = atom->f[0];
  s.state = state[0];
  s.initialised = initialised;
  s.nrow = nrow;
  s.gbit = groupbit;
  s.mask = atom->mask;
  s.type = atom->type;
  for (int d = 0; d < 3; d++) s.held[d] = held_bits[d];
  s.c = coeffs;
  s.ftm2v = force->ftm2v;
  s.rmass = atom->rmass;
  s.mass = atom->mass;
  s.gravbit = 0;
  for (int d = 0; d < 3; d++) s.g[d] = 0.0;
  if (gravity) {
    for (int d = 0; d < 3; d++) s.g[d] = gvec[d];
    s.gravbit = gravity->groupbit;
  }
  return s;
}

/* ----------------------------------------------------------------------
   one pass over the atoms, the predictor or the corrector (gear5_atoms.h);
   atoms created during the run (create_attribute) start at the predictor.
   In 2d on CPUs with AVX2, two atoms share one vector.
------------------------------------------------------------------------- */

template <int DIM, granwave::Gear5Stage S> void FixGear5::pass()
{
  const granwave::Gear5Sweep s = sweep();
  const int nlocal = atom->nlocal;
  int first = 0;
#if defined(GRANWAVE_AVX2)
  if constexpr (DIM == 2)
    if (avx2) first = granwave::gear5_atom_pairs_2d_avx2(S, s, nlocal);
#endif
  granwave::gear5_atoms<DIM, S>(s, first, nlocal);
}

/* ---------------------------------------------------------------------- */

void FixGear5::hold(int dim, int groupbit)
{
  prescribed_bits[dim] |= groupbit;
  held_bits[dim] = constrained_bits[dim] | prescribed_bits[dim];
}

/* ---------------------------------------------------------------------- */

void FixGear5::prescribe(int i, int dim, double a, double b, double c, double d)
{
  if (!initialised[i]) initialise(i);
  state[i][column(dim, 2)] = a;
  state[i][column(dim, 3)] = b;
  state[i][column(dim, 4)] = c;
  state[i][column(dim, 5)] = d;
}

/* ---------------------------------------------------------------------- */

void FixGear5::reset_history()
{
  for (int i = 0; i < atom->nlocal; i++) initialised[i] = 0;
}

/* ---------------------------------------------------------------------- */

double FixGear5::derivative(int i, int dim, int order) const
{
  return state[i][column(dim, order)];
}

/* ---------------------------------------------------------------------- */

double FixGear5::memory_usage()
{
  return static_cast<double>(atom->nmax) * (nrow * sizeof(double) + sizeof(int));
}

/* ---------------------------------------------------------------------- */

void FixGear5::grow_arrays(int nmax)
{
  memory->grow(state, nmax, nrow, "gear5:state");
  memory->grow(initialised, nmax, "gear5:initialised");
  array_atom = state;
}

/* ---------------------------------------------------------------------- */

void FixGear5::copy_arrays(int i, int j, int /*delflag*/)
{
  memcpy(state[j], state[i], nrow * sizeof(double));
  initialised[j] = initialised[i];
}

/* ---------------------------------------------------------------------- */

void FixGear5::set_arrays(int i)
{
  memset(state[i], 0, nrow * sizeof(double));
  initialised[i] = 0;
}

/* ---------------------------------------------------------------------- */

int FixGear5::pack_exchange(int i, double *buf)
{
  memcpy(buf, state[i], nrow * sizeof(double));
  buf[nrow] = initialised[i];
  return nrow + 1;
}

/* ---------------------------------------------------------------------- */

int FixGear5::unpack_exchange(int nlocal, double *buf)
{
  memcpy(state[nlocal], buf, nrow * sizeof(double));
  initialised[nlocal] = static_cast<int>(buf[nrow]);
  return nrow + 1;
}

/* ----------------------------------------------------------------------
   restart entry: its own length first, as every fix's entry in atom->extra,
   then the layout version, the flag and the row
------------------------------------------------------------------------- */

int FixGear5::pack_restart(int i, double *buf)
{
  buf[0] = nrow + 3;
  buf[1] = RESTART_LAYOUT;
  buf[2] = initialised[i];
  memcpy(buf + 3, state[i], nrow * sizeof(double));
  return nrow + 3;
}

/* ---------------------------------------------------------------------- */

void FixGear5::unpack_restart(int nlocal, int nth)
{
  double **extra = atom->extra;
  int m = 0;
  for (int i = 0; i < nth; i++) m += static_cast<int>(extra[nlocal][m]);
  double *record = &extra[nlocal][m];
  const int length = static_cast<int>(record[0]);
  if (length != nrow + 3 || record[1] != RESTART_LAYOUT)
    error->one(FLERR,
               "Fix gear5 restart record of {} values is not the {}d layout of this version "
               "({} values, layout {}): the restart file was written by another version of "
               "fix gear5",
               length, dimension, nrow + 3, RESTART_LAYOUT);
  initialised[nlocal] = static_cast<int>(record[2]);
  memcpy(state[nlocal], &record[3], nrow * sizeof(double));
}

/* ---------------------------------------------------------------------- */

int FixGear5::size_restart(int /*nlocal*/)
{
  return nrow + 3;
}

/* ---------------------------------------------------------------------- */

int FixGear5::maxsize_restart()
{
  return nrow + 3;
}
