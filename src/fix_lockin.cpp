/* ----------------------------------------------------------------------
   granwave: fix lockin

   Every step (or every N steps: keyword every) from t = start on, each
   atom's x and y acceleration a is projected on (cos wt, sin wt, 1) and
   the products are summed; the Gram matrix of the basis is common to all
   atoms. The sums of a cycle [start + kP, start + (k+1)P) are committed at
   its last sample (the next one falls into the next cycle), and only
   committed (whole) cycles enter the output:
   the least-squares fit a = p0 cos + p1 sin + p2 = A sin(wt + phi) + p2.
   With displace the signal is a displacement u, and a cycle is committed
   at the first sample after it: u and v there and at the first sample
   close the integration by parts that gives the acceleration's fit from
   u's samples (lsq_kernel.h).
   All sums are per-atom state that migrates, follows sorting and is
   written to restart files, so a restarted drive continues its lock-in.
------------------------------------------------------------------------- */

#include "fix_lockin.h"

#include "atom.h"
#include "comm.h"
#include "compute.h"
#include "error.h"
#include "force.h"
#include "group.h"
#include "fix_gear5.h"
#include "fix_lookup.h"
#include "fix_wall_drive.h"
#include "group_overlap.h"
#include "memory.h"
#include "modify.h"
#include "update.h"

#include <cmath>
#include <cstring>
#include <vector>

using namespace LAMMPS_NS;
using namespace FixConst;

/* ---------------------------------------------------------------------- */

FixLockin::FixLockin(LAMMPS *lmp, int narg, char **arg) :
    Fix(lmp, narg, arg), tstart(0.0), displace(false), t_first(0.0), t_last(0.0), h_sampled(0.0),
    accel_fix(nullptr), signal_compute(nullptr), last_step(-1), cycle(-1), ncycles(0),
    nsamples(0.0), nsamples_partial(0.0), sums(nullptr), result(nullptr)
{
  if (narg < 4) error->all(FLERR, "Illegal fix lockin command: expected FREQ");
  freq = utils::numeric(FLERR, arg[3], false, lmp);
  if (freq <= 0.0) error->all(FLERR, "Illegal fix lockin command: FREQ must be > 0");
  omega = 2.0 * M_PI * freq;

  int iarg = 4;
  while (iarg < narg) {
    if (strcmp(arg[iarg], "start") != 0 && strcmp(arg[iarg], "every") != 0 &&
        strcmp(arg[iarg], "accel") != 0 && strcmp(arg[iarg], "signal") != 0 &&
        strcmp(arg[iarg], "displace") != 0)
      error->all(FLERR, "Illegal fix lockin command: unknown keyword {} (start, every, accel, "
                        "signal or displace)", arg[iarg]);
    if (iarg + 2 > narg)
      error->all(FLERR, "Illegal fix lockin command: missing value for {}", arg[iarg]);
    if (strcmp(arg[iarg], "start") == 0) {
      tstart = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      if (tstart < 0.0) error->all(FLERR, "Illegal fix lockin command: start must be >= 0");
    } else if (strcmp(arg[iarg], "every") == 0) {
      nevery = utils::inumeric(FLERR, arg[iarg + 1], false, lmp);
      if (nevery < 1)
        error->all(FLERR, "Illegal fix lockin every {}: must be >= 1 (sample every N steps)",
                   arg[iarg + 1]);
    } else {
      // accel f_ID is signal f_ID; signal and displace also take a compute (c_ID)
      const bool accel = arg[iarg][0] == 'a';
      const char *v = arg[iarg + 1];
      const bool ok = (strncmp(v, "f_", 2) == 0 || (!accel && strncmp(v, "c_", 2) == 0)) && v[2];
      if (!ok)
        error->all(FLERR, "Illegal fix lockin {} {}: must be {}", arg[iarg], v,
                   accel ? "f_ID" : "c_ID or f_ID");
      if (!id_signal.empty())
        error->all(FLERR, "Illegal fix lockin command: accel, signal or displace given twice");
      id_signal = v;
      displace = arg[iarg][0] == 'd';
    }
    iarg += 2;
  }

  vector_flag = 1;
  size_vector = 2;
  global_freq = 1;
  extvector = 0;
  peratom_flag = 1;
  // with displace: the acceleration's fit, then the displacement's
  nsums = NSUMS + (displace ? NENDS : 0);
  nresult = displace ? 2 * NFIT : NFIT;
  size_peratom_cols = nresult;
  peratom_freq = 1;
  restart_global = 1;
  restart_peratom = 1;
  create_attribute = 1;
  maxexchange = nsums;

  gram.setZero();
  gram_partial.setZero();
  gram_inverse.setZero();
  clock.start(0.0, update->ntimestep, update->dt);

  FixLockin::grow_arrays(atom->nmax);
  atom->add_callback(Atom::GROW);
  atom->add_callback(Atom::RESTART);
  for (int i = 0; i < atom->nlocal; i++) FixLockin::set_arrays(i);
}

/* ---------------------------------------------------------------------- */

FixLockin::~FixLockin()
{
  atom->delete_callback(id, Atom::GROW);
  atom->delete_callback(id, Atom::RESTART);
  memory->destroy(sums);
  memory->destroy(result);
}

/* ---------------------------------------------------------------------- */

int FixLockin::setmask()
{
  return END_OF_STEP;
}

/* ---------------------------------------------------------------------- */

void FixLockin::init()
{
  clock.anchor(update->ntimestep, update->dt);
  // three samples per period at least: from two phases a cycle the three
  // basis functions (cos, sin, 1) cannot be told apart
  if (nevery * update->dt * freq > 1.0 / 3.0 + 1e-12)
    error->all(FLERR,
               "Fix lockin: a drive period of {} s is shorter than three samples ({} s apart: "
               "every {} timesteps); sample more often",
               1.0 / freq, nevery * update->dt, nevery);

  if (displace) check_displace_sampling();

  accel_fix = nullptr;
  signal_compute = nullptr;
  if (id_signal[0] == 'c') {
    const std::string cid = id_signal.substr(2);
    const int icompute = modify->find_compute(cid);
    if (icompute < 0) error->all(FLERR, "Fix lockin: compute {} does not exist", cid);
    signal_compute = modify->compute[icompute];
    if (!signal_compute->peratom_flag || signal_compute->size_peratom_cols < 2)
      error->all(FLERR, "Fix lockin: compute {} has no per-atom array with x and y columns",
                 cid);
  } else if (id_signal[0] == 'f') {
    const std::string fid = id_signal.substr(2);
    const int ifix = modify->find_fix(fid);
    if (ifix < 0) error->all(FLERR, "Fix lockin: fix {} does not exist", fid);
    accel_fix = modify->fix[ifix];
    if (!accel_fix->peratom_flag || accel_fix->size_peratom_cols < 2)
      error->all(FLERR, "Fix lockin: fix {} has no per-atom array with x and y columns", fid);
    if (accel_fix->peratom_freq != 1)
      error->all(FLERR, "Fix lockin: fix {} does not update its per-atom array every step",
                 fid);
  } else {
    accel_fix = default_accel();
    if (!accel_fix && !atom->rmass_flag && !atom->mass_setflag)
      error->all(FLERR, "Fix lockin needs atom masses for a = f/m");
  }
}

/* ----------------------------------------------------------------------
   without accel: f/m is not the acceleration of an atom that fix gear5
   holds, or of one a drive prescribes, and lacks the weight gear5 adds
   itself; so fix gear5's accelerations when it integrates, and no
   lock-in of driven atoms from f/m
------------------------------------------------------------------------- */

Fix *FixLockin::default_accel()
{
  const std::vector<FixGear5 *> gears = granwave::fixes_of<FixGear5>(modify);
  if (gears.size() > 1)
    error->all(FLERR,
               "Fix lockin {}: {} fixes gear5 integrate; name the one that integrates its atoms "
               "with accel f_ID",
               id, gears.size());
  if (gears.size() == 1) {
    if (comm->me == 0 && id_accel_logged != gears[0]->id)
      utils::logmesg(lmp, "Fix lockin {}: accelerations from fix gear5 {} (accel f_{})\n", id,
                     gears[0]->id, gears[0]->id);
    id_accel_logged = gears[0]->id;
    return gears[0];
  }
  for (const FixWallDrive *drive : granwave::fixes_of<FixWallDrive>(modify)) {
    const bigint nall = granwave::group_overlap(lmp, groupbit, drive->groupbit);
    if (nall > 0)
      error->all(FLERR,
                 "Fix lockin {}: {} of its atoms are driven by fix wall/drive {}, and f/m is not "
                 "their acceleration; integrate with fix gear5 (whose accelerations fix lockin "
                 "then takes) or leave the driven atoms out of group {}",
                 id, nall, drive->id, group->names[igroup]);
  }
  return nullptr;
}

void FixLockin::reset_dt()
{
  clock.anchor(update->ntimestep, update->dt);
  if (displace) check_displace_sampling();
}

/* ----------------------------------------------------------------------
   displace: the sums are integrals of u only if all their samples are h
   apart
------------------------------------------------------------------------- */

void FixLockin::check_displace_sampling()
{
  const double h = nevery * update->dt;
  if (nsamples + nsamples_partial > 0.0 && std::fabs(h - h_sampled) > 1e-12 * h_sampled)
    error->all(FLERR,
               "Fix lockin {} displace: the sampling interval changed from {} s to {} s in the "
               "middle of the fit; keep the timestep, or define a new fix lockin",
               id, h_sampled, h);
  h_sampled = h;
}

/* ----------------------------------------------------------------------
   the set-up state of the first run is the sample at t = 0; a later run
   continues from the step its predecessor sampled last. Samples fall on
   the multiples of every (end_of_step is called on those only), so a run
   continued from a restart file written between them samples as the
   uninterrupted one
------------------------------------------------------------------------- */

void FixLockin::setup(int /*vflag*/)
{
  if (update->ntimestep != last_step && update->ntimestep % nevery == 0)
    sample();
  else if (signal_compute)
    modify->addstep_compute((update->ntimestep / nevery) * nevery + nevery);
}

void FixLockin::end_of_step()
{
  sample();
}

/* ---------------------------------------------------------------------- */

void FixLockin::sample()
{
  const double t = clock.time(update->ntimestep);
  last_step = update->ntimestep;
  // a small tolerance puts a sample that falls on a cycle boundary up to
  // round-off into the cycle it starts
  const double cycles = (t - tstart) * freq + 1e-9;
  if (cycles < 0.0) return;
  const bigint k = static_cast<bigint>(std::floor(cycles));
  double *const *value = nullptr;    // the signal's per-atom array; f/m without one
  if (signal_compute) {
    modify->clearstep_compute();
    if (!(signal_compute->invoked_flag & Compute::INVOKED_PERATOM)) {
      signal_compute->compute_peratom();
      signal_compute->invoked_flag |= Compute::INVOKED_PERATOM;
    }
    // a compute that tallies during the force evaluation must know it is due
    modify->addstep_compute(update->ntimestep + nevery);
    value = signal_compute->array_atom;
  } else if (accel_fix) {
    value = accel_fix->array_atom;
  }

  // (a cycle is committed at its last sample, below; with displace here,
  // where this sample ends it; else here only if the time step changed)
  if (cycle >= 0 && k > cycle && nsamples_partial > 0.0) commit(value, t);
  if (displace && cycle < 0) {
    t_first = t;
    store_ends(value, 0);
  }
  cycle = k;

  const Eigen::Vector3d phi = granwave::lockin_basis(omega * t);
  gram_partial += phi * phi.transpose();
  nsamples_partial += 1.0;

  // the basis values and all pointers as locals: the stores into sums
  // could otherwise alias them and force a reload per term
  double basis[NB];
  for (int b = 0; b < NB; b++) basis[b] = phi(b);
  const int *mask = atom->mask;
  const int nlocal = atom->nlocal;
  const int gbit = groupbit;
  const int stride = nsums;
  double *sum = sums[0];
  auto add = [&](int i, double ax, double ay) {
    double *s = sum + static_cast<bigint>(stride) * i + 2 * NB;
    for (int b = 0; b < NB; b++) s[b] += ax * basis[b];
    for (int b = 0; b < NB; b++) s[NB + b] += ay * basis[b];
  };
  if (value) {
    for (int i = 0; i < nlocal; i++)
      if (mask[i] & gbit) add(i, value[i][0], value[i][1]);
  } else {
    double *const *f = atom->f;
    const double ftm2v = force->ftm2v;
    const double *rmass = atom->rmass, *mass = atom->mass;
    const int *type = atom->type;
    for (int i = 0; i < nlocal; i++)
      if (mask[i] & gbit) {
        const double fm = ftm2v / (rmass ? rmass[i] : mass[type[i]]);
        add(i, fm * f[i][0], fm * f[i][1]);
      }
  }
  if (displace) return;
  // the cycle's last sample: the next falls into the next cycle. Committed
  // now, so that output at a window's end has its last cycle whatever the
  // sampling
  const double next = (clock.time(update->ntimestep + nevery) - tstart) * freq + 1e-9;
  if (static_cast<bigint>(std::floor(next)) > k) commit(value, t);
}

/* ----------------------------------------------------------------------
   displace: u (the signal) and v of the atoms in the group, at the first
   sample (at = 0) or at the one that ends the committed cycles (at = 4)
------------------------------------------------------------------------- */

void FixLockin::store_ends(double *const *u, int at)
{
  double *const *v = atom->v;
  for (int i = 0; i < atom->nlocal; i++) {
    if (!(atom->mask[i] & groupbit)) continue;
    double *e = sums[i] + NSUMS + at;
    e[0] = u[i][0];
    e[1] = u[i][1];
    e[2] = v[i][0];
    e[3] = v[i][1];
  }
}

/* ----------------------------------------------------------------------
   the current cycle is complete: add it to the committed sums and update
   the output of every atom (with displace, t and signal are the time and
   values of the sample that ends it)
------------------------------------------------------------------------- */

void FixLockin::commit(double *const *signal, double t)
{
  gram += gram_partial;
  gram_partial.setZero();
  nsamples += nsamples_partial;
  nsamples_partial = 0.0;
  ncycles++;
  gram_inverse = gram.inverse();
  if (displace) {
    t_last = t;
    store_ends(signal, 4);
  }

  for (int i = 0; i < atom->nlocal; i++) {
    for (int k = 0; k < 2 * NB; k++) {
      sums[i][k] += sums[i][2 * NB + k];
      sums[i][2 * NB + k] = 0.0;
    }
    finish(i);
  }
}

/* ---------------------------------------------------------------------- */

void FixLockin::finish(int i)
{
  if (ncycles == 0 || !(atom->mask[i] & groupbit)) {
    for (int k = 0; k < nresult; k++) result[i][k] = 0.0;
    return;
  }
  // component d's fit into the NFIT columns from fit
  auto store = [](double *fit, int d, const granwave::LockinResult &r) {
    fit[2 * d] = r.amplitude;
    fit[2 * d + 1] = r.phase;
    fit[4 + d] = r.mean;
  };
  // with displace the signal's own fit goes after the acceleration's
  const double *e = sums[i] + NSUMS;
  for (int d = 0; d < 2; d++) {
    store(result[i] + (displace ? NFIT : 0), d,
          granwave::lockin_result(gram_inverse, &sums[i][d * NB]));
    if (displace)
      store(result[i], d,
            granwave::lockin_second_derivative(
                omega, h_sampled, &sums[i][d * NB],
                {t_first, e[d], e[2 + d], t_last, e[4 + d], e[6 + d]}));
  }
}

/* ----------------------------------------------------------------------
   committed whole cycles and the samples in them
------------------------------------------------------------------------- */

double FixLockin::compute_vector(int n)
{
  return n == 0 ? static_cast<double>(ncycles) : nsamples;
}

/* ---------------------------------------------------------------------- */

void FixLockin::write_restart(FILE *fp)
{
  if (comm->me != 0) return;
  std::vector<double> list = restart_args().encode();
  list.push_back(clock.time(update->ntimestep));
  list.push_back(static_cast<double>(last_step));
  list.push_back(static_cast<double>(cycle));
  list.push_back(static_cast<double>(ncycles));
  list.push_back(nsamples);
  list.push_back(nsamples_partial);
  for (int k = 0; k < NB * NB; k++) list.push_back(gram(k));
  for (int k = 0; k < NB * NB; k++) list.push_back(gram_partial(k));
  if (displace) {
    list.push_back(t_first);
    list.push_back(t_last);
    list.push_back(h_sampled);
  }
  const int size = static_cast<int>(list.size() * sizeof(double));
  fwrite(&size, sizeof(int), 1, fp);
  fwrite(list.data(), sizeof(double), list.size(), fp);
}

// sums of another frequency, window, group or source of accelerations
// would be carried into this fit: stop instead
void FixLockin::restart(char *buf)
{
  const double *list = granwave::restart_state(restart_args(), buf, "sums", [&](auto why) {
    error->all(FLERR, "Fix lockin {}: {}", id, why);
  });
  int m = 0;
  clock.start(list[m++], update->ntimestep, update->dt);
  last_step = static_cast<bigint>(list[m++]);
  cycle = static_cast<bigint>(list[m++]);
  ncycles = static_cast<bigint>(list[m++]);
  nsamples = list[m++];
  nsamples_partial = list[m++];
  for (int k = 0; k < NB * NB; k++) gram(k) = list[m++];
  for (int k = 0; k < NB * NB; k++) gram_partial(k) = list[m++];
  if (displace) {
    t_first = list[m++];
    t_last = list[m++];
    h_sampled = list[m++];
  }
  if (ncycles > 0) gram_inverse = gram.inverse();
}

granwave::RestartArgs FixLockin::restart_args() const
{
  return granwave::RestartArgs()
      .choice("group", igroup, granwave::group_choices(group->names, group->ngroup))
      .number("frequency", freq)
      .number("start", tstart)
      .number("every", nevery)
      .text("signal", displace ? "displace " + id_signal : id_signal);
}

/* ---------------------------------------------------------------------- */

void FixLockin::grow_arrays(int nmax)
{
  memory->grow(sums, nmax, nsums, "lockin:sums");
  memory->grow(result, nmax, nresult, "lockin:result");
  array_atom = result;
}

void FixLockin::copy_arrays(int i, int j, int /*delflag*/)
{
  memcpy(sums[j], sums[i], nsums * sizeof(double));
  memcpy(result[j], result[i], nresult * sizeof(double));
}

// atoms created during the run enter with empty sums
void FixLockin::set_arrays(int i)
{
  for (int k = 0; k < nsums; k++) sums[i][k] = 0.0;
  for (int k = 0; k < nresult; k++) result[i][k] = 0.0;
}

/* ----------------------------------------------------------------------
   migration carries the sums; the output follows from them
------------------------------------------------------------------------- */

int FixLockin::pack_exchange(int i, double *buf)
{
  for (int k = 0; k < nsums; k++) buf[k] = sums[i][k];
  return nsums;
}

int FixLockin::unpack_exchange(int nlocal, double *buf)
{
  for (int k = 0; k < nsums; k++) sums[nlocal][k] = buf[k];
  finish(nlocal);
  return nsums;
}

/* ----------------------------------------------------------------------
   restart: buf[0] is the length of this fix's record
------------------------------------------------------------------------- */

int FixLockin::pack_restart(int i, double *buf)
{
  buf[0] = nsums + 1;
  for (int k = 0; k < nsums; k++) buf[k + 1] = sums[i][k];
  return nsums + 1;
}

void FixLockin::unpack_restart(int nlocal, int nth)
{
  double **extra = atom->extra;
  int m = 0;
  for (int i = 0; i < nth; i++) m += static_cast<int>(extra[nlocal][m]);
  for (int k = 0; k < nsums; k++) sums[nlocal][k] = extra[nlocal][m + 1 + k];
  finish(nlocal);
}

int FixLockin::size_restart(int /*nlocal*/)
{
  return nsums + 1;
}

int FixLockin::maxsize_restart()
{
  return nsums + 1;
}

/* ---------------------------------------------------------------------- */

double FixLockin::memory_usage()
{
  return static_cast<double>(atom->nmax) * (nsums + nresult) * sizeof(double);
}
