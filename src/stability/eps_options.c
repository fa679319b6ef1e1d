/* The options of the spectrum's eigen-solver (SLEPc's EPS with its ST, KSP and PC)
   under a prefix of its own: -stability_eps_*, -stability_st_* for nemamorph stability,
   -solve_saddle_eps_* for the saddle check of solve and sweep, -threshold_eps_* for the
   flat state's shape eigenvalue (threshold, sweep's -sweep_flat_stability). They are
   checked before any work, listed under -help, and a SLEPc failure under them is one
   line naming them (docs/stability.md, "The eigen-solver"). */
#include <string.h>

#include <slepceps.h>

#include "nemamorph/private/optionstable.h"
#include "nemamorph/private/stabilityimpl.h"

/* The objects of the eigen-solve whose options carry its prefix (NULL-terminated). */
const char *const NMEigenObjects[] = {"eps_", "st_", "bv_", "ds_", "rg_", NULL};

static const char *prefix_text(const char *prefix)
{
  return prefix ? prefix : "";
}

/* The values SLEPc refuses with a message (and a traceback) naming no option: the
   tolerance must be finite and > 0, the iteration limit an integer >= 1; and the number
   of eigenvalues, which is not the eigen-solver's to set (it would be cut to
   -stability_nev silently). */
static PetscErrorCode check_values(MPI_Comm comm, const char *prefix)
{
  char              tol_name[256];
  const char *const reals[] = {tol_name, NULL};
  const char *const p       = prefix_text(prefix);
  PetscReal         tol;
  PetscInt          maxit;
  PetscBool         set;

  PetscFunctionBeginUser;
  PetscCall(PetscSNPrintf(tol_name, sizeof(tol_name), "-%seps_tol", p));
  PetscCall(NMOptionsCheckNumbers(comm, reals, PETSC_FALSE));
  PetscCall(PetscOptionsGetReal(NULL, prefix, "-eps_tol", &tol, &set));
  PetscCheck(!set || (!PetscIsInfOrNanReal(tol) && tol > 0.0), comm, PETSC_ERR_USER_INPUT, "Option %s must be a finite number > 0 (got %g)", tol_name, (double)tol);
  PetscCall(NMOptionsCheckInt(comm, NULL, prefix, "-eps_max_it"));
  PetscCall(PetscOptionsGetInt(NULL, prefix, "-eps_max_it", &maxit, &set));
  PetscCheck(!set || maxit >= 1, comm, PETSC_ERR_USER_INPUT, "Option -%seps_max_it must be >= 1 (got %" PetscInt_FMT ")", p, maxit);
  PetscCall(PetscOptionsHasName(NULL, prefix, "-eps_nev", &set));
  PetscCheck(!set, comm, PETSC_ERR_USER_INPUT, "Option -%seps_nev is not read: the number of eigenvalues is -stability_nev (nemamorph stability; the saddle check and threshold compute the lowest one)", p);
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* Whether the option name (with its dash) is one of the eigen-solve's under prefix. */
static PetscBool is_eps_option(const char *prefix, const char *name)
{
  const size_t len = strlen(prefix_text(prefix));

  if (name[0] != '-' || strncmp(name + 1, prefix_text(prefix), len)) return PETSC_FALSE;
  for (const char *const *obj = NMEigenObjects; *obj; obj++)
    if (!strncmp(name + 1 + len, *obj, strlen(*obj))) return PETSC_TRUE;
  return PETSC_FALSE;
}

/* Whether value stands in message as a word of its own. */
static PetscBool word_in(const char *message, const char *value)
{
  const size_t len = strlen(value);

  if (!len) return PETSC_FALSE;
  for (const char *at = strstr(message, value); at; at = strstr(at + 1, value)) {
    const char before = at == message ? ' ' : at[-1], after = at[len];
    if (strchr(" :\"'(", before) && strchr(" :\"'),.", after)) return PETSC_TRUE;
  }
  return PETSC_FALSE;
}

/* The eigen-solve's options given under prefix, as "-a v, -b w" into out (count of
   them in *count); when the message holds the value of one ("Unknown EPS type given:
   bogus"), only that option's name. */
static PetscErrorCode given_options(const char *prefix, const char *message, char *out, size_t size, PetscInt *count)
{
  char *all = NULL, *save = NULL;

  PetscFunctionBeginUser;
  out[0] = '\0';
  *count = 0;
  PetscCall(PetscOptionsGetAll(NULL, &all));
  for (char *tok = strtok_r(all, " ", &save), *next; tok; tok = next) {
    const char *value = "";
    next              = strtok_r(NULL, " ", &save);
    if (!is_eps_option(prefix, tok)) continue;
    if (next && !(next[0] == '-' && (next[1] == '_' || (next[1] >= 'a' && next[1] <= 'z') || (next[1] >= 'A' && next[1] <= 'Z')))) {
      value = next;
      next  = strtok_r(NULL, " ", &save);
    }
    if (message && word_in(message, value)) {
      PetscCall(PetscStrncpy(out, tok, size));
      *count = 1;
      break;
    }
    PetscCall(PetscStrlcat(out, *count ? ", " : "", size));
    PetscCall(PetscStrlcat(out, tok, size));
    PetscCall(PetscStrlcat(out, value[0] ? " " : "", size));
    PetscCall(PetscStrlcat(out, value, size));
    (*count)++;
  }
  PetscCall(PetscFree(all));
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* The error of a SLEPc call that failed with code under the options of prefix: a user
   error naming the options given (one line), else (none given: not the user's) the
   error as it was. */
static PetscErrorCode eps_failure(MPI_Comm comm, const char *prefix, PetscErrorCode code, const char *stage)
{
  const char *text     = NULL;
  char       *specific = NULL, named[1024];
  PetscInt    count;

  PetscFunctionBeginUser;
  PetscCall(PetscErrorMessage(code, &text, &specific));
  if (!specific || !specific[0]) specific = (char *)(text ? text : "unknown error");
  PetscCall(given_options(prefix, specific, named, sizeof(named), &count));
  PetscCheck(count > 0, comm, code, "%s", specific);
  SETERRQ(comm, PETSC_ERR_USER_INPUT, "Option%s %s: the eigen-solver %s: %s", count > 1 ? "s" : "", named, stage, specific);
}

/*
  NMSpectrumEPSConfigure - the eigen-solver of the spectrum before its options: prefix
  (NULL: none), EPS_GHEP, the eigenvalues nearest the target, tolerance 1e-12 and 1000
  iterations, shift-and-invert with a direct solve (KSPPREONLY, PCLU).

  Collective.
*/
PetscErrorCode NMSpectrumEPSConfigure(EPS eps, const char *prefix)
{
  ST  st;
  KSP ksp;
  PC  pc;

  PetscFunctionBeginUser;
  PetscCall(EPSSetOptionsPrefix(eps, prefix));
  PetscCall(EPSSetProblemType(eps, EPS_GHEP));
  PetscCall(EPSSetWhichEigenpairs(eps, EPS_TARGET_REAL));
  PetscCall(EPSSetTolerances(eps, 1e-12, 1000));
  PetscCall(EPSGetST(eps, &st));
  PetscCall(STSetType(st, STSINVERT));
  PetscCall(STSetMatStructure(st, SUBSET_NONZERO_PATTERN));
  PetscCall(STGetKSP(st, &ksp));
  PetscCall(KSPSetType(ksp, KSPPREONLY));
  PetscCall(KSPGetPC(ksp, &pc));
  PetscCall(PCSetType(pc, PCLU));
  PetscFunctionReturn(PETSC_SUCCESS);
}

/*
  NMSpectrumEPSSetUp - the eigen-solver's options (checked), then the target, then
  SLEPc's set-up; a failure under options the user gave is one line naming them.

  Collective.
*/
PetscErrorCode NMSpectrumEPSSetUp(EPS eps, const char *prefix, PetscReal target)
{
  MPI_Comm       comm = PetscObjectComm((PetscObject)eps);
  PetscErrorCode code;

  PetscFunctionBeginUser;
  PetscCall(check_values(comm, prefix));
  PetscCall(PetscPushErrorHandler(PetscReturnErrorHandler, NULL));
  code = EPSSetFromOptions(eps);
  if (!code) code = EPSSetTarget(eps, target); /* -eps_target gives the first target only */
  if (!code) code = EPSSetUp(eps);
  PetscCall(PetscPopErrorHandler());
  if (code) PetscCall(eps_failure(comm, prefix, code, "cannot be set up"));
  PetscFunctionReturn(PETSC_SUCCESS);
}

/*
  NMSpectrumEPSSolve - EPSSolve(); a failure under options the user gave is one line
  naming them.

  Collective.
*/
PetscErrorCode NMSpectrumEPSSolve(EPS eps, const char *prefix)
{
  PetscErrorCode code;

  PetscFunctionBeginUser;
  PetscCall(PetscPushErrorHandler(PetscReturnErrorHandler, NULL));
  code = EPSSolve(eps);
  PetscCall(PetscPopErrorHandler());
  if (code) PetscCall(eps_failure(PetscObjectComm((PetscObject)eps), prefix, code, "failed"));
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* The eigen-solve's options under prefix not used yet, copied (names without the
   dash, values NULL when none): n of them. */
static PetscErrorCode unused_eps_options(const char *prefix, PetscInt *n, char ***names, char ***values)
{
  PetscInt left;
  char   **lnames, **lvalues;

  PetscFunctionBeginUser;
  PetscCall(PetscOptionsLeftGet(NULL, &left, &lnames, &lvalues));
  PetscCall(PetscCalloc2(left + 1, names, left + 1, values));
  *n = 0;
  for (PetscInt k = 0; k < left; k++) {
    char option[512];
    PetscCall(PetscSNPrintf(option, sizeof(option), "-%s", lnames[k]));
    if (!is_eps_option(prefix, option)) continue;
    PetscCall(PetscStrallocpy(lnames[k], &(*names)[*n]));
    PetscCall(PetscStrallocpy(lvalues[k], &(*values)[*n]));
    (*n)++;
  }
  PetscCall(PetscOptionsLeftRestore(NULL, &left, &lnames, &lvalues));
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* Set again (unused) every option of unused_eps_options() read since, and free them. */
static PetscErrorCode restore_unused(PetscInt n, char **names, char **values)
{
  PetscFunctionBeginUser;
  for (PetscInt k = 0; k < n; k++) {
    char      option[512];
    PetscBool used;
    PetscCall(PetscSNPrintf(option, sizeof(option), "-%s", names[k]));
    PetscCall(PetscOptionsUsed(NULL, names[k], &used)); /* the name as the database holds it, without the dash */
    if (used) {
      PetscCall(PetscOptionsClearValue(NULL, option));
      PetscCall(PetscOptionsSetValue(NULL, option, values[k]));
    }
    PetscCall(PetscFree(names[k]));
    PetscCall(PetscFree(values[k]));
  }
  PetscCall(PetscFree2(names, values));
  PetscFunctionReturn(PETSC_SUCCESS);
}

/*
  NMSpectrumCheckEPSOptions - the eigen-solver's options under prefix checked before any
  work, on an eigen-solver configured as the spectrum's (NMSpectrumEPSConfigure) that
  solves nothing: the values SLEPc takes silently or refuses without naming the option,
  and those EPSSetFromOptions refuses (an unknown -stability_eps_type), one line each.
  With -help it lists them. An option it reads stays unused for the report of unused
  options, until the eigen-solve that needs it reads it.

  Collective.

  Input:
+ comm   - communicator of the options and of the error
- prefix - the eigen-solver's options prefix ("stability_": -stability_eps_type)
*/
PetscErrorCode NMSpectrumCheckEPSOptions(MPI_Comm comm, const char *prefix)
{
  PetscInt       n;
  char         **names, **values;
  EPS            eps;
  PetscErrorCode code;

  PetscFunctionBeginUser;
  PetscCall(unused_eps_options(prefix, &n, &names, &values));
  PetscCall(check_values(comm, prefix));
  PetscCall(EPSCreate(comm, &eps));
  PetscCall(NMSpectrumEPSConfigure(eps, prefix));
  PetscCall(PetscPushErrorHandler(PetscReturnErrorHandler, NULL));
  code = EPSSetFromOptions(eps);
  PetscCall(PetscPopErrorHandler());
  if (code) PetscCall(eps_failure(comm, prefix, code, "cannot be set up"));
  PetscCall(EPSDestroy(&eps));
  PetscCall(restore_unused(n, names, values));
  PetscFunctionReturn(PETSC_SUCCESS);
}
