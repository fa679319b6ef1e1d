/* A point's record as one JSON line (the journal's and the messages' format, written
   with the JSON writer of src/sys/json.c) and back. Every line of the journal, a
   record included, ends in its checksum: ,"check":"<16 hex>"} where the hex is the
   FNV-1a 64 hash of the line's bytes before ,"check": (docs/sweep.md "Journal and
   resume"). Lines are read with the jansson library, strictly: a line whose checksum
   does not match, that is no JSON object, or that lacks a key, has one this format
   does not know, or a value of the wrong type, is refused with the reason. Reals are
   written with 17 significant digits and read back through strtod (every number as
   a real, so that -0 keeps its sign), so the parse is exact; NaN and infinities,
   which JSON lacks, are written as null and read back as NaN. Every record rank 0
   stores, its own included, goes through this text, so a resumed sweep and an
   uninterrupted one hold the same numbers. */
#include <jansson.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "nemamorph/private/output.h"
#include "nemamorph/private/sweepimpl.h"

/* ---- the checksum ---- */

#define SEAL_KEY ",\"check\":\""
enum { SEAL_KEY_LEN = 10, SEAL_HEX = 16, SEAL_LEN = SEAL_KEY_LEN + SEAL_HEX + 2 }; /* ,"check":" + hex + "} */

static unsigned long long line_hash(const char *text, size_t len)
{
  return NMSweepHash(NM_SWEEP_HASH_BASIS, text, len);
}

/*
  NMSweepLineSeal - append the checksum to a line of the JSON writer: "{...}\n" becomes
  "{...,"check":"<16 hex>"}\n" (reallocated; *len updated, may be NULL).

  Not collective.
*/
PetscErrorCode NMSweepLineSeal(char **text, size_t *len)
{
  const size_t n = strlen(*text);
  char        *sealed;

  PetscFunctionBeginUser;
  PetscCheck(n >= 3 && (*text)[n - 2] == '}' && (*text)[n - 1] == '\n', PETSC_COMM_SELF, PETSC_ERR_PLIB, "NMSweepLineSeal: the text is no JSON object line");
  PetscCall(PetscMalloc1(n + SEAL_LEN + 1, &sealed));
  memcpy(sealed, *text, n - 2);
  snprintf(sealed + n - 2, SEAL_LEN + 3, SEAL_KEY "%016llx\"}\n", line_hash(*text, n - 2));
  PetscCall(PetscFree(*text));
  *text = sealed;
  if (len) *len = n + SEAL_KEY_LEN + SEAL_HEX + 1;
  PetscFunctionReturn(PETSC_SUCCESS);
}

/*
  NMSweepLineLoad - check one line of the journal (len bytes, without its line feed)
  and parse it: *obj is the JSON object (json_decref it), or NULL with the reason in
  why ("holds a NUL byte", "its checksum does not match its text ...").

  Not collective.
*/
PetscErrorCode NMSweepLineLoad(const char *line, size_t len, struct json_t **obj, char *why, size_t whylen)
{
  json_error_t       jerr;
  unsigned long long stored;
  char               hex[SEAL_HEX + 1], *end;

  PetscFunctionBeginUser;
  *obj   = NULL;
  why[0] = '\0';
  if (memchr(line, '\0', len)) {
    snprintf(why, whylen, "holds a NUL byte (at byte %zu of the line)", (size_t)((const char *)memchr(line, '\0', len) - line) + 1);
    PetscFunctionReturn(PETSC_SUCCESS);
  }
  if (memchr(line, '\r', len)) {
    snprintf(why, whylen, "holds a carriage return (CR LF line endings? the journal's lines end in LF only)");
    PetscFunctionReturn(PETSC_SUCCESS);
  }
  if (len < SEAL_LEN + 2 || strncmp(line + len - SEAL_LEN, SEAL_KEY, SEAL_KEY_LEN) || line[len - 2] != '"' || line[len - 1] != '}') {
    snprintf(why, whylen, "has no checksum (a line ends in ,\"check\":\"<16 hex digits>\"})");
    PetscFunctionReturn(PETSC_SUCCESS);
  }
  memcpy(hex, line + len - SEAL_HEX - 2, SEAL_HEX);
  hex[SEAL_HEX] = '\0';
  stored        = strtoull(hex, &end, 16);
  if (*end || strspn(hex, "0123456789abcdef") != SEAL_HEX) {
    snprintf(why, whylen, "has a malformed checksum \"%s\" (16 lowercase hex digits)", hex);
    PetscFunctionReturn(PETSC_SUCCESS);
  }
  if (stored != line_hash(line, len - SEAL_LEN)) {
    snprintf(why, whylen, "does not match its checksum (the line was edited or damaged)");
    PetscFunctionReturn(PETSC_SUCCESS);
  }
  *obj = json_loadb(line, len, JSON_REJECT_DUPLICATES | JSON_DECODE_INT_AS_REAL, &jerr);
  if (!*obj) snprintf(why, whylen, "is no valid JSON (%s, at column %d)", jerr.text, jerr.column);
  else if (!json_is_object(*obj)) {
    snprintf(why, whylen, "is no JSON object");
    json_decref(*obj);
    *obj = NULL;
  }
  PetscFunctionReturn(PETSC_SUCCESS);
}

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
  NMSweepRecordFormat - the record as one JSON line, its checksum last, ending in a
  newline (PetscFree it).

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
  if (rec->modes) { /* -stability_modes */
    nm_json_real(&js, "modes_lambda_min", rec->modes_lambda_min);
    nm_json_int(&js, "modes_m_min", (long)rec->modes_m_min);
  }
  nm_json_open(&js, "minima", '[');
  for (PetscInt k = 0; k < rec->nminima; k++) {
    nm_json_open(&js, NULL, '{');
    state_json(&js, &rec->minima[k]);
    nm_json_close(&js, '}');
  }
  nm_json_close(&js, ']');
  nm_json_end(&js);
  PetscCall(NMJsonGetText(&js, line, NULL));
  PetscCall(NMSweepLineSeal(line, NULL));
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* ---- reading ---- */

/* Every key of obj must be one of keys (NULL-terminated). */
static int keys_known(const json_t *obj, const char *const *keys, const char *where, char *why, size_t whylen)
{
  const char *k;
  json_t     *v;
  json_object_foreach((json_t *)obj, k, v)
  {
    const char *const *q = keys;
    while (*q && strcmp(*q, k)) q++;
    if (!*q) {
      snprintf(why, whylen, "has the unknown key \"%.40s\"%s", k, where);
      return 0;
    }
  }
  return 1;
}

static const json_t *need(const json_t *obj, const char *key, const char *where, char *why, size_t whylen)
{
  const json_t *v = json_object_get(obj, key);
  if (!v) snprintf(why, whylen, "lacks the key \"%s\"%s", key, where);
  return v;
}

/* A real: a number, or null for NaN. */
static int get_real(const json_t *obj, const char *key, const char *where, PetscReal *out, char *why, size_t whylen)
{
  const json_t *v = need(obj, key, where, why, whylen);
  if (!v) return 0;
  if (json_is_null(v)) *out = NAN;
  else if (json_is_number(v)) *out = (PetscReal)json_number_value(v);
  else {
    snprintf(why, whylen, "has \"%s\"%s that is no number", key, where);
    return 0;
  }
  return 1;
}

/* An integer: a number without fraction, |n| < 2^53 and in PetscInt's range. */
static int get_int(const json_t *obj, const char *key, PetscInt *out, char *why, size_t whylen)
{
  const json_t *v = need(obj, key, "", why, whylen);
  if (!v) return 0;
  const double d = json_is_number(v) ? json_number_value(v) : 0.5;
  if (d != floor(d) || fabs(d) >= 9007199254740992.0 || d > (double)PETSC_MAX_INT || d < -(double)PETSC_MAX_INT) {
    snprintf(why, whylen, "has \"%s\" that is no integer in range", key);
    return 0;
  }
  *out = (PetscInt)d;
  return 1;
}

static int get_bool(const json_t *obj, const char *key, const char *where, PetscBool *out, char *why, size_t whylen)
{
  const json_t *v = need(obj, key, where, why, whylen);
  if (!v) return 0;
  if (!json_is_boolean(v)) {
    snprintf(why, whylen, "has \"%s\"%s that is not true or false", key, where);
    return 0;
  }
  *out = json_is_true(v) ? PETSC_TRUE : PETSC_FALSE;
  return 1;
}

/*
  NMSweepJsonGetString - the string value of key in obj into out (size bytes); 0 with
  the reason in why when it is missing, no string, holds a NUL or is too long.
*/
int NMSweepJsonGetString(const struct json_t *obj, const char *key, const char *where, char *out, size_t size, char *why, size_t whylen)
{
  const json_t *v = need(obj, key, where, why, whylen);
  if (!v) return 0;
  if (!json_is_string(v) || strlen(json_string_value(v)) != json_string_length(v) || json_string_length(v) >= size) {
    snprintf(why, whylen, "has \"%s\"%s that is no string of at most %zu characters", key, where, size - 1);
    return 0;
  }
  memcpy(out, json_string_value(v), json_string_length(v) + 1);
  return 1;
}

static const char *const state_keys[] = {"energy", "apex_height", "psi_center", "psi_edge", "lambda_min", "converged", "stable", "state", "start", NULL};

static int get_state(const json_t *obj, NMSweepState *s, const char *where, char *why, size_t whylen)
{
  return get_real(obj, "energy", where, &s->energy, why, whylen) && get_real(obj, "apex_height", where, &s->apex_height, why, whylen) && get_real(obj, "psi_center", where, &s->psi_center, why, whylen) &&
         get_real(obj, "psi_edge", where, &s->psi_edge, why, whylen) && get_real(obj, "lambda_min", where, &s->lambda_min, why, whylen) && get_bool(obj, "converged", where, &s->converged, why, whylen) &&
         get_bool(obj, "stable", where, &s->stable, why, whylen) && NMSweepJsonGetString(obj, "state", where, s->state, sizeof(s->state), why, whylen) && NMSweepJsonGetString(obj, "start", where, s->start, sizeof(s->start), why, whylen);
}

/*
  NMSweepRecordFromJson - the record a parsed journal line holds (rec zeroed or reset;
  free with NMSweepRecordReset(); rec->minima is allocated even when why is set).
  why is empty on success, else the reason the object is no record.

  Not collective.
*/
PetscErrorCode NMSweepRecordFromJson(const struct json_t *obj, NMSweepRecord *rec, char *why, size_t whylen)
{
  static const char *const top_keys[] = {"index",  "row",   "pos",   "values",           "energy",     "apex_height",      "psi_center",  "psi_edge", "lambda_min", "converged",
                                         "stable", "state", "start", "lambda_min_shape", "solve_time", "modes_lambda_min", "modes_m_min", "minima",   "check",      NULL};
  const json_t            *values, *minima;
  const char              *value_keys[NM_SWEEP_NVALUES + 1];
  int                      ok;

  PetscFunctionBeginUser;
  PetscCall(NMSweepRecordReset(rec));
  why[0] = '\0';
  for (int v = 0; v < NM_SWEEP_NVALUES; v++) value_keys[v] = NMSweepValueNames[v];
  value_keys[NM_SWEEP_NVALUES] = NULL;
  ok = keys_known(obj, top_keys, "", why, whylen) && get_int(obj, "index", &rec->index, why, whylen) && get_int(obj, "row", &rec->row, why, whylen) && get_int(obj, "pos", &rec->pos, why, whylen) && get_state(obj, &rec->best, "", why, whylen) &&
       get_real(obj, "lambda_min_shape", "", &rec->lambda_min_shape, why, whylen) && get_real(obj, "solve_time", "", &rec->solve_time, why, whylen);
  rec->modes_lambda_min = NAN;
  rec->modes_m_min      = -1;
  rec->modes            = (PetscBool)(json_object_get(obj, "modes_lambda_min") || json_object_get(obj, "modes_m_min")); /* -stability_modes: both */
  if (ok && rec->modes) ok = get_real(obj, "modes_lambda_min", "", &rec->modes_lambda_min, why, whylen) && get_int(obj, "modes_m_min", &rec->modes_m_min, why, whylen);
  if (ok && (values = need(obj, "values", "", why, whylen))) {
    ok = json_is_object(values) && keys_known(values, value_keys, " in \"values\"", why, whylen);
    if (!json_is_object(values)) snprintf(why, whylen, "has \"values\" that is no object");
    for (int v = 0; ok && v < NM_SWEEP_NVALUES; v++) ok = get_real(values, NMSweepValueNames[v], " in \"values\"", &rec->values[v], why, whylen);
  } else ok = 0;
  minima = ok ? need(obj, "minima", "", why, whylen) : NULL;
  if (minima && !json_is_array(minima)) {
    snprintf(why, whylen, "has \"minima\" that is no list");
    minima = NULL;
  }
  PetscCall(PetscCalloc1(minima ? json_array_size(minima) + 1 : 1, &rec->minima));
  if (minima) {
    for (size_t k = 0; k < json_array_size(minima); k++) {
      const json_t *m = json_array_get(minima, k);
      char          where[64];
      snprintf(where, sizeof(where), " in minimum %zu", k + 1);
      if (!json_is_object(m)) {
        snprintf(why, whylen, "has minimum %zu that is no object", k + 1);
        break;
      }
      if (!keys_known(m, state_keys, where, why, whylen) || !get_state(m, &rec->minima[k], where, why, whylen)) break;
      rec->nminima++;
    }
  }
  if (!why[0] && !ok) snprintf(why, whylen, "is no record");
  PetscFunctionReturn(PETSC_SUCCESS);
}

/*
  NMSweepRecordParse - read a line written by NMSweepRecordFormat() (up to its line
  feed or the end of the string) into rec (which must be zeroed or reset; free with
  NMSweepRecordReset()). *ok is false when the line is not a complete record with
  its checksum.

  Not collective.
*/
PetscErrorCode NMSweepRecordParse(const char *line, NMSweepRecord *rec, PetscBool *ok)
{
  json_t *obj;
  char    why[256];

  PetscFunctionBeginUser;
  *ok = PETSC_FALSE;
  PetscCall(NMSweepLineLoad(line, strcspn(line, "\n"), &obj, why, sizeof(why)));
  if (obj) {
    PetscCall(NMSweepRecordFromJson(obj, rec, why, sizeof(why)));
    json_decref(obj);
    *ok = (PetscBool)!why[0];
  } else {
    PetscCall(NMSweepRecordReset(rec));
    PetscCall(PetscCalloc1(1, &rec->minima));
  }
  PetscFunctionReturn(PETSC_SUCCESS);
}
