/* The distributed sweep: rows (continuation segments) handed out to the ranks,
   each solved on PETSC_COMM_SELF; rank 0 also solves, receives every finished row
   as journal lines, appends them to the journal (flushed and fsync'd), keeps the
   records, shows the progress, and at the end writes one HDF5 file atomically
   (docs/sweep.md). */
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

#include "nemamorph/sweep.h"

#define NM_JOURNAL_FORMAT "nemamorph-sweep-1"

enum { TAG_TICK = 101, TAG_RESULT = 102, TAG_ASSIGN = 103 };

/* ---- the fingerprint of a sweep: what must agree for a journal to be resumed ---- */

/* Options that change no result: left out of the fingerprint. */
static PetscBool option_ignored(const char *name)
{
  static const char *const exact[]  = {"sweep_output", "sweep_journal", "sweep_resume", "sweep_overwrite", "sweep_quiet", "summary_format", "help", "h", "info", "history", "version", NULL};
  static const char *const prefix[] = {"log_", "malloc", "options_", "tao_monitor", "tao_view", "tao_converged_reason", "memory_", "check_pointer", NULL};

  for (const char *const *e = exact; *e; e++)
    if (!strcmp(name, *e)) return PETSC_TRUE;
  for (const char *const *p = prefix; *p; p++)
    if (!strncmp(name, *p, strlen(*p))) return PETSC_TRUE;
  return PETSC_FALSE;
}

static int compare_strings(const void *a, const void *b)
{
  return strcmp(*(char *const *)a, *(char *const *)b);
}

/* Every option of the run that may change a result, "-name value" sorted by name. */
static PetscErrorCode relevant_options(char **out)
{
  char    *all, **entries;
  size_t   len, used = 0;
  PetscInt count = 0;

  PetscFunctionBeginUser;
  PetscCall(PetscOptionsGetAll(NULL, &all));
  len = strlen(all);
  PetscCall(PetscCalloc1(len + 2, &entries));
  /* split into entries "-name value ...": a name is a token "-" + letter or "_" */
  for (const char *p = all; *p;) {
    while (*p == ' ') p++;
    if (!*p) break;
    const char     *q    = p;
    const PetscBool name = (PetscBool)(p[0] == '-' && (p[1] == '_' || (p[1] >= 'a' && p[1] <= 'z') || (p[1] >= 'A' && p[1] <= 'Z')));
    while (*q && *q != ' ') q++;
    if (name || count == 0) {
      PetscCall(PetscCalloc1(len + 1, &entries[count]));
      count++;
    } else strcat(entries[count - 1], " ");
    strncat(entries[count - 1], p, (size_t)(q - p));
    p = q;
  }
  qsort(entries, (size_t)count, sizeof(char *), compare_strings);
  PetscCall(PetscMalloc1(len + 2, out));
  (*out)[0] = '\0';
  for (PetscInt k = 0; k < count; k++) {
    char name[256];
    if (sscanf(entries[k], "-%255[^ ]", name) == 1 && !option_ignored(name)) {
      const size_t l = strlen(entries[k]);
      if (used) (*out)[used++] = ' ';
      memcpy(*out + used, entries[k], l);
      used += l;
      (*out)[used] = '\0';
    }
    PetscCall(PetscFree(entries[k]));
  }
  PetscCall(PetscFree(entries));
  PetscCall(PetscFree(all));
  PetscFunctionReturn(PETSC_SUCCESS);
}

static unsigned long long fnv1a(unsigned long long h, const void *data, size_t len)
{
  const unsigned char *p = (const unsigned char *)data;
  for (size_t k = 0; k < len; k++) {
    h ^= p[k];
    h *= 1099511628211ULL;
  }
  return h;
}

static PetscErrorCode fingerprint(const NMSweepSpec *spec, const NMSweepGrid *grid, const char *options, char out[17])
{
  unsigned long long h = 14695981039346656037ULL;

  PetscFunctionBeginUser;
  h = fnv1a(h, options, strlen(options));
  h = fnv1a(h, grid->row_start, sizeof(PetscInt) * (size_t)(grid->nrows + 1));
  h = fnv1a(h, grid->values, sizeof(PetscReal) * (size_t)grid->npoints * NM_SWEEP_NVALUES);
  for (PetscInt k = 0; k < grid->npoints; k++) {
    const NMParams *p    = &grid->params[k];
    const long      e[5] = {(long)p->n, (long)p->grid, (long)p->bc_slope, (long)p->bc_phase, (long)p->phase_mode};
    h                    = fnv1a(h, e, sizeof(e));
    h                    = fnv1a(h, &p->gauge_margin, sizeof(p->gauge_margin));
  }
  {
    const long e[4] = {(long)spec->starts, (long)spec->flat_stability, (long)spec->reverse, (long)spec->branches};
    h               = fnv1a(h, e, sizeof(e));
  }
  snprintf(out, 17, "%016llx", h);
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* ---- the state of a run ---- */

typedef struct {
  MPI_Comm           comm; /* a private duplicate for the sweep's messages */
  PetscMPIInt        rank, size;
  const NMSweepSpec *spec;
  const NMSweepGrid *grid;
  /* rank 0 */
  NMSweepRecord *records;
  FILE          *journal;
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
} Run;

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

/* ---- progress on stderr (rank 0) ---- */

static void format_duration(double s, char *out, size_t len)
{
  if (!(s >= 0) || s > 1e8) snprintf(out, len, "?");
  else if (s < 60) snprintf(out, len, "%.0fs", s);
  else if (s < 3600) snprintf(out, len, "%dm%02ds", (int)(s / 60), (int)s % 60);
  else snprintf(out, len, "%dh%02dm", (int)(s / 3600), ((int)s % 3600) / 60);
}

static PetscInt points_now(const Run *run)
{
  PetscInt done = run->points_done;
  for (PetscMPIInt r = 0; r < run->size; r++) done += run->inflight[r];
  return PetscMin(done, run->grid->npoints);
}

static PetscErrorCode progress(Run *run, PetscBool final)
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

/* ---- the journal (rank 0) ---- */

static PetscErrorCode journal_append(Run *run, const char *text, size_t len)
{
  PetscFunctionBeginUser;
  PetscCheck(fwrite(text, 1, len, run->journal) == len && fflush(run->journal) == 0 && fsync(fileno(run->journal)) == 0, PETSC_COMM_SELF, PETSC_ERR_FILE_WRITE, "Option -sweep_journal: cannot write %s (%s)", run->journal_path, strerror(errno));
  PetscFunctionReturn(PETSC_SUCCESS);
}

static PetscBool values_match(const NMSweepGrid *grid, const NMSweepRecord *rec)
{
  if (rec->index < 0 || rec->index >= grid->npoints) return PETSC_FALSE;
  for (int v = 0; v < NM_SWEEP_NVALUES; v++) {
    const PetscReal a = rec->values[v], b = grid->values[rec->index * NM_SWEEP_NVALUES + v];
    if (!(a == b || (PetscIsNanReal(a) && PetscIsNanReal(b)))) return PETSC_FALSE;
  }
  return PETSC_TRUE;
}

/* Store the record lines of text (one finished row) in run->records. */
static PetscErrorCode store_lines(Run *run, const char *text)
{
  NMSweepRecord rec;

  PetscFunctionBeginUser;
  PetscCall(PetscMemzero(&rec, sizeof(rec)));
  for (const char *line = text; *line;) {
    const char *end = strchr(line, '\n');
    PetscBool   ok;
    PetscCall(NMSweepRecordParse(line, &rec, &ok));
    PetscCheck(ok && values_match(run->grid, &rec), PETSC_COMM_SELF, PETSC_ERR_PLIB, "A finished row sent an unreadable record: %.80s", line);
    PetscCall(NMSweepRecordReset(&run->records[rec.index]));
    run->records[rec.index] = rec;
    PetscCall(PetscMemzero(&rec, sizeof(rec)));
    if (!end) break;
    line = end + 1;
  }
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* A finished row arrives (from any rank): journal it, keep it. */
static PetscErrorCode accept_row(Run *run, const char *text, size_t len, PetscInt row)
{
  PetscFunctionBeginUser;
  PetscCall(journal_append(run, text, len));
  PetscCall(store_lines(run, text));
  run->rows_done++;
  run->points_done += run->grid->row_start[row + 1] - run->grid->row_start[row];
  PetscFunctionReturn(PETSC_SUCCESS);
}

static PetscErrorCode read_file(const char *path, char **buf, size_t *len, PetscBool *exists)
{
  FILE       *fp = fopen(path, "rb");
  struct stat st;

  PetscFunctionBeginUser;
  *buf    = NULL;
  *len    = 0;
  *exists = (PetscBool)(fp != NULL);
  if (!fp) PetscFunctionReturn(PETSC_SUCCESS);
  if (fstat(fileno(fp), &st) == 0) {
    PetscCall(PetscMalloc1((size_t)st.st_size + 1, buf));
    *len         = fread(*buf, 1, (size_t)st.st_size, fp);
    (*buf)[*len] = '\0';
  }
  fclose(fp);
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* What a journal file holds. */
typedef struct {
  PetscBool exists, ours, header, same, complete; /* ours: the file starts as a journal of this format (its header may be cut) */
  PetscInt  nrecords, bad_line;                   /* bad_line: 1-based number of a line that is no record of this sweep, or 0 */
  size_t    keep;                                 /* bytes up to the end of the last complete record line */
} JournalScan;

static PetscErrorCode scan_journal(Run *run, const char *buf, size_t len, const char *fp, PetscBool store, JournalScan *js)
{
  NMSweepRecord rec;
  const char   *line = buf;

  PetscFunctionBeginUser;
  PetscCall(PetscMemzero(&rec, sizeof(rec)));
  js->header = js->same = js->complete = PETSC_FALSE;
  js->ours                             = (PetscBool)(len >= strlen("{\"journal\":\"" NM_JOURNAL_FORMAT "\"") && !strncmp(buf, "{\"journal\":\"" NM_JOURNAL_FORMAT "\"", strlen("{\"journal\":\"" NM_JOURNAL_FORMAT "\"")));
  js->nrecords                         = 0;
  js->bad_line                         = 0;
  js->keep                             = 0;
  for (PetscInt lineno = 0; line < buf + len; lineno++) {
    const char *end = strchr(line, '\n');
    if (!end) break; /* a line cut by a crash: dropped */
    if (lineno == 0) {
      const char *f = strstr(line, "\"fingerprint\":\"");
      js->header    = (PetscBool)(js->ours && f && f + 32 < end && end[-1] == '}');
      if (!js->header) break;
      js->same = (PetscBool)(!strncmp(f + 15, fp, 16) && f[31] == '"');
      js->keep = (size_t)(end + 1 - buf);
    } else if (!strncmp(line, "{\"complete\":true", 16)) {
      js->complete = PETSC_TRUE;
    } else if (!js->same || !store) {
      if (!strncmp(line, "{\"index\":", 9)) js->nrecords++; /* another sweep's, or only counted */
    } else {
      PetscBool ok;
      PetscCall(NMSweepRecordParse(line, &rec, &ok));
      if (!ok || !values_match(run->grid, &rec)) {
        js->bad_line = lineno + 1;
        break;
      }
      js->nrecords++;
      js->keep = (size_t)(end + 1 - buf);
      if (store) {
        PetscCall(NMSweepRecordReset(&run->records[rec.index]));
        run->records[rec.index] = rec; /* a later line of the same point wins */
        PetscCall(PetscMemzero(&rec, sizeof(rec)));
      }
    }
    line = end + 1;
  }
  PetscCall(NMSweepRecordReset(&rec));
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* Rank 0: read (resume) or start the journal; mark the finished rows. Errors come
   back as a message, so that every rank can report them. */
static PetscErrorCode journal_open(Run *run, const NMSweepRunOptions *ro, const char *fp, const char *options, PetscInt *row_done, int *err, char *msg, size_t msglen)
{
  char       *buf;
  size_t      len;
  JournalScan js;

  PetscFunctionBeginUser;
  *err = 0;
  PetscCall(PetscMemzero(&js, sizeof(js)));
  PetscCall(read_file(ro->journal, &buf, &len, &js.exists));
  if (js.exists && len > 0) PetscCall(scan_journal(run, buf, len, fp, ro->resume, &js));
  PetscCall(PetscFree(buf));
  if (ro->resume && js.exists && len > 0 && js.header && js.same && js.bad_line) {
    *err = PETSC_ERR_FILE_UNEXPECTED;
    snprintf(msg, msglen, "Option -sweep_resume: line %" PetscInt_FMT " of the journal %s is not a record of this sweep", js.bad_line, ro->journal);
    PetscFunctionReturn(PETSC_SUCCESS);
  }
  if (ro->resume && js.exists && len > 0 && js.header && js.same) {
    /* keep the complete rows; drop a cut tail line and the end marker */
    for (PetscInt r = 0; r < run->grid->nrows; r++) {
      PetscBool all = PETSC_TRUE;
      for (PetscInt k = run->grid->row_start[r]; k < run->grid->row_start[r + 1]; k++)
        if (!run->records[k].minima) all = PETSC_FALSE;
      row_done[r] = all;
      for (PetscInt k = run->grid->row_start[r]; k < run->grid->row_start[r + 1]; k++) {
        if (all) run->resumed++;
        else PetscCall(NMSweepRecordReset(&run->records[k]));
      }
    }
    if (truncate(ro->journal, (off_t)js.keep)) {
      *err = PETSC_ERR_FILE_WRITE;
      snprintf(msg, msglen, "Option -sweep_journal: cannot truncate %s (%s)", ro->journal, strerror(errno));
      PetscFunctionReturn(PETSC_SUCCESS);
    }
    run->journal = fopen(ro->journal, "ab");
  } else {
    if (ro->resume && js.exists && len > 0 && js.header && !js.same) {
      *err = PETSC_ERR_USER_INPUT;
      snprintf(msg, msglen, "Option -sweep_resume: the journal %s belongs to another sweep (different points or options; its first line lists them); use the same options, or start over with -sweep_overwrite and without -sweep_resume", ro->journal);
      PetscFunctionReturn(PETSC_SUCCESS);
    }
    /* a journal whose header was cut by a crash holds nothing: it is started afresh */
    if (!js.ours && js.exists && len > 0 && !ro->overwrite) {
      *err = PETSC_ERR_USER_INPUT;
      snprintf(msg, msglen, "Option -sweep_journal: %s exists and is not a nemamorph sweep journal; remove it or pass -sweep_overwrite to replace it", ro->journal);
      PetscFunctionReturn(PETSC_SUCCESS);
    }
    if (!ro->resume && !ro->overwrite && js.header && !js.complete && js.nrecords > 0) {
      *err = PETSC_ERR_USER_INPUT;
      snprintf(msg, msglen, "Option -sweep_resume: the journal %s holds %" PetscInt_FMT " finished points of an unfinished sweep; continue it with -sweep_resume or discard it with -sweep_overwrite", ro->journal, js.nrecords);
      PetscFunctionReturn(PETSC_SUCCESS);
    }
    run->journal = fopen(ro->journal, "wb");
    if (run->journal) {
      char *esc;
      PetscCall(PetscMalloc1(2 * strlen(options) + 2 * strlen(run->grid->description) + 512, &esc));
      /* options and description carry no quotes or backslashes that need escaping beyond these */
      int n = sprintf(esc, "{\"journal\":\"" NM_JOURNAL_FORMAT "\",\"fingerprint\":\"%s\",\"points\":%" PetscInt_FMT ",\"rows\":%" PetscInt_FMT ",\"description\":\"", fp, run->grid->npoints, run->grid->nrows);
      for (const char *s = run->grid->description; *s; s++) {
        if (*s == '"' || *s == '\\') esc[n++] = '\\';
        esc[n++] = *s;
      }
      n += sprintf(esc + n, "\",\"options\":\"");
      for (const char *s = options; *s; s++) {
        if (*s == '"' || *s == '\\') esc[n++] = '\\';
        esc[n++] = (*s == '\n' || *s == '\r' || *s == '\t') ? ' ' : *s;
      }
      n += sprintf(esc + n, "\"}\n");
      if (fwrite(esc, 1, (size_t)n, run->journal) != (size_t)n || fflush(run->journal) || fsync(fileno(run->journal))) {
        fclose(run->journal);
        run->journal = NULL;
      }
      PetscCall(PetscFree(esc));
    }
  }
  if (!run->journal) {
    *err = PETSC_ERR_FILE_OPEN;
    snprintf(msg, msglen, "Option -sweep_journal: cannot write %s (%s)", ro->journal, strerror(errno));
  }
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* ---- messages ---- */

static PetscErrorCode send_assign(Run *run, PetscMPIInt dest)
{
  PetscFunctionBeginUser;
  run->assign_values[run->nassign] = run->next < run->npending ? (int)run->pending[run->next++] : -1;
  PetscCallMPI(MPI_Isend(&run->assign_values[run->nassign], 1, MPI_INT, dest, TAG_ASSIGN, run->comm, &run->assign_requests[run->nassign]));
  run->nassign++;
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* Rank 0: handle every message that has arrived (ticks and finished rows). */
static PetscErrorCode serve(Run *run, PetscBool *any)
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
      PetscCall(accept_row(run, text, (size_t)count, rec.row));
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
  Run      *run = (Run *)ctx;
  PetscBool any;

  PetscFunctionBeginUser;
  if (point_done) run->inflight[0]++;
  if (run->size > 1) PetscCall(serve(run, &any));
  PetscCall(progress(run, PETSC_FALSE));
  PetscFunctionReturn(PETSC_SUCCESS);
}

static PetscErrorCode keep_send(Run *run, char *buffer, MPI_Request req)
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
  Run        *run = (Run *)ctx;
  MPI_Request req;

  PetscFunctionBeginUser;
  if (!point_done) PetscFunctionReturn(PETSC_SUCCESS);
  PetscCallMPI(MPI_Isend((void *)&tick_value, 1, MPI_INT, 0, TAG_TICK, run->comm, &req));
  PetscCall(keep_send(run, NULL, req));
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* Solve one row and return its records as journal text. */
static PetscErrorCode solve_row(Run *run, PetscInt row, NMSweepPoll poll, char **text, size_t *len)
{
  const PetscInt first = run->grid->row_start[row], count = run->grid->row_start[row + 1] - first;
  NMSweepRecord *recs;
  size_t         total = 0;

  PetscFunctionBeginUser;
  PetscCall(PetscCalloc1(count, &recs));
  PetscCall(NMSweepSolveSegment(run->spec, run->grid, first, count, recs, poll, run));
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

static PetscErrorCode root_loop(Run *run)
{
  PetscFunctionBeginUser;
  while (run->next < run->npending) {
    const PetscInt row = run->pending[run->next++];
    char          *text;
    size_t         len;
    PetscCall(solve_row(run, row, poll_root, &text, &len));
    run->inflight[0] = 0;
    PetscCall(accept_row(run, text, len, row));
    PetscCall(PetscFree(text));
    PetscCall(progress(run, PETSC_FALSE));
  }
  while (run->rows_done < run->npending) {
    PetscBool any;
    PetscCall(serve(run, &any));
    if (!any) {
      struct timespec ts = {0, 5000000};
      nanosleep(&ts, NULL);
    }
    PetscCall(progress(run, PETSC_FALSE));
  }
  if (run->nassign) PetscCallMPI(MPI_Waitall((int)run->nassign, run->assign_requests, MPI_STATUSES_IGNORE));
  PetscFunctionReturn(PETSC_SUCCESS);
}

static PetscErrorCode worker_loop(Run *run)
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
    MPI_Request    req;
    queue[0] = queue[1];
    nqueue--;
    PetscCall(solve_row(run, row, poll_worker, &text, &len));
    PetscCallMPI(MPI_Isend(text, (int)len, MPI_CHAR, 0, TAG_RESULT, run->comm, &req));
    PetscCall(keep_send(run, text, req));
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
  NMSweepRun - solve every point of the grid over the ranks of comm and write the
  HDF5 file ro->output. On rank 0, *records holds the npoints records (free with
  NMSweepRecordsDestroy()); elsewhere it is NULL. Collective.
*/
PetscErrorCode NMSweepRun(MPI_Comm comm, const NMSweepSpec *spec, const NMSweepGrid *grid, const NMParams *base, const NMSweepRunOptions *ro, NMSweepRecord **records, NMSweepSummary *sum)
{
  Run       run;
  char     *options, fp[17], msg[2 * PETSC_MAX_PATH_LEN + 512] = "";
  PetscInt *row_done;
  int       err = 0;
  PetscReal t1;

  PetscFunctionBeginUser;
  PetscCall(PetscMemzero(&run, sizeof(run)));
  PetscCall(PetscMemzero(sum, sizeof(*sum)));
  *records = NULL;
  PetscCallMPI(MPI_Comm_dup(comm, &run.comm));
  PetscCallMPI(MPI_Comm_rank(comm, &run.rank));
  PetscCallMPI(MPI_Comm_size(comm, &run.size));
  run.spec         = spec;
  run.grid         = grid;
  run.quiet        = ro->quiet;
  run.tty          = (PetscBool)isatty(2);
  run.journal_path = ro->journal;
  PetscCall(PetscTime(&run.t_start));
  run.t_last = run.t_start;
  PetscCall(relevant_options(&options));
  PetscCall(fingerprint(spec, grid, options, fp));
  PetscCall(PetscCalloc1(grid->nrows, &row_done));
  PetscCall(PetscCalloc1(run.size, &run.inflight));
  if (run.rank == 0) {
    PetscCall(PetscCalloc1(grid->npoints, &run.records));
    PetscCall(journal_open(&run, ro, fp, options, row_done, &err, msg, sizeof(msg)));
  }
  PetscCall(PetscFree(options));
  PetscCall(bcast_check(comm, err, msg, sizeof(msg)));
  PetscCallMPI(MPI_Bcast(row_done, (PetscMPIInt)grid->nrows, MPIU_INT, 0, comm));
  PetscCallMPI(MPI_Bcast(&run.resumed, 1, MPIU_INT, 0, comm));
  run.points_done = run.resumed;

  /* the rows to solve, in the same order on every rank */
  PetscCall(PetscMalloc1(grid->nrows, &run.pending));
  for (PetscInt r = 0; r < grid->nrows; r++)
    if (!row_done[r]) run.pending[run.npending++] = r;
  sort_grid = grid;
  qsort(run.pending, (size_t)run.npending, sizeof(PetscInt), compare_rows);
  run.next = run.size > 1 ? PetscMin(run.npending, 2 * (run.size - 1)) : 0;
  PetscCall(PetscMalloc2(run.npending + 1, &run.assign_values, run.npending + 1, &run.assign_requests));

  if (run.rank == 0) PetscCallAbort(comm, root_loop(&run));
  else PetscCallAbort(comm, worker_loop(&run));

  /* rank 0 writes the file, then marks the journal complete */
  if (run.rank == 0) {
    PetscErrorCode ierr;
    PetscCall(progress(&run, PETSC_TRUE));
    PetscCall(PetscPushErrorHandler(PetscReturnErrorHandler, NULL));
    ierr = NMSweepWriteHDF5(spec, grid, base, run.records, ro->output);
    PetscCall(PetscPopErrorHandler());
    if (ierr) {
      err = PETSC_ERR_FILE_WRITE;
      snprintf(msg, sizeof(msg), "Option -sweep_output: cannot write %s (the journal %s keeps every point: rerun with -sweep_resume)", ro->output, ro->journal);
    } else {
      char footer[128];
      snprintf(footer, sizeof(footer), "{\"complete\":true,\"points\":%" PetscInt_FMT "}\n", grid->npoints);
      PetscCall(journal_append(&run, footer, strlen(footer)));
    }
    fclose(run.journal);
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
  PetscCallMPI(MPI_Comm_free(&run.comm));
  PetscFunctionReturn(PETSC_SUCCESS);
}

PetscErrorCode NMSweepRecordsDestroy(PetscInt count, NMSweepRecord **records)
{
  PetscFunctionBeginUser;
  if (!*records) PetscFunctionReturn(PETSC_SUCCESS);
  for (PetscInt k = 0; k < count; k++) PetscCall(NMSweepRecordReset(&(*records)[k]));
  PetscCall(PetscFree(*records));
  PetscFunctionReturn(PETSC_SUCCESS);
}
