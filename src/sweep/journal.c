/* The journal of a sweep (rank 0, docs/sweep.md "Journal and resume"): a text file
   of JSON lines, its header first, then the records of every finished row appended
   in one write (flushed and fsync'd), the end mark last; read back, checked against
   this sweep and truncated to its complete rows on -sweep_resume. */
#include <errno.h>
#include <stdio.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "nemamorph/private/output.h"
#include "nemamorph/private/sweepimpl.h"

#define NM_JOURNAL_FORMAT "nemamorph-sweep-1"

static PetscErrorCode journal_append(NMSweepRunCtx *run, const char *text, size_t len)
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
static PetscErrorCode store_lines(NMSweepRunCtx *run, const char *text)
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

static PetscErrorCode scan_journal(NMSweepRunCtx *run, const char *buf, size_t len, const char *fp, PetscBool store, JournalScan *js)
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

/* The journal's first line: its format, the fingerprint, the size of the sweep, its
   description and its options (tabs and line breaks as spaces); flushed and
   fsync'd. On failure the journal is closed (run->journal NULL). */
static PetscErrorCode write_header(NMSweepRunCtx *run, const char *fp, const char *options)
{
  NMJson js;
  char  *flat, *text;
  size_t len;

  PetscFunctionBeginUser;
  PetscCall(PetscStrallocpy(options, &flat));
  for (char *s = flat; *s; s++)
    if (*s == '\n' || *s == '\r' || *s == '\t') *s = ' ';
  nm_json_begin(&js, NULL);
  nm_json_string(&js, "journal", NM_JOURNAL_FORMAT);
  nm_json_string(&js, "fingerprint", fp);
  nm_json_int(&js, "points", (long)run->grid->npoints);
  nm_json_int(&js, "rows", (long)run->grid->nrows);
  nm_json_string(&js, "description", run->grid->description);
  nm_json_string(&js, "options", flat);
  nm_json_end(&js);
  PetscCall(NMJsonGetText(&js, &text, &len));
  if (fwrite(text, 1, len, run->journal) != len || fflush(run->journal) || fsync(fileno(run->journal))) {
    fclose(run->journal);
    run->journal = NULL;
  }
  PetscCall(PetscFree(text));
  PetscCall(PetscFree(flat));
  PetscFunctionReturn(PETSC_SUCCESS);
}

/*
  NMSweepJournalOpen - read (resume) or start the journal; mark the finished rows.
  Errors come back as a code and a message, so that every rank can report them.

  Not collective (rank 0).
*/
PetscErrorCode NMSweepJournalOpen(NMSweepRunCtx *run, const NMSweepRunOptions *ro, const char *fp, const char *options, PetscInt *row_done, int *err, char *msg, size_t msglen)
{
  char       *buf;
  size_t      len;
  JournalScan js;

  PetscFunctionBeginUser;
  *err = 0;
  /* never a symbolic link, FIFO, device or directory (docs/robustness.md, "Hardening: outputs") */
  PetscCall(NMOutputTargetCheck("-sweep_journal", ro->journal, NM_OUTPUT_TEXT, msg, msglen));
  if (msg[0]) *err = PETSC_ERR_USER_INPUT;
  if (msg[0]) PetscFunctionReturn(PETSC_SUCCESS);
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
    if (run->journal) PetscCall(write_header(run, fp, options));
  }
  if (!run->journal) {
    *err = PETSC_ERR_FILE_OPEN;
    snprintf(msg, msglen, "Option -sweep_journal: cannot write %s (%s)", ro->journal, strerror(errno));
  }
  PetscFunctionReturn(PETSC_SUCCESS);
}

/*
  NMSweepJournalClose - close the journal; when complete (the HDF5 file is in place),
  first append the end mark {"complete":true,"points":N}.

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
    PetscCall(NMJsonGetText(&js, &text, &len));
    PetscCall(journal_append(run, text, len));
    PetscCall(PetscFree(text));
  }
  fclose(run->journal);
  run->journal = NULL;
  PetscFunctionReturn(PETSC_SUCCESS);
}
