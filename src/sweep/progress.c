/* The progress of a sweep on stderr (rank 0, docs/sweep.md "Progress and summary"). */
#include <stdio.h>
#include <string.h>

#include "nemamorph/private/sweepimpl.h"

static void format_duration(double s, char *out, size_t len)
{
  if (!(s >= 0) || s > 1e8) snprintf(out, len, "?");
  else if (s < 60) snprintf(out, len, "%.0fs", s);
  else if (s < 3600) snprintf(out, len, "%dm%02ds", (int)(s / 60), (int)s % 60);
  else snprintf(out, len, "%dh%02dm", (int)(s / 3600), ((int)s % 3600) / 60);
}

static PetscInt points_now(const NMSweepRunCtx *run)
{
  PetscInt done = run->points_done;
  for (PetscMPIInt r = 0; r < run->size; r++) done += run->inflight[r];
  return PetscMin(done, run->grid->npoints);
}

/*
  NMSweepProgress - the progress line on stderr (rank 0): points done, rate, time
  left; on a terminal rewritten in place at most every 0.25 s, otherwise a line at
  most every 5 s; always when final.

  Not collective.
*/
PetscErrorCode NMSweepProgress(NMSweepRunCtx *run, PetscBool final)
{
  PetscReal now;
  char      line[256], left[32], took[32];

  PetscFunctionBeginUser;
  if (run->quiet) PetscFunctionReturn(PETSC_SUCCESS);
  PetscCall(PetscTime(&now));
  if (!final && now - run->t_last < (run->tty ? 0.25 : 5.0)) PetscFunctionReturn(PETSC_SUCCESS);
  run->t_last           = now;
  const PetscInt  total = run->grid->npoints, done = points_now(run);
  const PetscReal el   = now - run->t_start;
  const PetscReal rate = el > 0 ? (done - run->resumed) / el : 0.0;
  format_duration(rate > 0 ? (total - done) / rate : -1, left, sizeof(left));
  format_duration(el, took, sizeof(took));
  if (final) snprintf(line, sizeof(line), "sweep: %" PetscInt_FMT "/%" PetscInt_FMT " points done in %s (%.2f points/s, %" PetscInt_FMT " resumed)", done, total, took, (double)rate, run->resumed);
  else snprintf(line, sizeof(line), "sweep: %" PetscInt_FMT "/%" PetscInt_FMT " points (%.1f%%), %.2f points/s, %s elapsed, %s left", done, total, 100.0 * done / PetscMax(total, 1), (double)rate, took, left);
  if (run->tty) {
    const int w = (int)strlen(line);
    fprintf(stderr, "\r%s%*s", line, run->last_width > w ? run->last_width - w : 0, "");
    run->last_width = w;
    if (final) fputc('\n', stderr);
  } else fprintf(stderr, "%s\n", line);
  fflush(stderr);
  PetscFunctionReturn(PETSC_SUCCESS);
}
