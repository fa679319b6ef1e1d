/* The points of a sweep: the -sweep_* options of the parameter space, their checks,
   and the grid of scenes, row after row (docs/sweep.md). */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "nemamorph/private/optionstable.h"
#include "nemamorph/private/paramsimpl.h"
#include "nemamorph/sweep.h"

const char *const NMSweepSpaces[]     = {"line", "ratio", "simplex", "triangle", "NMSweepSpace", "NM_SWEEP_", NULL};
const char *const NMSweepStartModes[] = {"full", "first", "track", "NMSweepStarts", "NM_SWEEP_STARTS_", NULL};
/* the parameters and the stored values are the scene's (src/problem/params.c) */
const char *const *const NMSweepParams     = NMParamNames;
const char *const *const NMSweepValueNames = NMParamNames;

/* Limits on the size of a sweep. */
#define NM_SWEEP_MAX_POINTS 10000000

/* A comma-separated list of reals: PETSc's own message for "-sweep_range a,1" does
   not name the option, so every entry is checked here first. */
static PetscErrorCode check_real_list(MPI_Comm comm, const char *name)
{
  char      value[1024] = "", *save = NULL;
  PetscBool set;

  PetscFunctionBeginUser;
  PetscCall(PetscOptionsGetString(NULL, NULL, name, value, sizeof(value), &set));
  if (!set) PetscFunctionReturn(PETSC_SUCCESS);
  PetscCheck(value[0], comm, PETSC_ERR_USER_INPUT, "Option %s needs a value a,b", name);
  for (char *tok = strtok_r(value, ",", &save); tok; tok = strtok_r(NULL, ",", &save)) {
    char *end;
    (void)strtod(tok, &end);
    PetscCheck(end != tok && *end == '\0', comm, PETSC_ERR_USER_INPUT, "Option %s needs numbers a,b (got \"%s\")", name, tok);
  }
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* -stability_modes and -core_model: the angular modes of every answer. */
static PetscErrorCode sweep_modes(MPI_Comm comm, NMSweepSpec *s)
{
  PetscBool set;
  PetscInt  nmodes, *modes;

  PetscFunctionBeginUser;
  PetscCall(NMModesFromOptions(comm, &set, &nmodes, &modes, &s->core));
  s->nmodes = set ? nmodes : 0;
  PetscCheck(s->nmodes <= NM_SWEEP_MAX_MODES, comm, PETSC_ERR_USER_INPUT, "Option -stability_modes: a sweep takes at most %d angular modes (got %" PetscInt_FMT ")", NM_SWEEP_MAX_MODES, s->nmodes);
  PetscCall(PetscArraycpy(s->modes, modes, s->nmodes));
  PetscCall(PetscFree(modes));
  PetscFunctionReturn(PETSC_SUCCESS);
}

static PetscErrorCode check_requires(MPI_Comm comm, const char *name, PetscBool given, PetscBool applies, const char *requirement)
{
  PetscFunctionBeginUser;
  PetscCheck(!given || applies, comm, PETSC_ERR_USER_INPUT, "Option %s is only meaningful with %s", name, requirement);
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* The ends of a range must be admissible values of the parameter. */
static PetscErrorCode check_range(MPI_Comm comm, const char *option, NMParamName which, PetscReal range[2], PetscInt points)
{
  PetscFunctionBeginUser;
  for (int e = 0; e < 2; e++) PetscCheck(!PetscIsInfOrNanReal(range[e]), comm, PETSC_ERR_USER_INPUT, "Option %s needs finite values (got %g,%g)", option, (double)range[0], (double)range[1]);
  PetscCheck(points == 1 ? range[0] <= range[1] : range[0] < range[1], comm, PETSC_ERR_USER_INPUT, "Option %s needs a < b (got %g,%g)", option, (double)range[0], (double)range[1]);
  PetscCall(NMParamsCheckInterval(comm, option, which, range));
  PetscFunctionReturn(PETSC_SUCCESS);
}

/*
  NMSweepSpecSetFromOptions - read and check the -sweep_* options of the parameter
  space (the scene `base` must have been read). Collective.
*/
PetscErrorCode NMSweepSpecSetFromOptions(MPI_Comm comm, const NMParams *base, NMSweepSpec *s)
{
  const char *text;
  PetscInt    nrange = 2, nrange2 = 2;
  PetscBool   set_param, set_range, set_points, set_param2, set_range2, set_points2, set_step, set_sum, set_branches, set_store_fields, set_initial_state;

  PetscFunctionBeginUser;
  PetscCall(PetscMemzero(s, sizeof(*s)));
  PetscCall(NMOptionsTableCheckNumbers(comm, "-sweep_", PETSC_FALSE));
  PetscCall(check_real_list(comm, "-sweep_range"));
  PetscCall(check_real_list(comm, "-sweep_range2"));
  PetscCall(NMOptionsCheckListLength(comm, "-sweep_range", 2));
  PetscCall(NMOptionsCheckListLength(comm, "-sweep_range2", 2));
  s->space = NM_SWEEP_LINE;
  s->param = NM_PARAM_K1;
  /* the second axis of a ratio sweep: the phase the scene fixes (Fig. 1c, Fig. 3a-b) */
  s->param2         = base->bc_phase == NM_EDGE_PHASE_FIXED ? NM_PARAM_PHASE_EDGE : NM_PARAM_PHASE;
  s->range[0]       = 0.0;
  s->range[1]       = 1.0;
  s->range2[0]      = 0.0;
  s->range2[1]      = PETSC_PI / 2;
  s->points         = 11;
  s->points2        = 11;
  s->step           = 0.1;
  s->sum            = NAN;
  s->segment        = 0;
  s->starts         = NM_SWEEP_STARTS_FULL;
  s->branches       = 0;
  s->flat_stability = PETSC_TRUE;
  s->check          = NM_CHECK_INERTIA;
  s->solve          = NM_SWEEP_SOLVE_NUMERIC;
  PetscOptionsBegin(comm, NULL, "nemamorph sweep: parameter space", "");
  PetscCall(NMOptionHelp("-sweep_solve", &text));
  PetscCall(PetscOptionsEnum("-sweep_solve", text, "", NMSweepSolveModes, (PetscEnum)s->solve, (PetscEnum *)&s->solve, NULL));
  PetscCall(NMOptionHelp("-sweep_space", &text));
  PetscCall(PetscOptionsEnum("-sweep_space", text, "", NMSweepSpaces, (PetscEnum)s->space, (PetscEnum *)&s->space, NULL));
  PetscCall(NMOptionHelp("-sweep_param", &text));
  PetscCall(NMParamsOptionsEnum(PetscOptionsObject, "-sweep_param", text, PETSC_FALSE, &s->param, &set_param));
  PetscCall(NMOptionHelp("-sweep_range", &text));
  PetscCall(PetscOptionsRealArray("-sweep_range", text, "", s->range, &nrange, &set_range));
  PetscCall(NMOptionHelp("-sweep_points", &text));
  PetscCall(NMOptionsInt("-sweep_points", text, "", s->points, &s->points, &set_points));
  PetscCall(NMOptionHelp("-sweep_param2", &text));
  PetscCall(NMParamsOptionsEnum(PetscOptionsObject, "-sweep_param2", text, PETSC_FALSE, &s->param2, &set_param2));
  PetscCall(NMOptionHelp("-sweep_range2", &text));
  PetscCall(PetscOptionsRealArray("-sweep_range2", text, "", s->range2, &nrange2, &set_range2));
  PetscCall(NMOptionHelp("-sweep_points2", &text));
  PetscCall(NMOptionsInt("-sweep_points2", text, "", s->points2, &s->points2, &set_points2));
  PetscCall(NMOptionHelp("-sweep_step", &text));
  PetscCall(PetscOptionsReal("-sweep_step", text, "", s->step, &s->step, &set_step));
  PetscCall(NMOptionHelp("-sweep_sum", &text));
  PetscCall(PetscOptionsReal("-sweep_sum", text, "", s->sum, &s->sum, &set_sum));
  PetscCall(NMOptionHelp("-sweep_reverse", &text));
  PetscCall(PetscOptionsBool("-sweep_reverse", text, "", s->reverse, &s->reverse, NULL));
  PetscCall(NMOptionHelp("-sweep_segment", &text));
  PetscCall(NMOptionsInt("-sweep_segment", text, "", s->segment, &s->segment, NULL));
  PetscCall(NMOptionHelp("-sweep_starts", &text));
  PetscCall(PetscOptionsEnum("-sweep_starts", text, "", NMSweepStartModes, (PetscEnum)s->starts, (PetscEnum *)&s->starts, NULL));
  PetscCall(NMOptionHelp("-sweep_branches", &text));
  PetscCall(NMOptionsInt("-sweep_branches", text, "", s->branches, &s->branches, &set_branches));
  PetscCall(NMOptionHelp("-sweep_flat_stability", &text));
  PetscCall(PetscOptionsBool("-sweep_flat_stability", text, "", s->flat_stability, &s->flat_stability, NULL));
  PetscCall(NMOptionHelp("-sweep_check", &text));
  PetscCall(PetscOptionsEnum("-sweep_check", text, "", NMStabilityChecks, (PetscEnum)s->check, (PetscEnum *)&s->check, NULL));
  PetscCall(NMOptionHelp("-sweep_store_fields", &text));
  PetscCall(PetscOptionsBool("-sweep_store_fields", text, "", s->store_fields, &s->store_fields, &set_store_fields));
  PetscCall(NMOptionHelp("-sweep_initial_state", &text));
  PetscCall(PetscOptionsString("-sweep_initial_state", text, "", s->initial_state, s->initial_state, sizeof(s->initial_state), &set_initial_state));
  PetscOptionsEnd();

  const PetscBool line = (PetscBool)(s->space == NM_SWEEP_LINE), ratio = (PetscBool)(s->space == NM_SWEEP_RATIO);
  const PetscBool tri = (PetscBool)(s->space == NM_SWEEP_SIMPLEX || s->space == NM_SWEEP_TRIANGLE);
  /* an analytic sweep ignores the options of the solves and their continuation
     (-sweep_starts, -sweep_reverse, ..., -tao_*), as the numeric panel's options file
     it reuses carries them (scripts/figures.sh); its journal options are refused
     (src/cli/sweep.c) */
  PetscCall(sweep_modes(comm, s));
  PetscCall(check_requires(comm, "-stability_modes", (PetscBool)(s->nmodes > 0), (PetscBool)(s->solve == NM_SWEEP_SOLVE_NUMERIC), "-sweep_solve numeric (an analytic sweep solves no state)"));
  PetscCall(check_requires(comm, "-sweep_store_fields", set_store_fields, (PetscBool)(s->solve == NM_SWEEP_SOLVE_NUMERIC), "-sweep_solve numeric (an analytic sweep solves no state)"));
  PetscCall(check_requires(comm, "-sweep_initial_state", set_initial_state, (PetscBool)(s->solve == NM_SWEEP_SOLVE_NUMERIC), "-sweep_solve numeric (an analytic sweep solves no state)"));
  PetscCheck(!set_initial_state || s->initial_state[0], comm, PETSC_ERR_USER_INPUT, "Option -sweep_initial_state needs a file FILE.h5 or FILE.h5:GROUP");
  PetscCall(check_requires(comm, "-sweep_param", set_param, line, "-sweep_space line (ratio sweeps k1/(k1+k3) and -sweep_param2)"));
  PetscCall(check_requires(comm, "-sweep_range", set_range, (PetscBool)(line || ratio), "-sweep_space line or ratio"));
  PetscCall(check_requires(comm, "-sweep_points", set_points, (PetscBool)(line || ratio), "-sweep_space line or ratio"));
  PetscCall(check_requires(comm, "-sweep_param2", set_param2, ratio, "-sweep_space ratio"));
  PetscCall(check_requires(comm, "-sweep_range2", set_range2, ratio, "-sweep_space ratio"));
  PetscCall(check_requires(comm, "-sweep_points2", set_points2, ratio, "-sweep_space ratio"));
  PetscCall(check_requires(comm, "-sweep_step", set_step, tri, "-sweep_space simplex or triangle"));
  PetscCall(check_requires(comm, "-sweep_sum", set_sum, (PetscBool)!line, "-sweep_space ratio, simplex or triangle"));
  PetscCheck(!set_range || nrange == 2, comm, PETSC_ERR_USER_INPUT, "Option -sweep_range needs two values a,b");
  PetscCheck(!set_range2 || nrange2 == 2, comm, PETSC_ERR_USER_INPUT, "Option -sweep_range2 needs two values a,b");
  PetscCheck(s->points >= 1 && s->points <= NM_SWEEP_MAX_POINTS, comm, PETSC_ERR_USER_INPUT, "Option -sweep_points must lie in [1, %d] (got %" PetscInt_FMT ")", NM_SWEEP_MAX_POINTS, s->points);
  PetscCheck(s->points2 >= 1 && s->points2 <= NM_SWEEP_MAX_POINTS, comm, PETSC_ERR_USER_INPUT, "Option -sweep_points2 must lie in [1, %d] (got %" PetscInt_FMT ")", NM_SWEEP_MAX_POINTS, s->points2);
  PetscCheck(s->segment >= 0, comm, PETSC_ERR_USER_INPUT, "Option -sweep_segment must be >= 0 (got %" PetscInt_FMT ")", s->segment);
  PetscCheck(!set_branches || s->starts == NM_SWEEP_STARTS_TRACK, comm, PETSC_ERR_USER_INPUT, "Option -sweep_branches is only meaningful with -sweep_starts track");
  PetscCheck(s->branches >= 0, comm, PETSC_ERR_USER_INPUT, "Option -sweep_branches must be >= 0 (got %" PetscInt_FMT ")", s->branches);
  if (line) {
    PetscCall(NMParamsCheckApplies(comm, "-sweep_param", s->param, base));
    PetscCall(check_range(comm, "-sweep_range", s->param, s->range, s->points));
  }
  if (ratio) {
    PetscCheck(s->param2 != NM_PARAM_K1 && s->param2 != NM_PARAM_K3 && s->param2 != NM_PARAM_K, comm, PETSC_ERR_USER_INPUT, "Option -sweep_param2 cannot be %s: the ratio axis sets k1 and k3", NMSweepParams[s->param2]);
    PetscCall(NMParamsCheckApplies(comm, "-sweep_param2", s->param2, base));
    PetscCheck(!PetscIsInfOrNanReal(s->range[0]) && !PetscIsInfOrNanReal(s->range[1]) && s->range[0] >= 0.0 && s->range[1] <= 1.0, comm, PETSC_ERR_USER_INPUT, "Option -sweep_range: the ratio k1/(k1+k3) must lie in [0, 1] (got %g,%g)",
               (double)s->range[0], (double)s->range[1]);
    PetscCall(check_range(comm, "-sweep_range", NM_PARAM_K1, s->range, s->points));
    PetscCall(check_range(comm, "-sweep_range2", s->param2, s->range2, s->points2));
    PetscCheck((double)s->points * (double)s->points2 <= NM_SWEEP_MAX_POINTS, comm, PETSC_ERR_USER_INPUT, "Options -sweep_points x -sweep_points2 make more than %d points", NM_SWEEP_MAX_POINTS);
    if (!set_sum) s->sum = base->moduli.k1 + base->moduli.k3;
    PetscCheck(s->sum > 0.0, comm, PETSC_ERR_USER_INPUT, "Option -sweep_sum: the scene's k1 + k3 is 0; give the sum k1 + k3 of the ratio axis with -sweep_sum");
  }
  if (tri) {
    PetscCheck(!PetscIsInfOrNanReal(s->step) && s->step > 0.0 && s->step <= 1.0, comm, PETSC_ERR_USER_INPUT, "Option -sweep_step must lie in (0, 1] (got %g)", (double)s->step);
    const double N = floor(1.0 / s->step + 0.5);
    PetscCheck(PetscAbsReal(N * s->step - 1.0) <= 1e-9, comm, PETSC_ERR_USER_INPUT, "Option -sweep_step: 1/step must be an integer (got %g, 1/step = %.6g)", (double)s->step, 1.0 / (double)s->step);
    PetscCheck((N + 1) * (N + 2) / 2 <= NM_SWEEP_MAX_POINTS, comm, PETSC_ERR_USER_INPUT, "Option -sweep_step %g makes more than %d points", (double)s->step, NM_SWEEP_MAX_POINTS);
    if (!set_sum) s->sum = 1.0;
  }
  if (!line) PetscCheck(!PetscIsInfOrNanReal(s->sum) && s->sum > 0.0, comm, PETSC_ERR_USER_INPUT, "Option -sweep_sum must be > 0 (got %g)", (double)s->sum);
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* The i-th of `count` equally spaced values over [a, b] (ends exact). */
static PetscReal linspace(const PetscReal r[2], PetscInt i, PetscInt count)
{
  if (count == 1 || i == 0) return r[0];
  if (i == count - 1) return r[1];
  return r[0] + (r[1] - r[0]) * (PetscReal)i / (PetscReal)(count - 1);
}

/* The points before segmenting, row after row. */
typedef struct {
  PetscInt   npoints, nrows, *row_start;
  NMParams  *params;
  PetscReal *axes;
} RawGrid;

static PetscErrorCode raw_alloc(RawGrid *g, PetscInt npoints, PetscInt nrows)
{
  PetscFunctionBeginUser;
  g->npoints = npoints;
  g->nrows   = nrows;
  PetscCall(PetscMalloc3(nrows + 1, &g->row_start, npoints, &g->params, 2 * npoints, &g->axes));
  PetscFunctionReturn(PETSC_SUCCESS);
}

static PetscErrorCode build_raw(const NMSweepSpec *s, const NMParams *base, RawGrid *g, NMSweepGrid *out)
{
  PetscInt k = 0;

  PetscFunctionBeginUser;
  switch (s->space) {
  case NM_SWEEP_LINE:
    PetscCall(raw_alloc(g, s->points, 1));
    g->row_start[0] = 0;
    for (PetscInt i = 0; i < s->points; i++, k++) {
      const PetscReal v = linspace(s->range, i, s->points);
      g->params[k]      = *base;
      PetscCall(NMParamsSetValue(&g->params[k], s->param, v));
      g->axes[2 * k]     = v;
      g->axes[2 * k + 1] = 0.0;
    }
    PetscCall(PetscStrncpy(out->axis_names[0], NMSweepParams[s->param], sizeof(out->axis_names[0])));
    PetscCall(PetscStrncpy(out->axis_names[1], "none", sizeof(out->axis_names[1])));
    PetscCall(PetscSNPrintf(out->description, sizeof(out->description), "line %s in [%.10g, %.10g], %" PetscInt_FMT " points", NMSweepParams[s->param], (double)s->range[0], (double)s->range[1], s->points));
    break;
  case NM_SWEEP_RATIO:
    PetscCall(raw_alloc(g, s->points * s->points2, s->points2));
    for (PetscInt j = 0; j < s->points2; j++) {
      const PetscReal v2 = linspace(s->range2, j, s->points2);
      g->row_start[j]    = k;
      for (PetscInt i = 0; i < s->points; i++, k++) {
        const PetscReal rho = linspace(s->range, i, s->points);
        g->params[k]        = *base;
        PetscCall(NMParamsSetValue(&g->params[k], s->param2, v2));
        g->params[k].moduli.k1 = rho * s->sum;
        g->params[k].moduli.k3 = (1.0 - rho) * s->sum;
        g->axes[2 * k]         = rho;
        g->axes[2 * k + 1]     = v2;
      }
    }
    PetscCall(PetscStrncpy(out->axis_names[0], "k1/(k1+k3)", sizeof(out->axis_names[0])));
    PetscCall(PetscStrncpy(out->axis_names[1], NMSweepParams[s->param2], sizeof(out->axis_names[1])));
    PetscCall(PetscSNPrintf(out->description, sizeof(out->description), "ratio k1/(k1+k3) in [%.10g, %.10g] (%" PetscInt_FMT " points, k1 + k3 = %.10g) x %s in [%.10g, %.10g] (%" PetscInt_FMT " rows)", (double)s->range[0], (double)s->range[1],
                            s->points, (double)s->sum, NMSweepParams[s->param2], (double)s->range2[0], (double)s->range2[1], s->points2));
    break;
  case NM_SWEEP_SIMPLEX:
  case NM_SWEEP_TRIANGLE: {
    const PetscInt N = (PetscInt)floor(1.0 / s->step + 0.5);
    PetscCall(raw_alloc(g, (N + 1) * (N + 2) / 2, N + 1));
    /* row j: the second axis fixed at j S/N; along it the first axis i S/N, i = 0..N-j */
    for (PetscInt j = 0; j <= N; j++) {
      g->row_start[j] = k;
      for (PetscInt i = 0; i <= N - j; i++, k++) {
        const PetscReal a = s->sum * (PetscReal)i / (PetscReal)N, b = s->sum * (PetscReal)j / (PetscReal)N, c = s->sum * (PetscReal)(N - i - j) / (PetscReal)N;
        g->params[k] = *base;
        if (s->space == NM_SWEEP_SIMPLEX) {
          /* k1 = a, k3 = b, k2 = the rest: rows of constant k3 */
          g->params[k].moduli.k1 = a;
          g->params[k].moduli.k3 = b;
          g->params[k].moduli.k2 = c;
        } else {
          /* kB = a, sigma = b, k = the rest */
          g->params[k].moduli.kB    = a;
          g->params[k].moduli.sigma = b;
          PetscCall(NMParamsSetValue(&g->params[k], NM_PARAM_K, c));
        }
        g->axes[2 * k]     = a;
        g->axes[2 * k + 1] = b;
      }
    }
    if (s->space == NM_SWEEP_SIMPLEX) {
      PetscCall(PetscStrncpy(out->axis_names[0], "k1", sizeof(out->axis_names[0])));
      PetscCall(PetscStrncpy(out->axis_names[1], "k3", sizeof(out->axis_names[1])));
      PetscCall(PetscSNPrintf(out->description, sizeof(out->description), "simplex k1 + k2 + k3 = %.10g, step %.10g (%" PetscInt_FMT " points)", (double)s->sum, (double)s->step, g->npoints));
    } else {
      PetscCall(PetscStrncpy(out->axis_names[0], "kB", sizeof(out->axis_names[0])));
      PetscCall(PetscStrncpy(out->axis_names[1], "sigma", sizeof(out->axis_names[1])));
      PetscCall(PetscSNPrintf(out->description, sizeof(out->description), "triangle k + kB + sigma = %.10g (k1 = k2 = k3 = k/3), step %.10g (%" PetscInt_FMT " points)", (double)s->sum, (double)s->step, g->npoints));
    }
  } break;
  }
  g->row_start[g->nrows] = k;
  PetscFunctionReturn(PETSC_SUCCESS);
}

/*
  NMSweepGridCreate - the points of the sweep `s` around the scene `base`, each
  validated, in rows (cut into segments with -sweep_segment). Collective (every rank
  builds the same grid; an invalid point is an error on every rank).
*/
PetscErrorCode NMSweepGridCreate(MPI_Comm comm, const NMSweepSpec *s, const NMParams *base, NMSweepGrid *grid)
{
  RawGrid  raw;
  PetscInt nrows = 0;

  PetscFunctionBeginUser;
  PetscCall(PetscMemzero(grid, sizeof(*grid)));
  PetscCall(build_raw(s, base, &raw, grid));
  for (PetscInt r = 0; r < raw.nrows; r++) {
    const PetscInt len = raw.row_start[r + 1] - raw.row_start[r];
    nrows += s->segment > 0 ? (len + s->segment - 1) / s->segment : 1;
  }
  if (s->reverse)
    for (PetscInt r = 0; r < raw.nrows; r++)
      for (PetscInt a = raw.row_start[r], b = raw.row_start[r + 1] - 1; a < b; a++, b--) {
        const NMParams  p  = raw.params[a];
        const PetscReal x0 = raw.axes[2 * a], x1 = raw.axes[2 * a + 1];
        raw.params[a]       = raw.params[b];
        raw.axes[2 * a]     = raw.axes[2 * b];
        raw.axes[2 * a + 1] = raw.axes[2 * b + 1];
        raw.params[b]       = p;
        raw.axes[2 * b]     = x0;
        raw.axes[2 * b + 1] = x1;
      }
  grid->npoints = raw.npoints;
  grid->nrows   = nrows;
  PetscCall(PetscMalloc4(nrows + 1, &grid->row_start, raw.npoints, &grid->params, raw.npoints * NM_SWEEP_NVALUES, &grid->values, 2 * raw.npoints, &grid->axes));
  nrows = 0;
  for (PetscInt r = 0; r < raw.nrows; r++)
    for (PetscInt k = raw.row_start[r]; k < raw.row_start[r + 1]; k++)
      if (k == raw.row_start[r] || (s->segment > 0 && (k - raw.row_start[r]) % s->segment == 0)) grid->row_start[nrows++] = k;
  grid->row_start[nrows] = raw.npoints;
  for (PetscInt k = 0; k < raw.npoints; k++) {
    grid->params[k]       = raw.params[k];
    grid->axes[2 * k]     = raw.axes[2 * k];
    grid->axes[2 * k + 1] = raw.axes[2 * k + 1];
    for (int v = 0; v < NM_SWEEP_NVALUES; v++) grid->values[k * NM_SWEEP_NVALUES + v] = NMParamsGetValue(&grid->params[k], (NMParamName)v);
    PetscCall(NMParamsValidate(comm, &grid->params[k]));
  }
  PetscCall(PetscFree3(raw.row_start, raw.params, raw.axes));
  PetscFunctionReturn(PETSC_SUCCESS);
}

PetscErrorCode NMSweepGridDestroy(NMSweepGrid *grid)
{
  PetscFunctionBeginUser;
  PetscCall(PetscFree4(grid->row_start, grid->params, grid->values, grid->axes));
  PetscCall(PetscMemzero(grid, sizeof(*grid)));
  PetscFunctionReturn(PETSC_SUCCESS);
}

/*
  NMSweepFlatPhase - the uniform phase of the flat state whose shape stability a
  point records: the prescribed phase, else the fixed edge phase, else the aster (0).
*/
PetscErrorCode NMSweepFlatPhase(const NMParams *p, PetscReal *psi)
{
  PetscFunctionBeginUser;
  if (p->phase_mode == NM_PHASE_PRESCRIBED) *psi = p->phase;
  else if (p->bc_phase == NM_EDGE_PHASE_FIXED) *psi = p->phase_edge;
  else *psi = 0.0;
  PetscFunctionReturn(PETSC_SUCCESS);
}
