/* The rows of a sweep over the ranks (docs/sweep.md "Why the results do not depend
   on the number of ranks"): rows are handed out dynamically, longest first; every
   rank other than 0 starts with two rows and asks for one more each time it returns
   one, as journal text; rank 0 solves rows too and serves the others between its
   points. Every row is solved on PETSC_COMM_SELF. With -sweep_store_fields, the
   answers' states of a row follow its text as a second message of reals
   (TAG_FIELDS), which the journal does not keep. */
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "nemamorph/private/sweepimpl.h"

enum { TAG_TICK = 101, TAG_RESULT = 102, TAG_ASSIGN = 103, TAG_FIELDS = 104 };

/* The reals of one point in a row's fields message: a flag (1: the point has a
   state), then NMSweepRecord.fields (NM_SWEEP_FIELD_HEAD + 2 (n + 1) reals). */
static PetscInt fields_stride(const NMSweepGrid *grid, PetscInt first)
{
  return 1 + NM_SWEEP_FIELD_HEAD + 2 * (grid->params[first].n + 1);
}

/* The fields of a row's records into one buffer of count strides (PetscFree it). */
static PetscErrorCode pack_fields(const NMSweepRecord *recs, PetscInt count, PetscInt stride, PetscReal **buf)
{
  PetscFunctionBeginUser;
  PetscCall(PetscCalloc1(count * stride, buf));
  for (PetscInt i = 0; i < count; i++) {
    if (!recs[i].fields) continue;
    (*buf)[i * stride] = 1.0;
    PetscCall(PetscArraycpy(*buf + i * stride + 1, recs[i].fields, stride - 1));
  }
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* Rank 0: the fields of row `row` from its buffer into the records kept. */
static PetscErrorCode unpack_fields(NMSweepRunCtx *run, PetscInt row, const PetscReal *buf)
{
  const PetscInt first = run->grid->row_start[row], count = run->grid->row_start[row + 1] - first, stride = fields_stride(run->grid, first);

  PetscFunctionBeginUser;
  for (PetscInt i = 0; i < count; i++) {
    NMSweepRecord *rec = &run->records[first + i];
    PetscCall(PetscFree(rec->fields));
    if (buf[i * stride] != 1.0) continue;
    PetscCall(PetscMalloc1(stride - 1, &rec->fields));
    PetscCall(PetscArraycpy(rec->fields, buf + i * stride + 1, stride - 1));
  }
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* Rank 0: the fields message that follows the text of row `row` from `source`. */
static PetscErrorCode receive_fields(NMSweepRunCtx *run, PetscMPIInt source, PetscInt row)
{
  const PetscInt first = run->grid->row_start[row], count = run->grid->row_start[row + 1] - first, stride = fields_stride(run->grid, first);
  PetscReal     *buf;

  PetscFunctionBeginUser;
  PetscCall(PetscMalloc1(count * stride, &buf));
  PetscCallMPI(MPI_Recv(buf, (PetscMPIInt)(count * stride), MPIU_REAL, source, TAG_FIELDS, run->comm, MPI_STATUS_IGNORE));
  PetscCall(unpack_fields(run, row, buf));
  PetscCall(PetscFree(buf));
  PetscFunctionReturn(PETSC_SUCCESS);
}

static PetscErrorCode send_assign(NMSweepRunCtx *run, PetscMPIInt dest)
{
  PetscFunctionBeginUser;
  run->assign_values[run->nassign] = run->next < run->npending ? (int)run->pending[run->next++] : -1;
  PetscCallMPI(MPI_Isend(&run->assign_values[run->nassign], 1, MPI_INT, dest, TAG_ASSIGN, run->comm, &run->assign_requests[run->nassign]));
  run->nassign++;
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* Rank 0: handle every message that has arrived (ticks and finished rows). */
static PetscErrorCode serve(NMSweepRunCtx *run, PetscBool *any)
{
  PetscFunctionBeginUser;
  *any = PETSC_FALSE;
  for (;;) {
    int        flag;
    MPI_Status st;
    PetscCallMPI(MPI_Iprobe(MPI_ANY_SOURCE, MPI_ANY_TAG, run->comm, &flag, &st));
    if (!flag) break;
    *any = PETSC_TRUE;
    if (st.MPI_TAG == TAG_TICK) {
      int one;
      PetscCallMPI(MPI_Recv(&one, 1, MPI_INT, st.MPI_SOURCE, TAG_TICK, run->comm, MPI_STATUS_IGNORE));
      run->inflight[st.MPI_SOURCE]++;
    } else if (st.MPI_TAG == TAG_RESULT) {
      int   count;
      char *text;
      PetscCallMPI(MPI_Get_count(&st, MPI_CHAR, &count));
      PetscCall(PetscMalloc1((size_t)count + 1, &text));
      PetscCallMPI(MPI_Recv(text, count, MPI_CHAR, st.MPI_SOURCE, TAG_RESULT, run->comm, MPI_STATUS_IGNORE));
      text[count] = '\0';
      /* the row is the one of the first line */
      NMSweepRecord rec;
      PetscBool     ok;
      PetscCall(PetscMemzero(&rec, sizeof(rec)));
      PetscCall(NMSweepRecordParse(text, &rec, &ok));
      PetscCheck(ok, PETSC_COMM_SELF, PETSC_ERR_PLIB, "Rank %d sent an unreadable row", (int)st.MPI_SOURCE);
      PetscCall(NMSweepAcceptRow(run, text, (size_t)count, rec.row));
      if (run->spec->store_fields) PetscCall(receive_fields(run, st.MPI_SOURCE, rec.row));
      PetscCall(NMSweepRecordReset(&rec));
      PetscCall(PetscFree(text));
      run->inflight[st.MPI_SOURCE] = 0;
      PetscCall(send_assign(run, st.MPI_SOURCE));
    } else SETERRQ(PETSC_COMM_SELF, PETSC_ERR_PLIB, "Unexpected message tag %d", st.MPI_TAG);
  }
  PetscFunctionReturn(PETSC_SUCCESS);
}

static PetscErrorCode poll_root(void *ctx, PetscBool point_done)
{
  NMSweepRunCtx *run = (NMSweepRunCtx *)ctx;
  PetscBool      any;

  PetscFunctionBeginUser;
  if (point_done) run->inflight[0]++;
  if (run->size > 1) PetscCall(serve(run, &any));
  PetscCall(NMSweepProgress(run, PETSC_FALSE));
  PetscFunctionReturn(PETSC_SUCCESS);
}

static PetscErrorCode keep_send(NMSweepRunCtx *run, char *buffer, MPI_Request req)
{
  PetscFunctionBeginUser;
  if (run->nsend == run->cap_send) {
    MPI_Request *r;
    char       **b;
    run->cap_send = run->cap_send ? 2 * run->cap_send : 256;
    PetscCall(PetscMalloc2(run->cap_send, &r, run->cap_send, &b));
    if (run->nsend) {
      PetscCall(PetscArraycpy(r, run->send_requests, run->nsend));
      PetscCall(PetscArraycpy(b, run->send_buffers, run->nsend));
    }
    PetscCall(PetscFree2(run->send_requests, run->send_buffers));
    run->send_requests = r;
    run->send_buffers  = b;
  }
  run->send_requests[run->nsend] = req;
  run->send_buffers[run->nsend]  = buffer;
  run->nsend++;
  PetscFunctionReturn(PETSC_SUCCESS);
}

static const int tick_value = 1;

static PetscErrorCode poll_worker(void *ctx, PetscBool point_done)
{
  NMSweepRunCtx *run = (NMSweepRunCtx *)ctx;
  MPI_Request    req;

  PetscFunctionBeginUser;
  if (!point_done) PetscFunctionReturn(PETSC_SUCCESS);
  PetscCallMPI(MPI_Isend((void *)&tick_value, 1, MPI_INT, 0, TAG_TICK, run->comm, &req));
  PetscCall(keep_send(run, NULL, req));
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* Solve one row and return its records as journal text, and with
   -sweep_store_fields their fields (pack_fields(); else *fields is NULL). */
static PetscErrorCode solve_row(NMSweepRunCtx *run, PetscInt row, NMSweepPoll poll, char **text, size_t *len, PetscReal **fields)
{
  const PetscInt first = run->grid->row_start[row], count = run->grid->row_start[row + 1] - first;
  NMSweepRecord *recs;
  size_t         total = 0;

  PetscFunctionBeginUser;
  PetscCall(PetscCalloc1(count, &recs));
  PetscCall(NMSweepSolveSegment(run->solver, run->spec, run->grid, first, count, run->seed, recs, poll, run));
  *fields = NULL;
  if (run->spec->store_fields) PetscCall(pack_fields(recs, count, fields_stride(run->grid, first), fields));
  char **lines;
  PetscCall(PetscMalloc1(count, &lines));
  for (PetscInt i = 0; i < count; i++) {
    PetscCall(NMSweepRecordFormat(&recs[i], &lines[i]));
    total += strlen(lines[i]);
    PetscCall(NMSweepRecordReset(&recs[i]));
  }
  PetscCall(PetscMalloc1(total + 1, text));
  *len = 0;
  for (PetscInt i = 0; i < count; i++) {
    const size_t l = strlen(lines[i]);
    memcpy(*text + *len, lines[i], l);
    *len += l;
    PetscCall(PetscFree(lines[i]));
  }
  (*text)[*len] = '\0';
  PetscCall(PetscFree(lines));
  PetscCall(PetscFree(recs));
  PetscFunctionReturn(PETSC_SUCCESS);
}

/*
  NMSweepRootLoop - rank 0: solve rows from the pending list, serving the other
  ranks between points, until every pending row is done.

  Not collective (rank 0 of the run's communicator).
*/
PetscErrorCode NMSweepRootLoop(NMSweepRunCtx *run)
{
  PetscFunctionBeginUser;
  while (run->next < run->npending) {
    const PetscInt row = run->pending[run->next++];
    char          *text;
    size_t         len;
    PetscReal     *fields;
    PetscCall(solve_row(run, row, poll_root, &text, &len, &fields));
    run->inflight[0] = 0;
    PetscCall(NMSweepAcceptRow(run, text, len, row));
    if (fields) PetscCall(unpack_fields(run, row, fields));
    PetscCall(PetscFree(fields));
    PetscCall(PetscFree(text));
    PetscCall(NMSweepProgress(run, PETSC_FALSE));
  }
  while (run->rows_done < run->npending) {
    PetscBool any;
    PetscCall(serve(run, &any));
    if (!any) {
      struct timespec ts = {0, 5000000};
      nanosleep(&ts, NULL);
    }
    PetscCall(NMSweepProgress(run, PETSC_FALSE));
  }
  if (run->nassign) PetscCallMPI(MPI_Waitall((int)run->nassign, run->assign_requests, MPI_STATUSES_IGNORE));
  PetscFunctionReturn(PETSC_SUCCESS);
}

/*
  NMSweepWorkerLoop - a rank other than 0: solve two rows fixed in advance, then one
  more per finished row, as rank 0 hands them out, sending every row back as journal
  text.

  Not collective (one rank of the run's communicator).
*/
PetscErrorCode NMSweepWorkerLoop(NMSweepRunCtx *run)
{
  PetscInt       queue[2], nqueue = 0, outstanding = 0;
  const PetscInt w = run->rank - 1, nworkers = run->size - 1;

  PetscFunctionBeginUser;
  /* the first two rows of every worker are fixed in advance; then one per finished row */
  for (PetscInt k = 0; k < 2; k++)
    if (w + k * nworkers < run->npending) queue[nqueue++] = run->pending[w + k * nworkers];
  while (nqueue > 0 || outstanding > 0) {
    if (nqueue == 0) {
      int v;
      PetscCallMPI(MPI_Recv(&v, 1, MPI_INT, 0, TAG_ASSIGN, run->comm, MPI_STATUS_IGNORE));
      outstanding--;
      if (v >= 0) queue[nqueue++] = v;
      continue;
    }
    const PetscInt row = queue[0];
    char          *text;
    size_t         len;
    PetscReal     *fields;
    MPI_Request    req;
    queue[0] = queue[1];
    nqueue--;
    PetscCall(solve_row(run, row, poll_worker, &text, &len, &fields));
    PetscCallMPI(MPI_Isend(text, (int)len, MPI_CHAR, 0, TAG_RESULT, run->comm, &req));
    PetscCall(keep_send(run, text, req));
    if (fields) {
      /* after the text: rank 0 receives it right after the text (messages of one sender do not overtake) */
      const PetscInt first = run->grid->row_start[row], count = run->grid->row_start[row + 1] - first;
      PetscCallMPI(MPI_Isend(fields, (PetscMPIInt)(count * fields_stride(run->grid, first)), MPIU_REAL, 0, TAG_FIELDS, run->comm, &req));
      PetscCall(keep_send(run, (char *)fields, req));
    }
    outstanding++;
    for (;;) {
      int flag, v;
      PetscCallMPI(MPI_Iprobe(0, TAG_ASSIGN, run->comm, &flag, MPI_STATUS_IGNORE));
      if (!flag) break;
      PetscCallMPI(MPI_Recv(&v, 1, MPI_INT, 0, TAG_ASSIGN, run->comm, MPI_STATUS_IGNORE));
      outstanding--;
      if (v >= 0) queue[nqueue++] = v;
    }
  }
  if (run->nsend) PetscCallMPI(MPI_Waitall((int)run->nsend, run->send_requests, MPI_STATUSES_IGNORE));
  for (PetscInt k = 0; k < run->nsend; k++) PetscCall(PetscFree(run->send_buffers[k]));
  PetscCall(PetscFree2(run->send_requests, run->send_buffers));
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* Longest rows first (ties by index): the ranks finish close together. */
static const NMSweepGrid *sort_grid;
static int                compare_rows(const void *a, const void *b)
{
  const PetscInt ra = *(const PetscInt *)a, rb = *(const PetscInt *)b;
  const PetscInt la = sort_grid->row_start[ra + 1] - sort_grid->row_start[ra], lb = sort_grid->row_start[rb + 1] - sort_grid->row_start[rb];
  if (la != lb) return la > lb ? -1 : 1;
  return (ra > rb) - (ra < rb);
}

/*
  NMSweepScheduleRows - the rows to solve (those not done), longest first, in the
  same order on every rank; the first two per rank other than 0 are theirs in
  advance, rank 0 hands out the rest.

  Not collective (every rank computes the same list).
*/
PetscErrorCode NMSweepScheduleRows(NMSweepRunCtx *run, const PetscInt *row_done)
{
  const NMSweepGrid *grid = run->grid;

  PetscFunctionBeginUser;
  PetscCall(PetscMalloc1(grid->nrows, &run->pending));
  for (PetscInt r = 0; r < grid->nrows; r++)
    if (!row_done[r]) run->pending[run->npending++] = r;
  sort_grid = grid;
  qsort(run->pending, (size_t)run->npending, sizeof(PetscInt), compare_rows);
  run->next = run->size > 1 ? PetscMin(run->npending, 2 * (run->size - 1)) : 0;
  PetscCall(PetscMalloc2(run->npending + 1, &run->assign_values, run->npending + 1, &run->assign_requests));
  PetscFunctionReturn(PETSC_SUCCESS);
}
