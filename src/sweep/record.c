/* A point's record as one JSON line (the journal's and the messages' format, written
   with the JSON writer of src/sys/json.c) and back. Reals are written with 17
   significant digits, so the parse is exact; NaN and
   infinities, which JSON lacks, are written as null and read back as NaN. Every
   record rank 0 stores, its own included, goes through this text, so a resumed
   sweep and an uninterrupted one hold the same numbers. */
#include <ctype.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "nemamorph/private/output.h"
#include "nemamorph/sweep.h"

/* ---- writing ---- */

static void state_json(NMJson *js, const NMSweepState *s)
{
  nm_json_real(js, "energy", s->energy);
  nm_json_real(js, "apex_height", s->apex_height);
  nm_json_real(js, "psi_center", s->psi_center);
  nm_json_real(js, "psi_edge", s->psi_edge);
  nm_json_real(js, "lambda_min", s->lambda_min);
  nm_json_bool(js, "converged", s->converged);
  nm_json_bool(js, "stable", s->stable);
  nm_json_string(js, "state", s->state);
  nm_json_string(js, "start", s->start);
}

/*
  NMSweepRecordFormat - the record as one JSON line ending in a newline (PetscFree it).

  Not collective.
*/
PetscErrorCode NMSweepRecordFormat(const NMSweepRecord *rec, char **line)
{
  NMJson js;

  PetscFunctionBeginUser;
  nm_json_begin(&js, NULL);
  nm_json_int(&js, "index", (long)rec->index);
  nm_json_int(&js, "row", (long)rec->row);
  nm_json_int(&js, "pos", (long)rec->pos);
  nm_json_open(&js, "values", '{');
  for (int v = 0; v < NM_SWEEP_NVALUES; v++) nm_json_real(&js, NMSweepValueNames[v], rec->values[v]);
  nm_json_close(&js, '}');
  state_json(&js, &rec->best);
  nm_json_real(&js, "lambda_min_shape", rec->lambda_min_shape);
  nm_json_real(&js, "solve_time", rec->solve_time);
  nm_json_open(&js, "minima", '[');
  for (PetscInt k = 0; k < rec->nminima; k++) {
    nm_json_open(&js, NULL, '{');
    state_json(&js, &rec->minima[k]);
    nm_json_close(&js, '}');
  }
  nm_json_close(&js, ']');
  nm_json_end(&js);
  PetscCall(NMJsonGetText(&js, line, NULL));
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* ---- reading: a small JSON parser for the journal's own lines ---- */

typedef struct {
  const char *p;
  int         ok;
} Parser;

static void skip_ws(Parser *ps)
{
  while (*ps->p == ' ' || *ps->p == '\t' || *ps->p == '\r') ps->p++;
}

static int expect(Parser *ps, char c)
{
  skip_ws(ps);
  if (*ps->p != c) return ps->ok = 0;
  ps->p++;
  return 1;
}

static int peek(Parser *ps, char c)
{
  skip_ws(ps);
  return *ps->p == c;
}

/* A string into out (truncated to len - 1). */
static int parse_string(Parser *ps, char *out, size_t len)
{
  size_t n = 0;
  if (!expect(ps, '"')) return 0;
  while (*ps->p && *ps->p != '"' && *ps->p != '\n') {
    char c = *ps->p++;
    if (c == '\\') {
      c = *ps->p++;
      switch (c) {
      case 'n': c = '\n'; break;
      case 't': c = '\t'; break;
      case 'r': c = '\r'; break;
      case 'b': c = '\b'; break;
      case 'f': c = '\f'; break;
      case 'u': {
        unsigned code = 0;
        for (int k = 0; k < 4; k++) {
          const char h = *ps->p++;
          if (!isxdigit((unsigned char)h)) return ps->ok = 0;
          code = 16 * code + (unsigned)(isdigit((unsigned char)h) ? h - '0' : (tolower((unsigned char)h) - 'a' + 10));
        }
        c = code < 0x80 ? (char)code : '?';
      } break;
      case '"':
      case '\\':
      case '/': break;
      default: return ps->ok = 0;
      }
    }
    if (out && n + 1 < len) out[n++] = c;
  }
  if (out && len) out[n] = '\0';
  return expect(ps, '"');
}

static int parse_real(Parser *ps, PetscReal *v)
{
  char *end;
  skip_ws(ps);
  if (!strncmp(ps->p, "null", 4)) {
    ps->p += 4;
    *v = NAN;
    return 1;
  }
  const double d = strtod(ps->p, &end);
  if (end == ps->p) return ps->ok = 0;
  ps->p = end;
  *v    = (PetscReal)d;
  return 1;
}

static int parse_int(Parser *ps, PetscInt *v)
{
  char *end;
  skip_ws(ps);
  const long long d = strtoll(ps->p, &end, 10);
  if (end == ps->p) return ps->ok = 0;
  ps->p = end;
  *v    = (PetscInt)d;
  return 1;
}

static int parse_bool(Parser *ps, PetscBool *v)
{
  skip_ws(ps);
  if (!strncmp(ps->p, "true", 4)) {
    ps->p += 4;
    *v = PETSC_TRUE;
    return 1;
  }
  if (!strncmp(ps->p, "false", 5)) {
    ps->p += 5;
    *v = PETSC_FALSE;
    return 1;
  }
  return ps->ok = 0;
}

/* Skip any JSON value (for keys this reader does not know). */
static int skip_value(Parser *ps)
{
  skip_ws(ps);
  const char c = *ps->p;
  if (c == '"') return parse_string(ps, NULL, 0);
  if (c == '{' || c == '[') {
    const char close = c == '{' ? '}' : ']';
    ps->p++;
    if (peek(ps, close)) return expect(ps, close);
    do {
      if (c == '{') {
        if (!parse_string(ps, NULL, 0) || !expect(ps, ':')) return 0;
      }
      if (!skip_value(ps)) return 0;
    } while (peek(ps, ',') && expect(ps, ','));
    return expect(ps, close);
  }
  if (!strncmp(ps->p, "true", 4) || !strncmp(ps->p, "null", 4)) {
    ps->p += 4;
    return 1;
  }
  if (!strncmp(ps->p, "false", 5)) {
    ps->p += 5;
    return 1;
  }
  PetscReal v;
  return parse_real(ps, &v);
}

static int parse_state_key(Parser *ps, const char *key, NMSweepState *s, int *known)
{
  *known = 1;
  if (!strcmp(key, "energy")) return parse_real(ps, &s->energy);
  if (!strcmp(key, "apex_height")) return parse_real(ps, &s->apex_height);
  if (!strcmp(key, "psi_center")) return parse_real(ps, &s->psi_center);
  if (!strcmp(key, "psi_edge")) return parse_real(ps, &s->psi_edge);
  if (!strcmp(key, "lambda_min")) return parse_real(ps, &s->lambda_min);
  if (!strcmp(key, "converged")) return parse_bool(ps, &s->converged);
  if (!strcmp(key, "stable")) return parse_bool(ps, &s->stable);
  if (!strcmp(key, "state")) return parse_string(ps, s->state, sizeof(s->state));
  if (!strcmp(key, "start")) return parse_string(ps, s->start, sizeof(s->start));
  *known = 0;
  return 1;
}

static int parse_minimum(Parser *ps, NMSweepState *s)
{
  char key[64];
  int  known;
  if (!expect(ps, '{')) return 0;
  if (peek(ps, '}')) return expect(ps, '}');
  do {
    if (!parse_string(ps, key, sizeof(key)) || !expect(ps, ':')) return 0;
    if (!parse_state_key(ps, key, s, &known)) return 0;
    if (!known && !skip_value(ps)) return 0;
  } while (peek(ps, ',') && expect(ps, ','));
  return expect(ps, '}');
}

static int parse_values(Parser *ps, PetscReal *values, int *found)
{
  char key[64];
  if (!expect(ps, '{')) return 0;
  if (peek(ps, '}')) return expect(ps, '}');
  do {
    int v;
    if (!parse_string(ps, key, sizeof(key)) || !expect(ps, ':')) return 0;
    for (v = 0; v < NM_SWEEP_NVALUES; v++)
      if (!strcmp(key, NMSweepValueNames[v])) break;
    if (v < NM_SWEEP_NVALUES) {
      if (!parse_real(ps, &values[v])) return 0;
      found[v] = 1;
    } else if (!skip_value(ps)) return 0;
  } while (peek(ps, ',') && expect(ps, ','));
  return expect(ps, '}');
}

/* Count the entries of the minima list first, then read them. */
static PetscErrorCode parse_minima(Parser *ps, NMSweepRecord *rec)
{
  PetscInt cap = 4;

  PetscFunctionBeginUser;
  rec->nminima = 0;
  PetscCall(PetscCalloc1(cap, &rec->minima));
  if (!expect(ps, '[')) PetscFunctionReturn(PETSC_SUCCESS);
  if (peek(ps, ']')) {
    expect(ps, ']');
    PetscFunctionReturn(PETSC_SUCCESS);
  }
  do {
    if (rec->nminima == cap) {
      NMSweepState *grown;
      PetscCall(PetscCalloc1(2 * cap, &grown));
      PetscCall(PetscArraycpy(grown, rec->minima, cap));
      PetscCall(PetscFree(rec->minima));
      rec->minima = grown;
      cap *= 2;
    }
    if (!parse_minimum(ps, &rec->minima[rec->nminima])) PetscFunctionReturn(PETSC_SUCCESS);
    rec->nminima++;
  } while (peek(ps, ',') && expect(ps, ','));
  expect(ps, ']');
  PetscFunctionReturn(PETSC_SUCCESS);
}

/*
  NMSweepRecordParse - read a line written by NMSweepRecordFormat() into rec (which
  must be zeroed or reset; free with NMSweepRecordReset()). *ok is false when the
  line is not a complete record.
*/
PetscErrorCode NMSweepRecordParse(const char *line, NMSweepRecord *rec, PetscBool *ok)
{
  Parser ps = {line, 1};
  char   key[64];
  int    found[NM_SWEEP_NVALUES] = {0}, have_index = 0, have_best = 0, have_minima = 0;

  PetscFunctionBeginUser;
  PetscCall(NMSweepRecordReset(rec));
  rec->lambda_min_shape = NAN;
  *ok                   = PETSC_FALSE;
  if (!expect(&ps, '{')) PetscFunctionReturn(PETSC_SUCCESS);
  do {
    int known;
    if (!parse_string(&ps, key, sizeof(key)) || !expect(&ps, ':')) break;
    if (!strcmp(key, "index")) have_index = parse_int(&ps, &rec->index);
    else if (!strcmp(key, "row")) parse_int(&ps, &rec->row);
    else if (!strcmp(key, "pos")) parse_int(&ps, &rec->pos);
    else if (!strcmp(key, "values")) parse_values(&ps, rec->values, found);
    else if (!strcmp(key, "lambda_min_shape")) parse_real(&ps, &rec->lambda_min_shape);
    else if (!strcmp(key, "solve_time")) parse_real(&ps, &rec->solve_time);
    else if (!strcmp(key, "minima")) {
      PetscCall(PetscFree(rec->minima));
      PetscCall(parse_minima(&ps, rec));
      have_minima = 1;
    } else {
      if (!parse_state_key(&ps, key, &rec->best, &known)) break;
      if (known) have_best = 1;
      else if (!skip_value(&ps)) break;
    }
  } while (ps.ok && peek(&ps, ',') && expect(&ps, ','));
  if (ps.ok) expect(&ps, '}');
  skip_ws(&ps);
  if (ps.ok && (*ps.p == '\n' || *ps.p == '\0') && have_index && have_best && have_minima) {
    *ok = PETSC_TRUE;
    for (int v = 0; v < NM_SWEEP_NVALUES; v++)
      if (!found[v]) *ok = PETSC_FALSE;
  }
  if (!rec->minima) PetscCall(PetscCalloc1(1, &rec->minima));
  PetscFunctionReturn(PETSC_SUCCESS);
}
