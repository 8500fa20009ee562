/* ----------------------------------------------------------------------
   granwave: fix gear5, fifth-order (six-value) Gear predictor-corrector.

   Positions and velocities live in atom->x and atom->v; the four higher
   derivatives of every component are per-atom state of this fix that
   migrates with the atoms, follows atom sorting and is written to restart
   files, so a run continues exactly where it stopped.
------------------------------------------------------------------------- */

#include "fix_gear5.h"

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "force.h"
#include "group.h"
#include "group_overlap.h"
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
    for (int k = 0; k < modify->nfix && !used; k++) {
      auto gear5 = dynamic_cast<FixGear5 *>(modify->fix[k]);
      used = gear5 && gear5->gravity == fix;
    }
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
  const double m = atom->rmass ? atom->rmass[i] : atom->mass[atom->type[i]];
  const double fm = force->ftm2v * (1.0 / m);
  const int *mask = atom->mask;
  double **f = atom->f;
  const double *g = gravity && (mask[i] & gravity->groupbit) ? gvec : nullptr;
  double *row = state[i];
  for (int d = 0; d < dimension; d++) {
    const bool moves = !(mask[i] & held_bits[d]);
    row[d] = moves ? fm * (g ? f[i][d] + m * g[d] : f[i][d]) : 0.0;
  }
  for (int k = dimension; k < nrow; k++) row[k] = 0.0;
  initialised[i] = 1;
}

/* ---------------------------------------------------------------------- */

void FixGear5::initial_integrate(int /*vflag*/)
{
  if (dimension == 2)
    pass<2, PREDICT>();
  else
    pass<3, PREDICT>();
}

/* ---------------------------------------------------------------------- */

void FixGear5::final_integrate()
{
  if (gravity_unchecked) check_gravity();
  if (dimension == 2) {
    if (gravity)
      pass<2, CORRECT_GRAVITY>();
    else
      pass<2, CORRECT>();
  } else {
    if (gravity)
      pass<3, CORRECT_GRAVITY>();
    else
      pass<3, CORRECT>();
  }
}

/* ----------------------------------------------------------------------
   held components go through the same arithmetic with a zero increment,
   so all components of an atom take one code path. In 2D, x and y are one
   vector of two doubles (SSE2, part of x86-64) and, on CPUs with AVX2,
   two atoms share one vector of four: the same operations lane by lane,
   so the same results. Each atom's state is copied to local variables and
   back, and the loop reads its constants from a local Sweep: the per-atom
   arrays might alias anything else as far as the compiler knows, which
   would force a reload after every store. In a row, a, x''', x'''', x^(5)
   follow each other with DIM components each.
------------------------------------------------------------------------- */

namespace {
using granwave::double2;
using granwave::double4;
// lane masks of double4 comparisons, and integer lanes of the same width
typedef long long int64x4 __attribute__((vector_size(4 * sizeof(long long))));

// P atoms of DIM components as N values of type T per derivative
template <int DIM, int P> struct Pack;
template <> struct Pack<3, 1> {
  using T = double;
  static constexpr int N = 3;
  static void load(T *dst, const double *const *row, int col)
  {
    for (int l = 0; l < N; l++) dst[l] = row[0][col + l];
  }
  static void store(double *const *row, int col, const T *src)
  {
    for (int l = 0; l < N; l++) row[0][col + l] = src[l];
  }
  template <class F> static void lanes(F value, T *dst)
  {
    for (int l = 0; l < N; l++) dst[l] = value(0, l);
  }
};
template <> struct Pack<2, 1> {
  using T = double2;
  static constexpr int N = 1;
  static void load(T *dst, const double *const *row, int col)
  {
    memcpy(dst, row[0] + col, sizeof(T));
  }
  static void store(double *const *row, int col, const T *src)
  {
    memcpy(row[0] + col, src, sizeof(T));
  }
  template <class F> static void lanes(F value, T *dst) { dst[0] = T{value(0, 0), value(0, 1)}; }
};
template <> struct Pack<2, 2> {
  using T = double4;
  static constexpr int N = 1;
  static void load(T *dst, const double *const *row, int col)
  {
    // (concatenating halves, not building lanes one by one: one 16-byte
    // load and one insert per atom pair instead of split 8-byte loads)
    double2 a, b;
    memcpy(&a, row[0] + col, sizeof(a));
    memcpy(&b, row[1] + col, sizeof(b));
    dst[0] = __builtin_shufflevector(a, b, 0, 1, 2, 3);
  }
  static void store(double *const *row, int col, const T *src)
  {
    const double2 a = __builtin_shufflevector(src[0], src[0], 0, 1);
    const double2 b = __builtin_shufflevector(src[0], src[0], 2, 3);
    memcpy(row[0] + col, &a, sizeof(a));
    memcpy(row[1] + col, &b, sizeof(b));
  }
  template <class F> static void lanes(F value, T *dst)
  {
    dst[0] = T{value(0, 0), value(0, 1), value(1, 0), value(1, 1)};
  }
};

// 1 for the components that are integrated, 0 for the held ones (built in
// registers: a vector load of values just stored one by one would stall
// on store forwarding)
template <int DIM, int P>
inline void free_components(const int *mask, const int *held, const int *atom,
                            typename Pack<DIM, P>::T *on)
{
  Pack<DIM, P>::lanes([&](int p, int d) { return (mask[atom[p]] & held[d]) ? 0.0 : 1.0; }, on);
}

// the same for an atom pair in one AVX2 vector, as integer vector
// operations (called only from the target("avx2") pass): the bits of 1.0
// where no held bit is set
template <>
inline void free_components<2, 2>(const int *mask, const int *held, const int *atom, double4 *on)
{
  const int64x4 bits = {mask[atom[0]], mask[atom[0]], mask[atom[1]], mask[atom[1]]};
  const int64x4 held_bits = {held[0], held[1], held[0], held[1]};
  const int64x4 one = (int64x4) (double4{} + 1.0);
  on[0] = (double4) (((bits & held_bits) == 0) & one);
}

// the weight m g of P atoms of mass m where they are in the group of
// fix gravity (bit), else 0
template <int DIM, int P>
inline void weights(const int *mask, int bit, const int *atom, const double *m, const double *g,
                    typename Pack<DIM, P>::T *weight)
{
  Pack<DIM, P>::lanes([&](int p, int d) { return (mask[atom[p]] & bit) ? m[p] * g[d] : 0.0; },
                      weight);
}

template <>
inline void weights<2, 2>(const int *mask, int bit, const int *atom, const double *m,
                          const double *g, double4 *weight)
{
  const int64x4 bits = {mask[atom[0]], mask[atom[0]], mask[atom[1]], mask[atom[1]]};
  const double4 mg = double4{m[0], m[0], m[1], m[1]} * double4{g[0], g[1], g[0], g[1]};
  weight[0] = (double4) ((int64x4) mg & ((bits & bit) != 0));
}
}    // namespace

struct FixGear5::Sweep {
  double *x, *v;
  const double *f;
  double *state;
  const int *initialised;
  int nrow, gbit;
  const int *mask, *type;
  int held[3];
  granwave::Gear5Coeffs c;
  double ftm2v;
  const double *rmass, *mass;
  double g[3];    // CORRECT_GRAVITY: the acceleration of fix gravity, on group gravbit
  int gravbit;
};

// one step of the predictor or the corrector for P atoms: the state is
// loaded, advanced by the Gear kernel and stored back. The weight m g is
// added to f as fix gravity adds it, so a_new has the same bits.
template <int DIM, int P, FixGear5::Stage S>
__attribute__((always_inline)) inline void FixGear5::step_atoms(const Sweep &s, const int *atom)
{
  using K = Pack<DIM, P>;
  using T = typename K::T;
  constexpr int N = K::N;
  double *xr[P], *vr[P], *row[P];
  const double *fr[P];    // corrector only: the force and the mass
  double m[P];
  for (int p = 0; p < P; p++) {
    const int i = atom[p];
    xr[p] = s.x + 3 * i;
    vr[p] = s.v + 3 * i;
    row[p] = s.state + s.nrow * i;
    if constexpr (S != PREDICT) {
      fr[p] = s.f + 3 * i;
      m[p] = s.rmass ? s.rmass[i] : s.mass[s.type[i]];
    }
  }
  T x[N], v[N], a[N], h[granwave::GEAR5_NHIGH][N], on[N], f[N], mv[N];
  K::load(x, xr, 0);
  K::load(v, vr, 0);
  K::load(a, row, 0);
  for (int k = 0; k < granwave::GEAR5_NHIGH; k++) K::load(h[k], row, DIM * (k + 1));
  if constexpr (S != PREDICT) {
    K::load(f, fr, 0);
    K::lanes([&](int p, int) { return m[p]; }, mv);
  }
  if constexpr (S == CORRECT_GRAVITY) {
    T weight[N];
    weights<DIM, P>(s.mask, s.gravbit, atom, m, s.g, weight);
    for (int l = 0; l < N; l++) f[l] += weight[l];
  }
  free_components<DIM, P>(s.mask, s.held, atom, on);
  if constexpr (S == PREDICT) {
    for (int l = 0; l < N; l++)
      granwave::gear5_predict<N>(s.c, x[l], v[l], a[l], &h[0][l], on[l]);
  } else {
    // one packed division serves the atoms of a vector
    for (int l = 0; l < N; l++)
      granwave::gear5_correct<N>(s.c, (s.ftm2v * (1.0 / mv[l])) * f[l], x[l], v[l], a[l],
                                 &h[0][l], on[l]);
  }
  K::store(xr, 0, x);
  K::store(vr, 0, v);
  K::store(row, 0, a);
  for (int k = 0; k < granwave::GEAR5_NHIGH; k++) K::store(row, DIM * (k + 1), h[k]);
}

/* ---------------------------------------------------------------------- */

FixGear5::Sweep FixGear5::sweep() const
{
  Sweep s;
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
   one pass over the atoms, the predictor or the corrector; atoms
   created during the run (create_attribute) start at the predictor
------------------------------------------------------------------------- */

template <FixGear5::Stage S> inline bool FixGear5::ready(const Sweep &s, int i)
{
  if (!(s.mask[i] & s.gbit)) return false;
  if (S == PREDICT && !s.initialised[i]) initialise(i);
  return true;
}

template <int DIM, FixGear5::Stage S> void FixGear5::pass()
{
  const Sweep s = sweep();
  const int nlocal = atom->nlocal;
  int i = 0;
#if defined(GRANWAVE_AVX2)
  if constexpr (DIM == 2)
    if (avx2) i = pass_pairs<S>(s);
#endif
  for (; i < nlocal; i++)
    if (ready<S>(s, i)) step_atoms<DIM, 1, S>(s, &i);
}

#if defined(GRANWAVE_AVX2)
/* ----------------------------------------------------------------------
   2d, atoms i and i + 1 in one AVX2 vector when both are in the group;
   returns the atoms done. The Sweep is copied so that it is a local the
   calls to initialise() cannot touch (no reloads in the loop).
------------------------------------------------------------------------- */

template <FixGear5::Stage S>
__attribute__((target("avx2"))) int FixGear5::pass_pairs(const Sweep &sweep)
{
  const Sweep s = sweep;
  const int nlocal = atom->nlocal;
  int i = 0;
  for (; i + 1 < nlocal; i += 2) {
    const int two[2] = {i, i + 1};
    const bool in[2] = {ready<S>(s, i), ready<S>(s, i + 1)};
    if (in[0] && in[1])
      step_atoms<2, 2, S>(s, two);
    else
      for (int p = 0; p < 2; p++)
        if (in[p]) step_atoms<2, 1, S>(s, two + p);
  }
  return i;
}
#endif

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
