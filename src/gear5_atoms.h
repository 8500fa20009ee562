/* -*- c++ -*- ----------------------------------------------------------
   granwave: fix gear5's step of whole atoms: the Gear kernel
   (gear5_kernel.h) on an atom's components, loaded from and stored to
   LAMMPS-layout arrays. Header-only, no LAMMPS dependency, so the scalar
   (3d), SSE2 (2d, x and y in one vector) and AVX2 (2d, two atoms per
   vector, src/gear5_atoms_avx2.cpp) paths are unit-tested against each
   other and against the kernel one component at a time.

   Held components go through the same arithmetic with a zero increment,
   so all components of an atom take one code path: the same operations
   lane by lane, so the same results. Each atom's state is copied to local
   variables and back, and the loops read their constants from a local
   Gear5Sweep: the per-atom arrays might alias anything else as far as the
   compiler knows, which would force a reload after every store. In a row
   of the state, a, x''', x'''', x^(5) follow each other with DIM
   components each.

   Everything here is inlined into its caller (GEAR5_INLINE): the AVX2 unit
   compiles these functions with AVX2, and an out-of-line copy of one could
   be what the linker keeps for the baseline build too.
------------------------------------------------------------------------- */

#ifndef GRANWAVE_GEAR5_ATOMS_H
#define GRANWAVE_GEAR5_ATOMS_H

#include "gear5_kernel.h"
#include "simd.h"

#include <cstring>

#define GEAR5_INLINE __attribute__((always_inline)) inline

namespace granwave {

// what fix gear5 hands to a pass over its atoms (flat LAMMPS arrays: x[3 i + d])
struct Gear5Sweep {
  double *x, *v;
  const double *f;
  double *state;       // nrow values per atom: a, x''', x'''', x^(5)
  int *initialised;    // 0 until the atom's a = f/m is set
  int nrow, gbit;      // row length; the fix's group bit
  const int *mask, *type;
  int held[3];         // group bits of the atoms whose component d is held
  Gear5Coeffs c;
  double ftm2v;
  const double *rmass, *mass;    // per-atom masses, else per type
  double g[3];    // CORRECT_GRAVITY: the acceleration of fix gravity, on group gravbit
  int gravbit;    // 0 without a gravity fix
};

// the predictor, or the corrector with or without the weight of fix gravity
enum class Gear5Stage { PREDICT, CORRECT, CORRECT_GRAVITY };

namespace gear5_detail {
// lane masks of double4 comparisons, and integer lanes of the same width
typedef long long int64x4 __attribute__((vector_size(4 * sizeof(long long))));

// P atoms of DIM components as N values of type T per derivative
template <int DIM, int P> struct Pack;
template <> struct Pack<3, 1> {
  using T = double;
  static constexpr int N = 3;
  GEAR5_INLINE static void load(T *dst, const double *const *row, int col)
  {
    for (int l = 0; l < N; l++) dst[l] = row[0][col + l];
  }
  GEAR5_INLINE static void store(double *const *row, int col, const T *src)
  {
    for (int l = 0; l < N; l++) row[0][col + l] = src[l];
  }
  template <class F> GEAR5_INLINE static void lanes(F value, T *dst)
  {
    for (int l = 0; l < N; l++) dst[l] = value(0, l);
  }
};
template <> struct Pack<2, 1> {
  using T = double2;
  static constexpr int N = 1;
  GEAR5_INLINE static void load(T *dst, const double *const *row, int col)
  {
    std::memcpy(dst, row[0] + col, sizeof(T));
  }
  GEAR5_INLINE static void store(double *const *row, int col, const T *src)
  {
    std::memcpy(row[0] + col, src, sizeof(T));
  }
  template <class F> GEAR5_INLINE static void lanes(F value, T *dst) { dst[0] = T{value(0, 0), value(0, 1)}; }
};
template <> struct Pack<2, 2> {
  using T = double4;
  static constexpr int N = 1;
  GEAR5_INLINE static void load(T *dst, const double *const *row, int col)
  {
    // (concatenating halves, not building lanes one by one: one 16-byte
    // load and one insert per atom pair instead of split 8-byte loads)
    double2 a, b;
    std::memcpy(&a, row[0] + col, sizeof(a));
    std::memcpy(&b, row[1] + col, sizeof(b));
    dst[0] = __builtin_shufflevector(a, b, 0, 1, 2, 3);
  }
  GEAR5_INLINE static void store(double *const *row, int col, const T *src)
  {
    const double2 a = __builtin_shufflevector(src[0], src[0], 0, 1);
    const double2 b = __builtin_shufflevector(src[0], src[0], 2, 3);
    std::memcpy(row[0] + col, &a, sizeof(a));
    std::memcpy(row[1] + col, &b, sizeof(b));
  }
  template <class F> GEAR5_INLINE static void lanes(F value, T *dst)
  {
    dst[0] = T{value(0, 0), value(0, 1), value(1, 0), value(1, 1)};
  }
};

// 1 for the components that are integrated, 0 for the held ones (built in
// registers: a vector load of values just stored one by one would stall
// on store forwarding)
template <int DIM, int P>
GEAR5_INLINE void free_components(const int *mask, const int *held, const int *atom,
                            typename Pack<DIM, P>::T *on)
{
  Pack<DIM, P>::lanes([&](int p, int d) { return (mask[atom[p]] & held[d]) ? 0.0 : 1.0; }, on);
}

// the same for an atom pair in one AVX2 vector, as integer vector
// operations (called only from the AVX2 unit): the bits of 1.0
// where no held bit is set
template <>
GEAR5_INLINE void free_components<2, 2>(const int *mask, const int *held, const int *atom, double4 *on)
{
  const int64x4 bits = {mask[atom[0]], mask[atom[0]], mask[atom[1]], mask[atom[1]]};
  const int64x4 held_bits = {held[0], held[1], held[0], held[1]};
  const int64x4 one = (int64x4) (double4{} + 1.0);
  on[0] = (double4) (((bits & held_bits) == 0) & one);
}

// the weight m g of P atoms of mass m where they are in the group of
// fix gravity (bit), else 0
template <int DIM, int P>
GEAR5_INLINE void weights(const int *mask, int bit, const int *atom, const double *m, const double *g,
                    typename Pack<DIM, P>::T *weight)
{
  Pack<DIM, P>::lanes([&](int p, int d) { return (mask[atom[p]] & bit) ? m[p] * g[d] : 0.0; },
                      weight);
}

template <>
GEAR5_INLINE void weights<2, 2>(const int *mask, int bit, const int *atom, const double *m,
                          const double *g, double4 *weight)
{
  const int64x4 bits = {mask[atom[0]], mask[atom[0]], mask[atom[1]], mask[atom[1]]};
  const double4 mg = double4{m[0], m[0], m[1], m[1]} * double4{g[0], g[1], g[0], g[1]};
  weight[0] = (double4) ((int64x4) mg & ((bits & bit) != 0));
}
}    // namespace gear5_detail

// an atom seen for the first time starts from a = f/m (plus g in the group
// of fix gravity) and zero higher derivatives; held components from a = 0
template <int DIM> GEAR5_INLINE void gear5_initialise(const Gear5Sweep &s, int i)
{
  const double m = s.rmass ? s.rmass[i] : s.mass[s.type[i]];
  const double fm = s.ftm2v * (1.0 / m);
  const double *f = s.f + 3 * i;
  const double *g = (s.mask[i] & s.gravbit) ? s.g : nullptr;
  double *row = s.state + s.nrow * i;
  for (int d = 0; d < DIM; d++) {
    const bool moves = !(s.mask[i] & s.held[d]);
    row[d] = moves ? fm * (g ? f[d] + m * g[d] : f[d]) : 0.0;
  }
  for (int k = DIM; k < s.nrow; k++) row[k] = 0.0;
  s.initialised[i] = 1;
}

// one step of the predictor or the corrector for P atoms: the state is
// loaded, advanced by the Gear kernel and stored back. The weight m g is
// added to f as fix gravity adds it, so a_new has the same bits.
template <int DIM, int P, Gear5Stage S>
GEAR5_INLINE void gear5_step_atoms(const Gear5Sweep &s, const int *atom)
{
  using K = gear5_detail::Pack<DIM, P>;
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
    if constexpr (S != Gear5Stage::PREDICT) {
      fr[p] = s.f + 3 * i;
      m[p] = s.rmass ? s.rmass[i] : s.mass[s.type[i]];
    }
  }
  T x[N], v[N], a[N], h[GEAR5_NHIGH][N], on[N], f[N], mv[N];
  K::load(x, xr, 0);
  K::load(v, vr, 0);
  K::load(a, row, 0);
  for (int k = 0; k < GEAR5_NHIGH; k++) K::load(h[k], row, DIM * (k + 1));
  if constexpr (S != Gear5Stage::PREDICT) {
    K::load(f, fr, 0);
    K::lanes([&](int p, int) { return m[p]; }, mv);
  }
  if constexpr (S == Gear5Stage::CORRECT_GRAVITY) {
    T weight[N];
    gear5_detail::weights<DIM, P>(s.mask, s.gravbit, atom, m, s.g, weight);
    for (int l = 0; l < N; l++) f[l] += weight[l];
  }
  gear5_detail::free_components<DIM, P>(s.mask, s.held, atom, on);
  if constexpr (S == Gear5Stage::PREDICT) {
    for (int l = 0; l < N; l++)
      gear5_predict<N>(s.c, x[l], v[l], a[l], &h[0][l], on[l]);
  } else {
    // one packed division serves the atoms of a vector
    for (int l = 0; l < N; l++)
      gear5_correct<N>(s.c, (s.ftm2v * (1.0 / mv[l])) * f[l], x[l], v[l], a[l],
                                 &h[0][l], on[l]);
  }
  K::store(xr, 0, x);
  K::store(vr, 0, v);
  K::store(row, 0, a);
  for (int k = 0; k < GEAR5_NHIGH; k++) K::store(row, DIM * (k + 1), h[k]);
}

// in the group, and initialised before the predictor
template <int DIM, Gear5Stage S> GEAR5_INLINE bool gear5_ready(const Gear5Sweep &s, int i)
{
  if (!(s.mask[i] & s.gbit)) return false;
  if (S == Gear5Stage::PREDICT && !s.initialised[i]) gear5_initialise<DIM>(s, i);
  return true;
}

// atoms first .. nlocal - 1 one at a time (in 2d x and y as one SSE2 vector)
template <int DIM, Gear5Stage S>
inline void gear5_atoms(const Gear5Sweep &sweep, int first, int nlocal)
{
  const Gear5Sweep s = sweep;
  for (int i = first; i < nlocal; i++)
    if (gear5_ready<DIM, S>(s, i)) gear5_step_atoms<DIM, 1, S>(s, &i);
}

// 2d, atoms i and i + 1 in one AVX2 vector when both are in the group, the
// others one at a time; returns the atoms done (an odd last one is left).
// Compiled in src/gear5_atoms_avx2.cpp; call only where use_avx2().
int gear5_atom_pairs_2d_avx2(Gear5Stage stage, const Gear5Sweep &sweep, int nlocal);

}    // namespace granwave

#undef GEAR5_INLINE

#endif
