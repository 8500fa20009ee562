/* ----------------------------------------------------------------------
   granwave: fix front/speed

   Every N steps the front vector of a compute wave/front is sampled; per
   row the sample (t, x) enters the sums of a straight-line least-squares
   fit while x lies in [xlo, xhi] and the row's front has never been beyond
   xhi (so a reflection from the far wall is not fitted). Only the sums
   are stored, in restart files too.
------------------------------------------------------------------------- */

#include "fix_front_speed.h"

#include "comm.h"
#include "compute.h"
#include "error.h"
#include "modify.h"
#include "update.h"

#include <cfloat>
#include <cstring>

using namespace LAMMPS_NS;
using namespace FixConst;

/* ---------------------------------------------------------------------- */

FixFrontSpeed::FixFrontSpeed(LAMMPS *lmp, int narg, char **arg) :
    Fix(lmp, narg, arg), front(nullptr), nrows(0), xlo(-DBL_MAX), xhi(DBL_MAX)
{
  if (narg < 5) error->all(FLERR, "Illegal fix front/speed command: expected N c_ID");
  nevery = utils::inumeric(FLERR, arg[3], false, lmp);
  if (nevery <= 0) error->all(FLERR, "Illegal fix front/speed command: N must be > 0");
  if (strncmp(arg[4], "c_", 2) != 0 || !arg[4][2])
    error->all(FLERR, "Illegal fix front/speed command: {} is not c_ID", arg[4]);
  id_front = &arg[4][2];

  int iarg = 5;
  while (iarg < narg) {
    if (strcmp(arg[iarg], "xwindow") == 0) {
      if (iarg + 3 > narg)
        error->all(FLERR, "Illegal fix front/speed command: xwindow needs XLO XHI");
      xlo = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      xhi = utils::numeric(FLERR, arg[iarg + 2], false, lmp);
      if (xlo >= xhi) error->all(FLERR, "Illegal fix front/speed xwindow: XLO must be < XHI");
      iarg += 3;
    } else
      error->all(FLERR, "Illegal fix front/speed command: unknown keyword {}", arg[iarg]);
  }

  const int icompute = modify->find_compute(id_front);
  if (icompute < 0) error->all(FLERR, "Fix front/speed: compute {} does not exist", id_front);
  if (strcmp(modify->compute[icompute]->style, "wave/front") != 0)
    error->all(FLERR, "Fix front/speed: compute {} is not compute wave/front", id_front);
  nrows = modify->compute[icompute]->size_vector;

  sums.assign(static_cast<size_t>(nrows) * granwave::LINE_NSUMS, 0.0);
  passed.assign(nrows, 0);
  clock.start(0.0, update->ntimestep, update->dt);

  array_flag = 1;
  size_array_rows = nrows;
  size_array_cols = 4;
  global_freq = nevery;
  extarray = 0;
  restart_global = 1;
}

/* ---------------------------------------------------------------------- */

int FixFrontSpeed::setmask()
{
  return END_OF_STEP;
}

/* ---------------------------------------------------------------------- */

void FixFrontSpeed::init()
{
  const int icompute = modify->find_compute(id_front);
  if (icompute < 0) error->all(FLERR, "Fix front/speed: compute {} does not exist", id_front);
  front = modify->compute[icompute];
  clock.anchor(update->ntimestep, update->dt);

  // the energy the front compute reads must be tallied on the sample steps
  modify->addstep_compute_all((update->ntimestep / nevery) * nevery + nevery);
}

void FixFrontSpeed::reset_dt()
{
  clock.anchor(update->ntimestep, update->dt);
}

/* ---------------------------------------------------------------------- */

void FixFrontSpeed::end_of_step()
{
  modify->clearstep_compute();
  if (!(front->invoked_flag & Compute::INVOKED_VECTOR)) {
    front->compute_vector();
    front->invoked_flag |= Compute::INVOKED_VECTOR;
  }
  const double t = clock.time(update->ntimestep);
  for (int r = 0; r < nrows; r++) {
    const double x = front->vector[r];
    if (passed[r]) continue;
    if (x > xhi)
      passed[r] = 1;
    else if (x >= xlo)
      granwave::line_fit_add(&sums[static_cast<size_t>(r) * granwave::LINE_NSUMS], t, x);
  }
  modify->addstep_compute(update->ntimestep + nevery);
}

/* ----------------------------------------------------------------------
   row i: fitted front velocity, its standard error, number of samples,
   1 if the front went beyond xhi (the fit spans the whole window)
------------------------------------------------------------------------- */

double FixFrontSpeed::compute_array(int i, int j)
{
  const double *s = &sums[static_cast<size_t>(i) * granwave::LINE_NSUMS];
  if (j == 3) return passed[i];
  if (j == 2) return s[0];
  const granwave::LineFit fit = granwave::line_fit(s);
  return j == 0 ? fit.v : fit.v_error;
}

/* ----------------------------------------------------------------------
   the arguments that define the fits (restart_args.h), the clock time,
   the number of rows, then per row the passed flag and the sums
------------------------------------------------------------------------- */

void FixFrontSpeed::write_restart(FILE *fp)
{
  if (comm->me != 0) return;
  std::vector<double> list = restart_args().encode();
  list.push_back(clock.time(update->ntimestep));
  list.push_back(static_cast<double>(nrows));
  for (int r = 0; r < nrows; r++) {
    list.push_back(passed[r]);
    list.insert(list.end(), &sums[static_cast<size_t>(r) * granwave::LINE_NSUMS],
                &sums[static_cast<size_t>(r + 1) * granwave::LINE_NSUMS]);
  }
  const int size = static_cast<int>(list.size() * sizeof(double));
  fwrite(&size, sizeof(int), 1, fp);
  fwrite(list.data(), sizeof(double), list.size(), fp);
}

void FixFrontSpeed::restart(char *buf)
{
  const double *list = granwave::restart_state(restart_args(), buf, "fits", [&](auto why) {
    error->all(FLERR, "Fix front/speed {}: {}", id, why);
  });
  if (static_cast<int>(list[1]) != nrows)
    error->all(FLERR, "Fix front/speed {}: restart file has {} rows, compute {} has {}", id,
               static_cast<int>(list[1]), id_front, nrows);
  clock.start(list[0], update->ntimestep, update->dt);
  int m = 2;
  for (int r = 0; r < nrows; r++) {
    passed[r] = static_cast<int>(list[m++]);
    for (int k = 0; k < granwave::LINE_NSUMS; k++)
      sums[static_cast<size_t>(r) * granwave::LINE_NSUMS + k] = list[m++];
  }
}

// N only thins the samples of the same front: not part of the definition
granwave::RestartArgs FixFrontSpeed::restart_args() const
{
  return granwave::RestartArgs()
      .text("front compute", "c_" + id_front)
      .number("xwindow XLO", xlo)
      .number("xwindow XHI", xhi);
}
