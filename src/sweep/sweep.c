/* The distributed sweep, NMSweepRun(): the fingerprint of its options, the journal
   opened or resumed on rank 0, the rows solved over the ranks (schedule.c), the
   progress on stderr, and at the end one HDF5 file written atomically by rank 0 and
   the journal marked complete (docs/sweep.md). */
#include <stdio.h>
#include <string.h>
#include <unistd.h>

#include "nemamorph/private/sweepimpl.h"

static PetscErrorCode bcast_check(MPI_Comm comm, int err, char *msg, size_t len)
{
  PetscFunctionBeginUser;
  PetscCallMPI(MPI_Bcast(&err, 1, MPI_INT, 0, comm));
  if (err) {
    PetscCallMPI(MPI_Bcast(msg, (int)len, MPI_CHAR, 0, comm));
    SETERRQ(comm, err, "%s", msg);
  }
  PetscFunctionReturn(PETSC_SUCCESS);
}

/*
  NMSweepRun - solve every point of the grid over the ranks of comm and write the
  HDF5 file ro->output. On rank 0, *records holds the npoints records (free with
  NMSweepRecordsDestroy()); elsewhere it is NULL. Collective.
*/
PetscErrorCode NMSweepRun(MPI_Comm comm, const NMSweepSpec *spec, const NMSweepGrid *grid, const NMParams *base, const NMSweepRunOptions *ro, NMSweepRecord **records, NMSweepSummary *sum)
{
  NMSweepRunCtx run;
  char         *options, fp[17], msg[2 * PETSC_MAX_PATH_LEN + 512] = "";
  PetscInt     *row_done;
  int           err = 0;
  PetscReal     t1;

  PetscFunctionBeginUser;
  PetscCall(PetscMemzero(&run, sizeof(run)));
  PetscCall(PetscMemzero(sum, sizeof(*sum)));
  *records = NULL;
  PetscCallMPI(MPI_Comm_dup(comm, &run.comm));
  PetscCallMPI(MPI_Comm_rank(comm, &run.rank));
  PetscCallMPI(MPI_Comm_size(comm, &run.size));
  run.spec = spec;
  run.grid = grid;
  /* the solve options, read once: every point's problem lives on PETSC_COMM_SELF */
  PetscCall(NMSolverCreate(PETSC_COMM_SELF, &run.solver));
  PetscCall(NMSolverSetFromOptions(run.solver));
  PetscCall(NMSolverSetStabilityCheck(run.solver, spec->check));
  run.quiet        = ro->quiet;
  run.tty          = (PetscBool)isatty(2);
  run.journal_path = ro->journal;
  PetscCall(PetscTime(&run.t_start));
  run.t_last = run.t_start;
  PetscCall(NMSweepInitialStateLoad(comm, spec, grid, &run.seed));
  PetscCall(NMSweepRelevantOptions(&options));
  PetscCall(NMSweepFingerprint(spec, grid, options, fp));
  PetscCall(PetscCalloc1(grid->nrows, &row_done));
  PetscCall(PetscCalloc1(run.size, &run.inflight));
  if (run.rank == 0) {
    PetscCall(PetscCalloc1(grid->npoints, &run.records));
    PetscCall(NMSweepJournalOpen(&run, ro, fp, options, row_done, &err, msg, sizeof(msg)));
  }
  PetscCall(PetscFree(options));
  PetscCall(bcast_check(comm, err, msg, sizeof(msg)));
  PetscCallMPI(MPI_Bcast(row_done, (PetscMPIInt)grid->nrows, MPIU_INT, 0, comm));
  PetscCallMPI(MPI_Bcast(&run.resumed, 1, MPIU_INT, 0, comm));
  run.points_done = run.resumed;

  /* the rows to solve, in the same order on every rank */
  PetscCall(NMSweepScheduleRows(&run, row_done));

  if (run.rank == 0) PetscCallAbort(comm, NMSweepRootLoop(&run));
  else PetscCallAbort(comm, NMSweepWorkerLoop(&run));

  /* rank 0 writes the file, then marks the journal complete */
  if (run.rank == 0) {
    PetscErrorCode ierr;
    PetscCall(NMSweepProgress(&run, PETSC_TRUE));
    PetscCall(PetscPushErrorHandler(PetscReturnErrorHandler, NULL));
    ierr = NMSweepWriteHDF5(spec, grid, base, run.records, ro->output);
    PetscCall(PetscPopErrorHandler());
    if (ierr) {
      err = PETSC_ERR_FILE_WRITE;
      snprintf(msg, sizeof(msg), "Option -sweep_output: cannot write %s (the journal %s keeps every point: rerun with -sweep_resume)", ro->output, ro->journal);
    }
    PetscCall(NMSweepJournalClose(&run, (PetscBool)!ierr));
  }
  PetscCall(bcast_check(comm, err, msg, sizeof(msg)));
  PetscCall(PetscTime(&t1));

  sum->npoints        = grid->npoints;
  sum->nrows          = grid->nrows;
  sum->resumed_points = run.resumed;
  sum->solved_points  = grid->npoints - run.resumed;
  sum->wall_time      = t1 - run.t_start;
  sum->nranks         = run.size;
  if (run.rank == 0) {
    for (PetscInt k = 0; k < grid->npoints; k++) {
      const NMSweepState *b = &run.records[k].best;
      if (b->converged && b->stable) sum->stable++;
      if (run.records[k].modes_m_min >= 0 && !b->stable) sum->modes_unstable++; /* -stability_modes: an axisymmetric minimum some m destabilizes */
      if (b->converged) sum->converged++;
      else sum->failed++;
      if (!strcmp(b->state, "error")) sum->errors++;
    }
    *records = run.records;
  }
  PetscCall(PetscFree2(run.assign_values, run.assign_requests));
  PetscCall(PetscFree(run.pending));
  PetscCall(PetscFree(run.inflight));
  PetscCall(PetscFree(row_done));
  PetscCall(PetscFree(run.seed));
  PetscCall(NMSolverDestroy(&run.solver));
  PetscCallMPI(MPI_Comm_free(&run.comm));
  PetscFunctionReturn(PETSC_SUCCESS);
}

/*
  NMSweepRecordsDestroy - free the records NMSweepRun() returned on rank 0.

  Not collective.
*/
PetscErrorCode NMSweepRecordsDestroy(PetscInt count, NMSweepRecord **records)
{
  PetscFunctionBeginUser;
  if (!*records) PetscFunctionReturn(PETSC_SUCCESS);
  for (PetscInt k = 0; k < count; k++) PetscCall(NMSweepRecordReset(&(*records)[k]));
  PetscCall(PetscFree(*records));
  PetscFunctionReturn(PETSC_SUCCESS);
}
