/* ----------------------------------------------------------------------
   granwave: fix wall/drive
------------------------------------------------------------------------- */

#include "fix_wall_drive.h"

#include "fix_lookup.h"

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "group.h"
#include "memory.h"
#include "modify.h"
#include "update.h"

#include <cmath>
#include <cstring>

using namespace LAMMPS_NS;
using namespace FixConst;
using granwave::DriveShape;

/* ---------------------------------------------------------------------- */

FixWallDrive::FixWallDrive(LAMMPS *lmp, int narg, char **arg) :
    Fix(lmp, narg, arg), omega(0.0), freq(0.0), start(0.0), xorigin(nullptr), u_imposed(0.0), u_before_setup(0.0)
{
  if (narg < 6) error->all(FLERR, "Illegal fix wall/drive command: expected DIM step A or DIM sine A FREQ");

  if (strcmp(arg[3], "x") == 0) dim = 0;
  else if (strcmp(arg[3], "y") == 0) dim = 1;
  else if (strcmp(arg[3], "z") == 0) dim = 2;
  else error->all(FLERR, "Illegal fix wall/drive command: unknown dimension {}", arg[3]);
  if (dim == 2 && domain->dimension == 2)
    error->all(FLERR, "Fix wall/drive cannot drive z in a 2d simulation");
  if (domain->periodicity[dim])
    error->all(FLERR, "Fix wall/drive requires a non-periodic boundary in the driven dimension");

  int iarg;
  if (strcmp(arg[4], "step") == 0) {
    shape = DriveShape::STEP;
    amplitude = utils::numeric(FLERR, arg[5], false, lmp);
    iarg = 6;
  } else if (strcmp(arg[4], "sine") == 0) {
    if (narg < 7) error->all(FLERR, "Illegal fix wall/drive command: sine needs A and FREQ");
    shape = DriveShape::SINE;
    amplitude = utils::numeric(FLERR, arg[5], false, lmp);
    freq = utils::numeric(FLERR, arg[6], false, lmp);
    if (!(freq > 0.0) || !std::isfinite(freq))
      error->all(FLERR, "Fix wall/drive frequency must be > 0 and finite, not {}", arg[6]);
    omega = 2.0 * M_PI * freq;
    iarg = 7;
  } else {
    error->all(FLERR, "Illegal fix wall/drive command: unknown drive {}", arg[4]);
  }

  if (!std::isfinite(amplitude))
    error->all(FLERR, "Fix wall/drive amplitude must be finite, not {}", arg[5]);

  // the drive's clock: t = 0 when the fix is defined, unless delayed by start
  while (iarg < narg) {
    if (strcmp(arg[iarg], "start") == 0) {
      if (iarg + 2 > narg) error->all(FLERR, "Illegal fix wall/drive command: start needs a value");
      start = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      // a drive started before it was defined would jump to its value at -start
      if (!(start >= 0.0) || !std::isfinite(start))
        error->all(FLERR, "Illegal fix wall/drive command: start must be >= 0 and finite");
      iarg += 2;
    } else {
      error->all(FLERR, "Illegal fix wall/drive command: unknown keyword {}", arg[iarg]);
    }
  }

  clock.start(-start, update->ntimestep, update->dt);

  // the drive's time and the per-atom origins are state: keep them in restarts
  restart_global = 1;
  restart_peratom = 1;
  create_attribute = 1;
  maxexchange = 1;    // values per atom in pack_exchange
  time_depend = 1;
  vector_flag = 1;
  size_vector = 3;
  global_freq = 1;
  extvector = 0;

  FixWallDrive::grow_arrays(atom->nmax);
  atom->add_callback(Atom::GROW);
  atom->add_callback(Atom::RESTART);

  double **x = atom->x;
  int *mask = atom->mask;
  for (int i = 0; i < atom->nlocal; i++) xorigin[i] = (mask[i] & groupbit) ? x[i][dim] : 0.0;
}

/* ---------------------------------------------------------------------- */

FixWallDrive::~FixWallDrive()
{
  atom->delete_callback(id, Atom::GROW);
  atom->delete_callback(id, Atom::RESTART);
  memory->destroy(xorigin);
}

/* ---------------------------------------------------------------------- */

int FixWallDrive::setmask()
{
  int mask = 0;
  mask |= PRE_EXCHANGE;
  mask |= PRE_NEIGHBOR;
  mask |= POST_INTEGRATE;
  mask |= END_OF_STEP;
  return mask;
}

/* ----------------------------------------------------------------------
   the drive's own clock (step_clock.h) is re-anchored whenever the
   timestep size may have changed: at every run's init, and reset_dt
------------------------------------------------------------------------- */

void FixWallDrive::init()
{
  // a sine sampled fewer than twice a period is not the sine it says
  if (shape == DriveShape::SINE && freq * update->dt > 0.5)
    error->all(FLERR,
               "Fix wall/drive: a drive period of {:.6g} s is shorter than two timesteps of {} "
               "s; lower FREQ or the timestep",
               1.0 / freq, update->dt);
  clock.anchor(update->ntimestep, update->dt);
  gears = granwave::fixes_of<granwave::PrescribedMotion>(modify);
}

void FixWallDrive::reset_dt()
{
  clock.anchor(update->ntimestep, update->dt);
}

double FixWallDrive::drive_time() const
{
  return clock.time(update->ntimestep);
}

/* ----------------------------------------------------------------------
   set the driven component to x0 + u(t), its velocity to u'(t) and, if
   derivatives is set, fix gear5's stored higher derivatives to those of u
------------------------------------------------------------------------- */

void FixWallDrive::impose(double t, bool derivatives)
{
  const granwave::DriveState s = granwave::drive_state(shape, amplitude, omega, t);
  // a step is a discontinuity of the state: the Gear history of every atom
  // is void, gear5 starts again from the forces with the wall displaced
  if (shape == granwave::DriveShape::STEP && s.d[0] != u_imposed)
    for (auto gear : gears) gear->reset_history();
  u_imposed = s.d[0];
  double **x = atom->x;
  double **v = atom->v;
  for (const int i : members) {
    x[i][dim] = xorigin[i] + s.d[0];
    v[i][dim] = s.d[1];
    if (derivatives)
      for (auto gear : gears) gear->prescribe(i, dim, s.d[2], s.d[3], s.d[4], s.d[5]);
  }
}

/* ----------------------------------------------------------------------
   the wall is a small part of the atoms: impose() visits only its list
------------------------------------------------------------------------- */

void FixWallDrive::find_members()
{
  const int *mask = atom->mask;
  members.clear();
  for (int i = 0; i < atom->nlocal; i++)
    if (mask[i] & groupbit) members.push_back(i);
}

/* ----------------------------------------------------------------------
   after atoms changed procs or were sorted, before the neighbor build
------------------------------------------------------------------------- */

void FixWallDrive::setup_pre_neighbor()
{
  find_members();
}

void FixWallDrive::pre_neighbor()
{
  find_members();
}

/* ----------------------------------------------------------------------
   before the set-up neighbor build, so forces of step 0 see the wall at
   u(t): a step is in place from the start of the run. Every fix's init()
   is done by now: the integrators learn which components are held
------------------------------------------------------------------------- */

void FixWallDrive::setup_pre_exchange()
{
  for (auto gear : gears) gear->hold(dim, groupbit);
  find_members();
  u_before_setup = u_imposed;
  impose(drive_time(), false);
}

/* ----------------------------------------------------------------------
   after the set-up forces: hand the drive's derivatives to fix gear5
------------------------------------------------------------------------- */

void FixWallDrive::setup(int /*vflag*/)
{
  impose(drive_time(), true);
}

/* ----------------------------------------------------------------------
   after every integrator's position update and before forces; again at
   the end of the step, after every final_integrate, so the drive wins
   over whatever integrates the same atoms, whatever the fix order
------------------------------------------------------------------------- */

void FixWallDrive::post_integrate()
{
  impose(drive_time(), true);
}

void FixWallDrive::end_of_step()
{
  impose(drive_time(), true);
}

/* ----------------------------------------------------------------------
   u, u', u'' of the drive at the current time
------------------------------------------------------------------------- */

double FixWallDrive::compute_vector(int n)
{
  return granwave::drive_state(shape, amplitude, omega, drive_time()).d[n];
}

/* ---------------------------------------------------------------------- */

void FixWallDrive::write_restart(FILE *fp)
{
  if (comm->me == 0) {
    std::vector<double> list = restart_args().encode();
    list.push_back(drive_time());
    const int size = static_cast<int>(list.size() * sizeof(double));
    fwrite(&size, sizeof(int), 1, fp);
    fwrite(list.data(), sizeof(double), list.size(), fp);
  }
}

// the per-atom origins and the clock belong to the definition that wrote
// them: origins of another group or dimension would move the atoms
void FixWallDrive::restart(char *buf)
{
  const double *state = granwave::restart_state(restart_args(), buf, "drive", [&](auto why) {
    error->all(FLERR, "Fix wall/drive {}: {}", id, why);
  });
  clock.start(state[0], update->ntimestep, update->dt);
  // the restarted atoms sit where the drive had put them
  u_imposed = granwave::drive_state(shape, amplitude, omega, drive_time()).d[0];
}

granwave::RestartArgs FixWallDrive::restart_args() const
{
  return granwave::RestartArgs()
      .choice("group", igroup, granwave::group_choices(group->names, group->ngroup))
      .choice("dimension", dim, {"x", "y", "z"})
      .choice("shape", shape == granwave::DriveShape::SINE, {"step", "sine"})
      .number("amplitude", amplitude)
      .number("frequency", freq)
      .number("start", start);
}

/* ---------------------------------------------------------------------- */

void FixWallDrive::grow_arrays(int nmax)
{
  memory->grow(xorigin, nmax, "wall/drive:xorigin");
}

void FixWallDrive::copy_arrays(int i, int j, int /*delflag*/)
{
  xorigin[j] = xorigin[i];
}

void FixWallDrive::set_arrays(int i)
{
  xorigin[i] = atom->x[i][dim];
}

int FixWallDrive::pack_exchange(int i, double *buf)
{
  buf[0] = xorigin[i];
  return 1;
}

int FixWallDrive::unpack_exchange(int nlocal, double *buf)
{
  xorigin[nlocal] = buf[0];
  return 1;
}

int FixWallDrive::pack_restart(int i, double *buf)
{
  // buf[0] is the count of values this fix stores, as LAMMPS expects
  buf[0] = 2;
  buf[1] = xorigin[i];
  return 2;
}

void FixWallDrive::unpack_restart(int nlocal, int nth)
{
  double **extra = atom->extra;
  int m = 0;
  for (int i = 0; i < nth; i++) m += static_cast<int>(extra[nlocal][m]);
  xorigin[nlocal] = extra[nlocal][m + 1];
}

int FixWallDrive::size_restart(int /*nlocal*/)
{
  return 2;
}

int FixWallDrive::maxsize_restart()
{
  return 2;
}

double FixWallDrive::memory_usage()
{
  return static_cast<double>(atom->nmax) * sizeof(double);
}
