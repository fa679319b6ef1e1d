/* The journal of a sweep (rank 0, docs/sweep.md "Journal and resume"): a text file
   of JSON lines, each ending in its checksum: the header first, a writer line (pid
   and host) for every run that opens it, then the records of every finished row
   appended in one write (flushed and fsync'd), the end mark last. The journal is
   locked (fcntl write lock) from its opening to the end of the run: a second writer
   is refused, naming the holder. On opening it is read back line by line (jansson,
   record.c); a damaged line is refused with its number, and the journal is left as
   it is unless -sweep_overwrite; on -sweep_resume it is truncated to its complete
   rows. */
#include <errno.h>
#include <fcntl.h>
#include <jansson.h>
#include <stdio.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

#include "nemamorph/private/output.h"
#include "nemamorph/private/sweepimpl.h"

#define NM_JOURNAL_FORMAT "nemamorph-sweep-2"
#define NM_JOURNAL_FAMILY "{\"journal\":\"nemamorph-sweep-"
#define NM_JOURNAL_HEAD "{\"journal\":\"" NM_JOURNAL_FORMAT "\""

static PetscErrorCode journal_append(NMSweepRunCtx *run, const char *text, size_t len)
{
  PetscFunctionBeginUser;
  PetscCheck(fwrite(text, 1, len, run->journal) == len && fflush(run->journal) == 0 && fsync(fileno(run->journal)) == 0, PETSC_COMM_SELF, PETSC_ERR_FILE_WRITE, "Option -sweep_journal: cannot write %s (%s)", run->journal_path, strerror(errno));
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* The record is one of this sweep's points: its index, row, position and values. */
static PetscBool record_fits(const NMSweepGrid *grid, const NMSweepRecord *rec)
{
  if (rec->index < 0 || rec->index >= grid->npoints || rec->row < 0 || rec->row >= grid->nrows) return PETSC_FALSE;
  if (rec->index < grid->row_start[rec->row] || rec->index >= grid->row_start[rec->row + 1] || rec->pos != rec->index - grid->row_start[rec->row]) return PETSC_FALSE;
  for (int v = 0; v < NM_SWEEP_NVALUES; v++) {
    const PetscReal a = rec->values[v], b = grid->values[rec->index * NM_SWEEP_NVALUES + v];
    if (!(a == b || (PetscIsNanReal(a) && PetscIsNanReal(b)))) return PETSC_FALSE;
  }
  return PETSC_TRUE;
}

/* Store the record lines of text (one finished row) in run->records. */
static PetscErrorCode store_lines(NMSweepRunCtx *run, const char *text)
{
  NMSweepRecord rec;

  PetscFunctionBeginUser;
  PetscCall(PetscMemzero(&rec, sizeof(rec)));
  for (const char *line = text; *line;) {
    const char *end = strchr(line, '\n');
    PetscBool   ok;
    PetscCall(NMSweepRecordParse(line, &rec, &ok));
    PetscCheck(ok && record_fits(run->grid, &rec), PETSC_COMM_SELF, PETSC_ERR_PLIB, "A finished row sent an unreadable record: %.80s", line);
    PetscCall(NMSweepRecordReset(&run->records[rec.index]));
    run->records[rec.index] = rec;
    PetscCall(PetscMemzero(&rec, sizeof(rec)));
    if (!end) break;
    line = end + 1;
  }
  PetscFunctionReturn(PETSC_SUCCESS);
}

/*
  NMSweepAcceptRow - a finished row arrives (from any rank): journal it, keep its
  records (as parsed from the text), count it done.

  Not collective (rank 0).
*/
PetscErrorCode NMSweepAcceptRow(NMSweepRunCtx *run, const char *text, size_t len, PetscInt row)
{
  PetscFunctionBeginUser;
  PetscCall(journal_append(run, text, len));
  PetscCall(store_lines(run, text));
  run->rows_done++;
  run->points_done += run->grid->row_start[row + 1] - run->grid->row_start[row];
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* The whole file behind fd (NUL-terminated; PetscFree it); *ok false on a read error. */
static PetscErrorCode read_fd(int fd, char **buf, size_t *len, PetscBool *ok)
{
  struct stat st;

  PetscFunctionBeginUser;
  *buf = NULL;
  *len = 0;
  *ok  = (PetscBool)(fstat(fd, &st) == 0);
  if (!*ok) PetscFunctionReturn(PETSC_SUCCESS);
  PetscCall(PetscMalloc1((size_t)st.st_size + 1, buf));
  while (*len < (size_t)st.st_size) {
    const ssize_t got = pread(fd, *buf + *len, (size_t)st.st_size - *len, (off_t)*len);
    if (got < 0 && errno == EINTR) continue;
    if (got <= 0) {
      *ok = (PetscBool)(got == 0); /* shorter than fstat said: read what is there */
      break;
    }
    *len += (size_t)got;
  }
  (*buf)[*len] = '\0';
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* The holder of the lock on fd, as "process P on host H", from the journal's writer
   lines: the last one of process pid (the lock's holder; the holder writes its line
   right after taking the lock and reading the journal, so wait a little for it). */
static PetscErrorCode describe_holder(int fd, pid_t pid, char *out, size_t outlen)
{
  long last_pid = -1;
  char last_host[256];

  PetscFunctionBeginUser;
  for (int attempt = 0; attempt < 40; attempt++) {
    char     *buf;
    size_t    len;
    PetscBool ok;
    PetscCall(read_fd(fd, &buf, &len, &ok));
    last_pid = -1;
    for (const char *line = buf; ok && line < buf + len;) {
      const char *end = memchr(line, '\n', (size_t)(buf + len - line));
      if (!end) break;
      if (!strncmp(line, "{\"writer\":", 10)) {
        json_t *obj;
        char    why[256], host[256];
        PetscCall(NMSweepLineLoad(line, (size_t)(end - line), &obj, why, sizeof(why)));
        const json_t *w = obj ? json_object_get(obj, "writer") : NULL;
        if (w && json_is_number(json_object_get(w, "pid")) && NMSweepJsonGetString(w, "host", "", host, sizeof(host), why, sizeof(why))) {
          last_pid = (long)json_number_value(json_object_get(w, "pid"));
          PetscCall(PetscStrncpy(last_host, host, sizeof(last_host)));
        }
        json_decref(obj);
      }
      line = end + 1;
    }
    PetscCall(PetscFree(buf));
    if (last_pid >= 0 && (last_pid == (long)pid || pid <= 0)) {
      snprintf(out, outlen, "process %ld on host %s", last_pid, last_host);
      PetscFunctionReturn(PETSC_SUCCESS);
    }
    struct timespec ts = {0, 50000000};
    nanosleep(&ts, NULL);
  }
  if (pid > 0) snprintf(out, outlen, "process %ld (which has not yet written its host into the journal)", (long)pid);
  else snprintf(out, outlen, "another process");
  PetscFunctionReturn(PETSC_SUCCESS);
}

/*
  journal_open_locked - open the journal for reading and appending (created when
  missing, never truncated here) and take its write lock (fcntl F_SETLK on the whole
  file, kept until the descriptor is closed). *fd is -1 and *err set when the file
  cannot be opened or another process holds the lock (named in msg).
*/
static PetscErrorCode journal_open_locked(const char *path, PetscBool resume, int *fd, int *err, char *msg, size_t msglen)
{
  PetscFunctionBeginUser;
  *fd = open(path, O_RDWR | O_CREAT | O_APPEND | O_CLOEXEC, 0666);
  if (*fd < 0) {
    *err = PETSC_ERR_FILE_OPEN;
    snprintf(msg, msglen, "Option -sweep_journal: cannot open %s (%s)", path, strerror(errno));
    PetscFunctionReturn(PETSC_SUCCESS);
  }
  for (int attempt = 0;; attempt++) {
    struct flock fl;
    char         holder[512];
    PetscCall(PetscMemzero(&fl, sizeof(fl)));
    fl.l_type   = F_WRLCK;
    fl.l_whence = SEEK_SET; /* l_start = l_len = 0: the whole file, however long */
    if (fcntl(*fd, F_SETLK, &fl) == 0) PetscFunctionReturn(PETSC_SUCCESS);
    if (errno != EACCES && errno != EAGAIN) {
      *err = PETSC_ERR_FILE_OPEN;
      snprintf(msg, msglen, "Option -sweep_journal: cannot lock %s (%s); a journal needs a filesystem with file locks: put it elsewhere with -sweep_journal", path, strerror(errno));
      break;
    }
    PetscCall(PetscMemzero(&fl, sizeof(fl)));
    fl.l_type   = F_WRLCK;
    fl.l_whence = SEEK_SET;
    if (fcntl(*fd, F_GETLK, &fl) == 0 && fl.l_type == F_UNLCK && attempt < 5) continue; /* released meanwhile: try again */
    PetscCall(describe_holder(*fd, fl.l_type == F_UNLCK ? 0 : fl.l_pid, holder, sizeof(holder)));
    *err = PETSC_ERR_FILE_OPEN;
    if (resume) snprintf(msg, msglen, "Option -sweep_resume: the journal %s is still being written by another sweep (%s); resume it once that run has ended", path, holder);
    else snprintf(msg, msglen, "Option -sweep_journal: the journal %s is in use by another sweep (%s); wait for it to end, or give this run another -sweep_output or -sweep_journal", path, holder);
    break;
  }
  close(*fd);
  *fd = -1;
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* What a journal file holds. */
typedef enum {
  JOURNAL_EMPTY,      /* no file, or an empty one */
  JOURNAL_CUT_HEADER, /* only the start of a header of this format, cut by a crash: holds nothing */
  JOURNAL_FOREIGN,    /* no nemamorph sweep journal */
  JOURNAL_OLD,        /* a journal of another format version (format) */
  JOURNAL_OURS        /* a journal of this format (bad_line says whether a line is damaged) */
} JournalKind;

typedef struct {
  JournalKind kind;
  char        format[64];                  /* JOURNAL_OLD: its format */
  PetscBool   same, complete;              /* this sweep's fingerprint; the end mark present */
  PetscInt    npoints, nrecords, bad_line; /* the header's points; record lines; 1-based number of a refused line, or 0 */
  char        why[320];                    /* what is wrong with line bad_line */
  size_t      keep;                        /* bytes up to the end of the last complete line before the end mark */
} JournalScan;

/* Does the line [s, s + n) contain the text t? */
static PetscBool contains(const char *s, size_t n, const char *t)
{
  const size_t m = strlen(t);
  for (size_t k = 0; k + m <= n; k++)
    if (!memcmp(s + k, t, m)) return PETSC_TRUE;
  return PETSC_FALSE;
}

static PetscBool is_hex16(const char *s)
{
  return (PetscBool)(strlen(s) == 16 && strspn(s, "0123456789abcdef") == 16);
}

/* The header (line 1): exactly its keys, of their types; *same: this sweep's. */
static void check_header(const json_t *obj, const NMSweepGrid *grid, const char *fp, JournalScan *js)
{
  static const char *const keys[] = {"journal", "fingerprint", "points", "rows", "description", "options", "check", NULL};
  const char              *k;
  json_t                  *v;
  char                     fingerprint[32], format[64];
  const json_t            *points = json_object_get(obj, "points"), *rows = json_object_get(obj, "rows");

  json_object_foreach((json_t *)obj, k, v)
  {
    const char *const *q = keys;
    while (*q && strcmp(*q, k)) q++;
    if (!*q) {
      snprintf(js->why, sizeof(js->why), "(the header) has the unknown key \"%.40s\"", k);
      return;
    }
  }
  if (!NMSweepJsonGetString(obj, "journal", "", format, sizeof(format), js->why, sizeof(js->why)) || strcmp(format, NM_JOURNAL_FORMAT)) {
    snprintf(js->why, sizeof(js->why), "(the header) has no \"journal\":\"" NM_JOURNAL_FORMAT "\"");
    return;
  }
  if (!NMSweepJsonGetString(obj, "fingerprint", "", fingerprint, sizeof(fingerprint), js->why, sizeof(js->why)) || !is_hex16(fingerprint)) {
    snprintf(js->why, sizeof(js->why), "(the header) has no \"fingerprint\" of 16 hex digits");
    return;
  }
  if (!json_is_number(points) || !json_is_number(rows) || !json_is_string(json_object_get(obj, "description")) || !json_is_string(json_object_get(obj, "options")) || json_number_value(points) < 0 ||
      json_number_value(points) > (double)PETSC_MAX_INT || json_number_value(points) != (double)(PetscInt)json_number_value(points)) {
    snprintf(js->why, sizeof(js->why), "(the header) lacks \"points\", \"rows\", \"description\" or \"options\", or one is of the wrong type");
    return;
  }
  js->npoints = (PetscInt)json_number_value(points);
  js->same    = (PetscBool)(!strcmp(fingerprint, fp) && js->npoints == grid->npoints && json_number_value(rows) == (double)grid->nrows);
}

/* A writer line: {"writer":{"pid":P,"host":"H"},"check":...}. */
static void check_writer(const json_t *obj, JournalScan *js)
{
  const json_t *w = json_object_get(obj, "writer");
  char          host[256];
  if (json_object_size(obj) != 2 || !json_is_object(w) || json_object_size(w) != 2 || !json_is_number(json_object_get(w, "pid")) || !NMSweepJsonGetString(w, "host", "", host, sizeof(host), js->why, sizeof(js->why)))
    snprintf(js->why, sizeof(js->why), "is a malformed writer line (wants {\"writer\":{\"pid\":P,\"host\":\"H\"},\"check\":...})");
}

/* The end mark: {"complete":true,"points":N,"check":...}, N the header's. */
static void check_end(const json_t *obj, JournalScan *js)
{
  const json_t *points = json_object_get(obj, "points");
  if (json_object_size(obj) != 3 || !json_is_true(json_object_get(obj, "complete")) || !json_is_number(points) || json_number_value(points) != (double)js->npoints)
    snprintf(js->why, sizeof(js->why), "is a malformed end mark (wants {\"complete\":true,\"points\":%" PetscInt_FMT ",\"check\":...})", js->npoints);
}

/* Read the journal buf[0, len) line by line. Every complete line is checked (its
   checksum, its JSON, its keys); with store and this sweep's fingerprint its records
   go to run->records. An unterminated last line (a crash in mid-write) is dropped. */
static PetscErrorCode scan_journal(NMSweepRunCtx *run, const char *buf, size_t len, const char *fp, PetscBool store, JournalScan *js)
{
  const char   *first_end = memchr(buf, '\n', len);
  const size_t  nhead = strlen(NM_JOURNAL_HEAD), nfamily = strlen(NM_JOURNAL_FAMILY);
  NMSweepRecord rec;
  PetscInt      lineno = 0;

  PetscFunctionBeginUser;
  PetscCall(PetscMemzero(js, sizeof(*js)));
  if (len == 0) PetscFunctionReturn(PETSC_SUCCESS);
  if (!first_end) {
    js->kind = !strncmp(buf, NM_JOURNAL_HEAD, PetscMin(len, nhead)) && strlen(buf) == len ? JOURNAL_CUT_HEADER : JOURNAL_FOREIGN;
    PetscFunctionReturn(PETSC_SUCCESS);
  }
  if (!strncmp(buf, NM_JOURNAL_HEAD, nhead)) js->kind = JOURNAL_OURS;
  else if (!strncmp(buf, NM_JOURNAL_FAMILY, nfamily)) {
    size_t n = strcspn(buf + nfamily, "\"\n");
    js->kind = JOURNAL_OLD;
    snprintf(js->format, sizeof(js->format), "nemamorph-sweep-%.*s", (int)PetscMin(n, 40), buf + nfamily);
    PetscFunctionReturn(PETSC_SUCCESS);
  } else if (contains(buf, (size_t)(first_end - buf), "\"nemamorph-sweep-")) js->kind = JOURNAL_OURS; /* a header damaged at its start */
  else {
    js->kind = JOURNAL_FOREIGN;
    PetscFunctionReturn(PETSC_SUCCESS);
  }
  PetscCall(PetscMemzero(&rec, sizeof(rec)));
  for (const char *line = buf; line < buf + len;) {
    const char *end = memchr(line, '\n', (size_t)(buf + len - line));
    json_t     *obj;
    if (!end) break; /* a line cut by a crash: dropped */
    lineno++;
    PetscCall(NMSweepLineLoad(line, (size_t)(end - line), &obj, js->why, sizeof(js->why)));
    if (obj && js->complete) snprintf(js->why, sizeof(js->why), "follows the end mark {\"complete\":true,...}");
    else if (obj && lineno == 1) check_header(obj, run->grid, fp, js);
    else if (obj && json_object_get(obj, "index")) {
      PetscCall(NMSweepRecordFromJson(obj, &rec, js->why, sizeof(js->why)));
      if (!js->why[0] && (rec.index < 0 || rec.index >= js->npoints)) snprintf(js->why, sizeof(js->why), "is the record of point %" PetscInt_FMT ", which the header's %" PetscInt_FMT " points do not have", rec.index, js->npoints);
      if (!js->why[0] && js->same && !record_fits(run->grid, &rec)) snprintf(js->why, sizeof(js->why), "is not a record of this sweep (its index, row, position or values are no point of it)");
      if (!js->why[0]) {
        js->nrecords++;
        if (store && js->same) {
          PetscCall(NMSweepRecordReset(&run->records[rec.index]));
          run->records[rec.index] = rec; /* a later line of the same point wins */
          PetscCall(PetscMemzero(&rec, sizeof(rec)));
        }
      }
      PetscCall(NMSweepRecordReset(&rec));
    } else if (obj && json_object_get(obj, "writer")) check_writer(obj, js);
    else if (obj && json_object_get(obj, "complete")) {
      check_end(obj, js);
      js->complete = PETSC_TRUE;
    } else if (obj) snprintf(js->why, sizeof(js->why), "is neither a record, a writer line nor the end mark");
    json_decref(obj);
    if (js->why[0]) {
      js->bad_line = lineno;
      break;
    }
    if (!js->complete) js->keep = (size_t)(end + 1 - buf);
    line = end + 1;
  }
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* The header (a fresh journal only) and this run's writer line, with their
   checksums, in one write; flushed and fsync'd. The options are listed on one line
   (tabs and line breaks as spaces, bytes outside ASCII as ?). */
static PetscErrorCode write_start(NMSweepRunCtx *run, PetscBool header, const char *fp, const char *options, PetscBool *ok)
{
  NMJson js;
  char  *flat, *head = NULL, *writer, host[256] = "unknown";
  size_t lhead = 0, lwriter;

  PetscFunctionBeginUser;
  if (header) {
    PetscCall(PetscStrallocpy(options, &flat));
    for (char *s = flat; *s; s++) {
      if (*s == '\n' || *s == '\r' || *s == '\t') *s = ' ';
      if ((unsigned char)*s >= 0x80) *s = '?'; /* the reader (jansson) takes UTF-8 only: keep the line ASCII */
    }
    nm_json_begin(&js, NULL);
    nm_json_string(&js, "journal", NM_JOURNAL_FORMAT);
    nm_json_string(&js, "fingerprint", fp);
    nm_json_int(&js, "points", (long)run->grid->npoints);
    nm_json_int(&js, "rows", (long)run->grid->nrows);
    nm_json_string(&js, "description", run->grid->description);
    nm_json_string(&js, "options", flat);
    nm_json_end(&js);
    PetscCall(NMJsonGetText(&js, &head, NULL));
    PetscCall(NMSweepLineSeal(&head, &lhead));
    PetscCall(PetscFree(flat));
  }
  if (gethostname(host, sizeof(host) - 1)) PetscCall(PetscStrncpy(host, "unknown", sizeof(host)));
  host[sizeof(host) - 1] = '\0';
  for (char *c = host; *c; c++)
    if ((unsigned char)*c >= 0x80) *c = '?';
  nm_json_begin(&js, NULL);
  nm_json_open(&js, "writer", '{');
  nm_json_int(&js, "pid", (long)getpid());
  nm_json_string(&js, "host", host);
  nm_json_close(&js, '}');
  nm_json_end(&js);
  PetscCall(NMJsonGetText(&js, &writer, NULL));
  PetscCall(NMSweepLineSeal(&writer, &lwriter));
  {
    char *text;
    PetscCall(PetscMalloc1(lhead + lwriter + 1, &text));
    if (head) memcpy(text, head, lhead);
    memcpy(text + lhead, writer, lwriter + 1);
    *ok = (PetscBool)(fwrite(text, 1, lhead + lwriter, run->journal) == lhead + lwriter && !fflush(run->journal) && !fsync(fileno(run->journal)));
    PetscCall(PetscFree(text));
  }
  PetscCall(PetscFree(head));
  PetscCall(PetscFree(writer));
  PetscFunctionReturn(PETSC_SUCCESS);
}

/*
  NMSweepJournalOpen - lock the journal, read it (resume) or start it afresh; mark
  the finished rows. Errors come back as a code and a one-line message, so that
  every rank can report them; the journal is then left as it was.

  Not collective (rank 0).
*/
PetscErrorCode NMSweepJournalOpen(NMSweepRunCtx *run, const NMSweepRunOptions *ro, const char *fp, const char *options, PetscInt *row_done, int *err, char *msg, size_t msglen)
{
  const char *opt = ro->resume ? "-sweep_resume" : "-sweep_journal";
  char       *buf;
  size_t      len;
  int         fd;
  PetscBool   ok, fresh;
  JournalScan js;

  PetscFunctionBeginUser;
  *err = 0;
  /* never a symbolic link, FIFO, device or directory (docs/robustness.md, "Hardening: outputs") */
  PetscCall(NMOutputTargetCheck("-sweep_journal", ro->journal, NM_OUTPUT_TEXT, msg, msglen));
  if (msg[0]) {
    *err = PETSC_ERR_USER_INPUT;
    PetscFunctionReturn(PETSC_SUCCESS);
  }
  PetscCall(journal_open_locked(ro->journal, ro->resume, &fd, err, msg, msglen));
  if (*err) PetscFunctionReturn(PETSC_SUCCESS);
  PetscCall(read_fd(fd, &buf, &len, &ok));
  if (ok) PetscCall(scan_journal(run, buf, len, fp, ro->resume, &js));
  PetscCall(PetscFree(buf));
  if (!ok) {
    *err = PETSC_ERR_FILE_READ;
    snprintf(msg, msglen, "Option %s: cannot read the journal %s (%s)", opt, ro->journal, strerror(errno));
  } else if (ro->overwrite) {
    /* replaced, whatever it holds */
  } else if (js.kind == JOURNAL_FOREIGN) {
    *err = PETSC_ERR_USER_INPUT;
    snprintf(msg, msglen, "Option %s: %s exists and is not a nemamorph sweep journal; remove it or pass -sweep_overwrite (without -sweep_resume) to replace it", opt, ro->journal);
  } else if (js.kind == JOURNAL_OLD) {
    *err = PETSC_ERR_USER_INPUT;
    snprintf(msg, msglen,
             "Option %s: %s is a journal of the format %s, which this nemamorph does not read (it reads " NM_JOURNAL_FORMAT
             ", whose lines carry checksums); finish that sweep with the nemamorph that started it, or start over with -sweep_overwrite (without -sweep_resume)",
             opt, ro->journal, js.format);
  } else if (js.bad_line) {
    *err = PETSC_ERR_FILE_READ;
    snprintf(msg, msglen, "Option %s: line %" PetscInt_FMT " of the journal %s %s; the journal is left as it is: repair or remove it, or start over with -sweep_overwrite (without -sweep_resume)", opt, js.bad_line, ro->journal, js.why);
  } else if (ro->resume && js.kind == JOURNAL_OURS && !js.same) {
    *err = PETSC_ERR_USER_INPUT;
    snprintf(msg, msglen, "Option -sweep_resume: the journal %s belongs to another sweep (different points or options; its first line lists them); use the same options, or start over with -sweep_overwrite and without -sweep_resume", ro->journal);
  } else if (!ro->resume && js.kind == JOURNAL_OURS && !js.complete && js.nrecords > 0) {
    *err = PETSC_ERR_USER_INPUT;
    snprintf(msg, msglen, "Option -sweep_resume: the journal %s holds %" PetscInt_FMT " finished points of an unfinished sweep; continue it with -sweep_resume or discard it with -sweep_overwrite", ro->journal, js.nrecords);
  }
  if (*err) {
    close(fd);
    PetscFunctionReturn(PETSC_SUCCESS);
  }
  fresh = (PetscBool) !(ro->resume && js.kind == JOURNAL_OURS && js.same);
  if (!fresh) {
    /* keep the complete rows; drop a cut tail line and the end mark */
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
  }
  if (ftruncate(fd, fresh ? 0 : (off_t)js.keep)) {
    *err = PETSC_ERR_FILE_WRITE;
    snprintf(msg, msglen, "Option -sweep_journal: cannot truncate %s (%s)", ro->journal, strerror(errno));
    close(fd);
    PetscFunctionReturn(PETSC_SUCCESS);
  }
  run->journal = fdopen(fd, "ab");
  if (!run->journal) {
    *err = PETSC_ERR_FILE_OPEN;
    snprintf(msg, msglen, "Option -sweep_journal: cannot write %s (%s)", ro->journal, strerror(errno));
    close(fd);
    PetscFunctionReturn(PETSC_SUCCESS);
  }
  PetscCall(write_start(run, fresh, fp, options, &ok));
  if (!ok) {
    *err = PETSC_ERR_FILE_WRITE;
    snprintf(msg, msglen, "Option -sweep_journal: cannot write %s (%s)", ro->journal, strerror(errno));
    fclose(run->journal);
    run->journal = NULL;
  }
  PetscFunctionReturn(PETSC_SUCCESS);
}

/*
  NMSweepJournalClose - close the journal (which releases its lock); when complete
  (the HDF5 file is in place), first append the end mark {"complete":true,"points":N}.

  Not collective (rank 0).
*/
PetscErrorCode NMSweepJournalClose(NMSweepRunCtx *run, PetscBool complete)
{
  PetscFunctionBeginUser;
  if (complete) {
    NMJson js;
    char  *text;
    size_t len;
    nm_json_begin(&js, NULL);
    nm_json_bool(&js, "complete", 1);
    nm_json_int(&js, "points", (long)run->grid->npoints);
    nm_json_end(&js);
    PetscCall(NMJsonGetText(&js, &text, NULL));
    PetscCall(NMSweepLineSeal(&text, &len));
    PetscCall(journal_append(run, text, len));
    PetscCall(PetscFree(text));
  }
  fclose(run->journal);
  run->journal = NULL;
  PetscFunctionReturn(PETSC_SUCCESS);
}
