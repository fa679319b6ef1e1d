/* Private declarations of the sweep's run (src/sweep/): the state of a run on every
   rank, and the pieces NMSweepRun() is made of, one file each: the fingerprint of the
   options (fingerprint.c), the progress lines (progress.c), the journal and resume
   (journal.c), the checked journal lines (record.c), the rows handed out over the
   ranks (schedule.c), the stored state a sweep starts from (initial_state.c). Not installed. */
#ifndef NEMAMORPH_PRIVATE_SWEEPIMPL_H
#define NEMAMORPH_PRIVATE_SWEEPIMPL_H

#include <stdio.h>

#include "nemamorph/sweep.h"

/* The state of a run on one rank: rank 0 solves rows, serves the others, journals
   and keeps every record; the other ranks solve the rows they are handed. */
typedef struct {
  MPI_Comm           comm; /* a private duplicate for the sweep's messages */
  PetscMPIInt        rank, size;
  const NMSweepSpec *spec;
  const NMSweepGrid *grid;
  NMSolver           solver; /* on PETSC_COMM_SELF, its options read once for the whole run */
  PetscScalar       *seed;   /* -sweep_initial_state: every row's first point is also continued from it (NULL: none) */
  /* rank 0 */
  NMSweepRecord *records;
  FILE          *journal; /* its descriptor holds the journal's write lock (fcntl) */
  const char    *journal_path;
  PetscInt      *pending, npending, next, rows_done;
  PetscInt       points_done; /* in finished rows, resumed ones included */
  PetscInt       resumed;
  PetscInt      *inflight; /* per rank: points of the row in progress */
  int           *assign_values;
  MPI_Request   *assign_requests;
  PetscInt       nassign;
  /* progress */
  PetscBool quiet, tty;
  PetscReal t_start, t_last;
  int       last_width;
  /* workers */
  MPI_Request *send_requests;
  char       **send_buffers;
  PetscInt     nsend, cap_send;
} NMSweepRunCtx;

/* fingerprint.c: what must agree for a journal to be resumed */
PETSC_INTERN PetscErrorCode NMSweepRelevantOptions(char **options);
PETSC_INTERN PetscErrorCode NMSweepFingerprint(const NMSweepSpec *, const NMSweepGrid *, const char *options, char fingerprint[17]);
#define NM_SWEEP_HASH_BASIS 14695981039346656037ULL
PETSC_INTERN unsigned long long NMSweepHash(unsigned long long h, const void *data, size_t len);

/* progress.c: the progress line on stderr (rank 0) */
PETSC_INTERN PetscErrorCode NMSweepProgress(NMSweepRunCtx *, PetscBool final);

/* record.c: a journal line's checksum, and the line checked and parsed (jansson) */
struct json_t;
PETSC_INTERN PetscErrorCode NMSweepLineSeal(char **text, size_t *len);
PETSC_INTERN PetscErrorCode NMSweepLineLoad(const char *line, size_t len, struct json_t **obj, char *why, size_t whylen);
PETSC_INTERN PetscErrorCode NMSweepRecordFromJson(const struct json_t *obj, NMSweepRecord *, char *why, size_t whylen);
PETSC_INTERN int            NMSweepJsonGetString(const struct json_t *obj, const char *key, const char *where, char *out, size_t size, char *why, size_t whylen);

/* journal.c: the journal of finished rows (rank 0), locked for the whole run */
PETSC_INTERN PetscErrorCode NMSweepJournalOpen(NMSweepRunCtx *, const NMSweepRunOptions *, const char *fingerprint, const char *options, PetscInt *row_done, int *err, char *msg, size_t msglen);
PETSC_INTERN PetscErrorCode NMSweepAcceptRow(NMSweepRunCtx *, const char *text, size_t len, PetscInt row);
PETSC_INTERN PetscErrorCode NMSweepJournalClose(NMSweepRunCtx *, PetscBool complete);

/* initial_state.c: the state of -sweep_initial_state, read by rank 0, on every rank */
PETSC_INTERN PetscErrorCode NMSweepInitialStateLoad(MPI_Comm, const NMSweepSpec *, const NMSweepGrid *, PetscScalar **seed);

/* schedule.c: the rows over the ranks */
PETSC_INTERN PetscErrorCode NMSweepScheduleRows(NMSweepRunCtx *, const PetscInt *row_done);
PETSC_INTERN PetscErrorCode NMSweepRootLoop(NMSweepRunCtx *);
PETSC_INTERN PetscErrorCode NMSweepWorkerLoop(NMSweepRunCtx *);

#endif
