/* The fingerprint of a sweep: what must agree for a journal to be resumed. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "nemamorph/private/sweepimpl.h"

/* Options that change no result: left out of the fingerprint. */
static PetscBool option_ignored(const char *name)
{
  static const char *const exact[]  = {"sweep_output", "sweep_journal", "sweep_resume", "sweep_overwrite", "sweep_quiet", "sweep_store_fields", "summary_format", "help", "h", "info", "history", "version", NULL};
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

/*
  NMSweepRelevantOptions - every option of the run that may change a result, "-name
  value" sorted by name (PetscFree it).

  Not collective.
*/
PetscErrorCode NMSweepRelevantOptions(char **out)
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

/* NMSweepHash - FNV-1a 64 of len bytes, continuing from h (start from NM_SWEEP_HASH_BASIS):
   the fingerprint and the checksum of every journal line (record.c). */
unsigned long long NMSweepHash(unsigned long long h, const void *data, size_t len)
{
  const unsigned char *p = (const unsigned char *)data;
  for (size_t k = 0; k < len; k++) {
    h ^= p[k];
    h *= 1099511628211ULL;
  }
  return h;
}

/*
  NMSweepFingerprint - 16 hex digits hashing the relevant options, the rows, every
  point's values, grid and boundary conditions, the start mode and the angular modes
  (docs/sweep.md).

  Not collective.
*/
PetscErrorCode NMSweepFingerprint(const NMSweepSpec *spec, const NMSweepGrid *grid, const char *options, char out[17])
{
  unsigned long long h = NM_SWEEP_HASH_BASIS;

  PetscFunctionBeginUser;
  h = NMSweepHash(h, options, strlen(options));
  h = NMSweepHash(h, grid->row_start, sizeof(PetscInt) * (size_t)(grid->nrows + 1));
  h = NMSweepHash(h, grid->values, sizeof(PetscReal) * (size_t)grid->npoints * NM_SWEEP_NVALUES);
  for (PetscInt k = 0; k < grid->npoints; k++) {
    const NMParams *p    = &grid->params[k];
    const long      e[5] = {(long)p->n, (long)p->grid, (long)p->bc_slope, (long)p->bc_phase, (long)p->phase_mode};
    h                    = NMSweepHash(h, e, sizeof(e));
    h                    = NMSweepHash(h, &p->gauge_margin, sizeof(p->gauge_margin));
  }
  {
    const long e[4] = {(long)spec->starts, (long)spec->flat_stability, (long)spec->reverse, (long)spec->branches};
    h               = NMSweepHash(h, e, sizeof(e));
  }
  { /* -stability_modes and -core_model (also among the options; here as read) */
    const long e[2] = {(long)spec->nmodes, (long)spec->core};
    h               = NMSweepHash(h, e, sizeof(e));
    h               = NMSweepHash(h, spec->modes, sizeof(PetscInt) * (size_t)spec->nmodes);
  }
  snprintf(out, 17, "%016llx", h);
  PetscFunctionReturn(PETSC_SUCCESS);
}
