/* ----------------------------------------------------------------------
   granwave: fix gear5, fifth-order (six-value) Gear predictor-corrector.

   Positions and velocities live in atom->x and atom->v; the four higher
   derivatives of every component are per-atom state of this fix that
   migrates with the atoms, follows atom sorting and is written to restart
   files, so a run continues exactly where it stopped.
------------------------------------------------------------------------- */

#include "fix_gear5.h"

#include "atom.h"
#include "domain.h"
#include "error.h"
#include "fix_wall_drive.h"
#include "force.h"
#include "group.h"
#include "memory.h"
#include "modify.h"
#include "simd.h"
#include "update.h"

#include <cstring>

using namespace LAMMPS_NS;
using namespace FixConst;

/* ---------------------------------------------------------------------- */

FixGear5::FixGear5(LAMMPS *lmp, int narg, char **arg) :
    Fix(lmp, narg, arg), dimension(domain->dimension),
    nrow(HIGH + granwave::GEAR5_NHIGH * domain->dimension), c0(granwave::GEAR5_C0_3_20),
    state(nullptr)
{
  time_integrate = 1;
  restart_peratom = 1;
  create_attribute = 1;
  peratom_flag = 1;
  // LAMMPS reads a per-atom array with a stride of size_peratom_cols
  // (atom-style variables, dump thresholds): the output is the whole row
  size_peratom_cols = nrow;
  peratom_freq = 1;
  maxexchange = nrow;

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

  // components moved by fix wall/drive are neither integrated nor put at
  // rest here, whatever the order in which the fixes were defined
  for (int d = 0; d < 3; d++) {
    prescribed_bits[d] = 0;
    for (int m = 0; m < modify->nfix; m++) {
      auto drive = dynamic_cast<FixWallDrive *>(modify->fix[m]);
      if (drive && drive->driven_dim() == d) prescribed_bits[d] |= drive->groupbit;
    }
    held_bits[d] = constrained_bits[d] | prescribed_bits[d];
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
  double **v = atom->v;
  int *mask = atom->mask;
  const int nlocal = atom->nlocal;

  for (int i = 0; i < nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;
    if (state[i][FLAG] == 0.0) initialise(i);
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
  const double fm = force->ftm2v * inverse_mass(i);
  const int *mask = atom->mask;
  double **f = atom->f;
  double *row = state[i];
  for (int d = 0; d < 3; d++) {
    const bool moves = d < dimension && !(mask[i] & held_bits[d]);
    row[d] = moves ? fm * f[i][d] : 0.0;
  }
  row[FLAG] = 1.0;
  for (int m = HIGH; m < nrow; m++) row[m] = 0.0;
}

/* ---------------------------------------------------------------------- */

void FixGear5::initial_integrate(int /*vflag*/)
{
  if (dimension == 2)
    predict<2>();
  else
    predict<3>();
}

/* ---------------------------------------------------------------------- */

void FixGear5::final_integrate()
{
  if (dimension == 2)
    correct<2>();
  else
    correct<3>();
}

/* ----------------------------------------------------------------------
   held components go through the same arithmetic with a zero increment,
   so all components of an atom take one code path; in 2D, x and y are one
   vector of two doubles (SSE2, part of x86-64). Each atom's state is
   copied to local variables and back: the per-atom arrays might alias as
   far as the compiler knows, which would force a reload after every store.
   In a row, x''', x'''', x^(5) follow each other with DIM components each.
------------------------------------------------------------------------- */

namespace {
using granwave::double2;

// an atom's DIM components as N values of type T
template <int DIM> struct Lanes {
  using T = double;
  static constexpr int N = DIM;
};
template <> struct Lanes<2> {
  using T = double2;
  static constexpr int N = 1;
};

template <int DIM> struct State {
  using T = typename Lanes<DIM>::T;
  static constexpr int N = Lanes<DIM>::N;
  static constexpr int W = sizeof(T) / sizeof(double);
  T x[N], v[N], a[N], h[granwave::GEAR5_NHIGH][N];

  static void load(T *dst, const double *src)
  {
    for (int l = 0; l < N; l++) memcpy(&dst[l], src + l * W, sizeof(T));
  }
  static void store(double *dst, const T *src)
  {
    for (int l = 0; l < N; l++) memcpy(dst + l * W, &src[l], sizeof(T));
  }
  State(const double *xi, const double *vi, const double *ai, const double *hi)
  {
    load(x, xi);
    load(v, vi);
    load(a, ai);
    for (int k = 0; k < granwave::GEAR5_NHIGH; k++) load(h[k], hi + DIM * k);
  }
  void store(double *xi, double *vi, double *ai, double *hi) const
  {
    store(xi, x);
    store(vi, v);
    store(ai, a);
    for (int k = 0; k < granwave::GEAR5_NHIGH; k++) store(hi + DIM * k, h[k]);
  }
  // 1 for the components that are integrated, 0 for the held ones
  // (built in registers: a vector load of values just stored one by one
  // would stall on store forwarding)
  static void free_components(int mask, const int *held, T *on)
  {
    auto flag = [&](int d) { return (mask & held[d]) ? 0.0 : 1.0; };
    if constexpr (W == 2)
      on[0] = T{flag(0), flag(1)};
    else
      for (int d = 0; d < DIM; d++) on[d] = flag(d);
  }
};
}    // namespace

template <int DIM> void FixGear5::predict()
{
  using S = State<DIM>;
  double **x = atom->x;
  double **v = atom->v;
  const int *mask = atom->mask;
  const int nlocal = atom->nlocal;
  const granwave::Gear5Coeffs c = coeffs;
  const int gbit = groupbit;
  int held[DIM];
  for (int d = 0; d < DIM; d++) held[d] = held_bits[d];

  for (int i = 0; i < nlocal; i++) {
    if (!(mask[i] & gbit)) continue;
    // atoms created during the run (create_attribute)
    double *row = state[i];
    if (row[FLAG] == 0.0) initialise(i);
    S s(x[i], v[i], row, row + HIGH);
    typename S::T on[S::N];
    S::free_components(mask[i], held, on);
    for (int l = 0; l < S::N; l++)
      granwave::gear5_predict<S::N>(c, s.x[l], s.v[l], s.a[l], &s.h[0][l], on[l]);
    s.store(x[i], v[i], row, row + HIGH);
  }
}

/* ---------------------------------------------------------------------- */

template <int DIM> void FixGear5::correct()
{
  using S = State<DIM>;
  double **x = atom->x;
  double **v = atom->v;
  double **f = atom->f;
  const int *mask = atom->mask;
  const int nlocal = atom->nlocal;
  const double ftm2v = force->ftm2v;
  const granwave::Gear5Coeffs c = coeffs;
  const int gbit = groupbit;
  int held[DIM];
  for (int d = 0; d < DIM; d++) held[d] = held_bits[d];

  for (int i = 0; i < nlocal; i++) {
    if (!(mask[i] & gbit)) continue;
    const double fm = ftm2v * inverse_mass(i);
    double *row = state[i];
    S s(x[i], v[i], row, row + HIGH);
    typename S::T on[S::N], fi[S::N];
    S::free_components(mask[i], held, on);
    S::load(fi, f[i]);
    for (int l = 0; l < S::N; l++)
      granwave::gear5_correct<S::N>(c, fm * fi[l], s.x[l], s.v[l], s.a[l], &s.h[0][l], on[l]);
    s.store(x[i], v[i], row, row + HIGH);
  }
}

/* ---------------------------------------------------------------------- */

void FixGear5::prescribe(int i, int dim, double a, double b, double c, double d)
{
  if (state[i][FLAG] == 0.0) initialise(i);
  state[i][column(dim, 2)] = a;
  state[i][column(dim, 3)] = b;
  state[i][column(dim, 4)] = c;
  state[i][column(dim, 5)] = d;
}

/* ---------------------------------------------------------------------- */

void FixGear5::reset_history()
{
  for (int i = 0; i < atom->nlocal; i++) state[i][FLAG] = 0.0;
}

/* ---------------------------------------------------------------------- */

double FixGear5::derivative(int i, int dim, int order) const
{
  return state[i][column(dim, order)];
}

/* ---------------------------------------------------------------------- */

double FixGear5::memory_usage()
{
  return static_cast<double>(atom->nmax) * nrow * sizeof(double);
}

/* ---------------------------------------------------------------------- */

void FixGear5::grow_arrays(int nmax)
{
  memory->grow(state, nmax, nrow, "gear5:state");
  array_atom = state;
}

/* ---------------------------------------------------------------------- */

void FixGear5::copy_arrays(int i, int j, int /*delflag*/)
{
  memcpy(state[j], state[i], nrow * sizeof(double));
}

/* ---------------------------------------------------------------------- */

void FixGear5::set_arrays(int i)
{
  memset(state[i], 0, nrow * sizeof(double));
}

/* ---------------------------------------------------------------------- */

int FixGear5::pack_exchange(int i, double *buf)
{
  memcpy(buf, state[i], nrow * sizeof(double));
  return nrow;
}

/* ---------------------------------------------------------------------- */

int FixGear5::unpack_exchange(int nlocal, double *buf)
{
  memcpy(state[nlocal], buf, nrow * sizeof(double));
  return nrow;
}

/* ----------------------------------------------------------------------
   restart entry: its own length first, as every fix's entry in atom->extra,
   then the layout version and the row
------------------------------------------------------------------------- */

int FixGear5::pack_restart(int i, double *buf)
{
  buf[0] = nrow + 2;
  buf[1] = RESTART_LAYOUT;
  return 2 + pack_exchange(i, buf + 2);
}

/* ---------------------------------------------------------------------- */

void FixGear5::unpack_restart(int nlocal, int nth)
{
  double **extra = atom->extra;
  int m = 0;
  for (int i = 0; i < nth; i++) m += static_cast<int>(extra[nlocal][m]);
  double *record = &extra[nlocal][m];
  const int length = static_cast<int>(record[0]);
  if (length != nrow + 2 || record[1] != RESTART_LAYOUT)
    error->one(FLERR,
               "Fix gear5 restart record of {} values is not the {}d layout of this version "
               "({} values, layout {}): the restart file was written by another version of "
               "fix gear5",
               length, dimension, nrow + 2, RESTART_LAYOUT);
  unpack_exchange(nlocal, &record[2]);
}

/* ---------------------------------------------------------------------- */

int FixGear5::size_restart(int /*nlocal*/)
{
  return nrow + 2;
}

/* ---------------------------------------------------------------------- */

int FixGear5::maxsize_restart()
{
  return nrow + 2;
}
