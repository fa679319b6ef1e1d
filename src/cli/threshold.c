/* nemamorph threshold: where the flat state's lowest shape eigenvalue crosses zero as
   one parameter varies, for one or several core radii, beside SI eq:43, and with
   -stability_modes for every angular mode m; or a scan of that eigenvalue along a
   parameter line. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "commands.h"
#include "nemamorph/private/optionstable.h"
#include "nemamorph/private/paramsimpl.h"

#define NM_MAX_RADII 32

typedef struct {
  NMParamName     param;
  PetscReal       range[2], tol;
  PetscReal       radii[NM_MAX_RADII];
  PetscInt        nradii;
  char            scan[256];
  PetscBool       do_scan, strict, richardson;
  NMSummaryFormat format;
  PetscBool       modes_set; /* -stability_modes: a search per angular mode m as well */
  PetscInt        nmodes, *modes;
  NMCoreModel     core;
} NMThresholdOptions;

static PetscErrorCode threshold_options(MPI_Comm comm, const NMParams *params, NMThresholdOptions *opt)
{
  const char *text;
  PetscInt    nrange = 2;
  PetscBool   set_range;

  PetscFunctionBeginUser;
  PetscCall(PetscMemzero(opt, sizeof(*opt)));
  opt->param    = NM_PARAM_K1;
  opt->range[0] = 0.0;
  opt->range[1] = 1.0;
  opt->tol      = 1e-8;
  opt->nradii   = NM_MAX_RADII;
  opt->radii[0] = params->core_radius;
  PetscCall(NMOptionsCheckListLength(comm, "-threshold_range", 2));
  PetscCall(NMOptionsCheckListLength(comm, "-threshold_core_radii", NM_MAX_RADII));
  PetscOptionsBegin(comm, NULL, "nemamorph threshold", "");
  PetscCall(NMOptionHelp("-threshold_param", &text));
  PetscCall(NMParamsOptionsEnum(PetscOptionsObject, "-threshold_param", text, PETSC_TRUE, &opt->param, NULL));
  PetscCall(NMOptionHelp("-threshold_range", &text));
  PetscCall(PetscOptionsRealArray("-threshold_range", text, "", opt->range, &nrange, &set_range));
  PetscCall(NMOptionHelp("-threshold_tol", &text));
  PetscCall(PetscOptionsReal("-threshold_tol", text, "", opt->tol, &opt->tol, NULL));
  PetscCall(NMOptionHelp("-threshold_core_radii", &text));
  PetscCall(PetscOptionsRealArray("-threshold_core_radii", text, "", opt->radii, &opt->nradii, NULL));
  PetscCall(NMOptionHelp("-threshold_scan", &text));
  PetscCall(PetscOptionsString("-threshold_scan", text, "", opt->scan, opt->scan, sizeof(opt->scan), &opt->do_scan));
  PetscCall(NMOptionCommandHelp("-summary_format", NM_CMD_THRESHOLD, &text));
  PetscCall(PetscOptionsEnum("-summary_format", text, "", NMSummaryFormats, (PetscEnum)opt->format, (PetscEnum *)&opt->format, NULL));
  PetscCall(NMOptionCommandHelp("-strict", NM_CMD_THRESHOLD, &text));
  PetscCall(PetscOptionsBool("-strict", text, "", opt->strict, &opt->strict, NULL));
  PetscCall(NMOptionCommandHelp("-solve_richardson", NM_CMD_THRESHOLD, &text));
  PetscCall(PetscOptionsBool("-solve_richardson", text, "", opt->richardson, &opt->richardson, NULL));
  PetscOptionsEnd();
  PetscCall(NMModesFromOptions(comm, &opt->modes_set, &opt->nmodes, &opt->modes, &opt->core));
  PetscCheck(!opt->modes_set || (!opt->do_scan && !opt->richardson), comm, PETSC_ERR_USER_INPUT, "Option -stability_modes searches a critical value per angular mode; it does not combine with %s",
             opt->do_scan ? "-threshold_scan" : "-solve_richardson");
  PetscCheck(!opt->richardson || !opt->do_scan, comm, PETSC_ERR_USER_INPUT, "Option -solve_richardson extrapolates critical values; it does not apply to -threshold_scan");
  if (opt->richardson) PetscCall(NMRichardsonCheckParams(comm, params, 2));
  PetscCheck(!set_range || nrange == 2, comm, PETSC_ERR_USER_INPUT, "Option -threshold_range needs two values a,b");
  PetscCheck(!PetscIsInfOrNanReal(opt->range[0]) && !PetscIsInfOrNanReal(opt->range[1]) && opt->range[0] < opt->range[1], comm, PETSC_ERR_USER_INPUT, "Option -threshold_range needs finite a < b (got %g,%g)", (double)opt->range[0],
             (double)opt->range[1]);
  PetscCall(NMParamsCheckInterval(comm, "-threshold_range", opt->param, opt->range));
  PetscCheck(!PetscIsInfOrNanReal(opt->tol) && opt->tol > 0.0, comm, PETSC_ERR_USER_INPUT, "Option -threshold_tol must be > 0 (got %g)", (double)opt->tol);
  if (opt->nradii == 0) opt->nradii = 1;
  PetscCheck(!opt->modes_set || opt->nradii == 1, comm, PETSC_ERR_USER_INPUT, "Option -stability_modes searches at one core radius; give -threshold_core_radii one value (got %" PetscInt_FMT ") or use -core_radius", opt->nradii);
  for (PetscInt k = 0; k < opt->nradii; k++) PetscCheck(opt->radii[k] > 0.0 && opt->radii[k] < 1.0, comm, PETSC_ERR_USER_INPUT, "Option -threshold_core_radii: each core radius must lie in (0, 1) (got %.17g)", (double)opt->radii[k]);
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* Least-squares fit of q(Delta) = a + b / ln(1/Delta)^2; returns a (the Delta -> 0 limit). */
static PetscReal extrapolate(const PetscReal *radii, const PetscReal *values, PetscInt count)
{
  PetscReal sx = 0, sy = 0, sxx = 0, sxy = 0;
  PetscInt  m = 0;

  for (PetscInt k = 0; k < count; k++) {
    if (PetscIsInfOrNanReal(values[k])) continue;
    const PetscReal x = 1.0 / PetscSqr(PetscLogReal(1.0 / radii[k]));
    sx += x, sy += values[k], sxx += x * x, sxy += x * values[k], m++;
  }
  if (m < 2) return NAN;
  const PetscReal slope = (m * sxy - sx * sy) / (m * sxx - sx * sx);
  return (sy - slope * sx) / m;
}

/* -stability_modes: what the mode spectrum needs (NMModesCheckProblem, as solve and sweep
   check it), refused before any search (the other conditions of the flat state are
   NMModeSpectrumCompute's). */
static PetscErrorCode check_modes(MPI_Comm comm, const NMParams *params, const NMThresholdOptions *opt)
{
  NMProblem prob;

  PetscFunctionBeginUser;
  if (!opt->modes_set) PetscFunctionReturn(PETSC_SUCCESS);
  PetscCall(NMProblemCreate(comm, params, &prob));
  PetscCall(NMModesCheckProblem(prob, opt->nmodes, opt->modes));
  PetscCall(NMProblemDestroy(&prob));
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* One line of the human table for a core radius whose search did not converge. */
static const char *status_phrase(NMThresholdStatus status)
{
  switch (status) {
  case NM_THRESHOLD_NO_CROSSING: return "no crossing in this range (lambda_min_shape has one sign at both ends)";
  case NM_THRESHOLD_EIGEN_NOT_CONVERGED: return "NOT CONVERGED: an eigen-solve did not converge";
  case NM_THRESHOLD_MAX_ITERATIONS: return "NOT CONVERGED: Brent's method did not meet -threshold_tol";
  default: return "";
  }
}

/* -solve_richardson: each critical value on 2n cells too, and their extrapolation (NaN
   unless both searches converged). */
typedef struct {
  PetscInt          order;
  PetscReal         critical[NM_MAX_RADII], extrapolated[NM_MAX_RADII], estimate[NM_MAX_RADII];
  NMThresholdStatus status[NM_MAX_RADII];
} NMThresholdRichardson;

static PetscErrorCode threshold_richardson(MPI_Comm comm, const NMParams *params, const NMThresholdOptions *opt, const PetscReal *critical, const NMThresholdStatus *status, NMThresholdRichardson *rich, PetscBool *converged)
{
  NMProblem prob;

  PetscFunctionBeginUser;
  PetscCall(NMProblemCreate(comm, params, &prob)); /* the order of its discretization */
  PetscCall(NMProblemGetConvergenceOrder(prob, &rich->order));
  PetscCall(NMProblemDestroy(&prob));
  for (PetscInt k = 0; k < opt->nradii; k++) {
    NMParams p    = *params;
    p.core_radius = opt->radii[k];
    p.n           = 2 * params->n;
    PetscCall(NMThresholdFind(comm, &p, opt->param, opt->range, opt->tol, &rich->critical[k], &rich->status[k]));
    rich->extrapolated[k] = rich->estimate[k] = NAN;
    if (rich->status[k] != NM_THRESHOLD_CONVERGED) *converged = PETSC_FALSE;
    else if (status[k] == NM_THRESHOLD_CONVERGED) PetscCall(NMRichardsonExtrapolate(critical[k], rich->critical[k], rich->order, &rich->extrapolated[k], &rich->estimate[k]));
    if (opt->format == NM_SUMMARY_HUMAN) PetscCall(PetscFPrintf(comm, PETSC_STDERR, "  [%" PetscInt_FMT "/%" PetscInt_FMT "] core radius %g done on 2n = %" PetscInt_FMT " cells\n", k + 1, opt->nradii, (double)opt->radii[k], p.n));
  }
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* -stability_modes: the critical value of every angular mode m (at the first core
   radius), and the one met first going from range[0] to range[1]. */
typedef struct {
  PetscReal         *critical;
  NMThresholdStatus *status;
  PetscInt           first;     /* index into the modes of the lowest critical value; -1 when none crossed */
  PetscBool          converged; /* every search ended converged or with no crossing */
} NMThresholdModes;

static PetscErrorCode threshold_modes(MPI_Comm comm, const NMParams *params, const NMThresholdOptions *opt, NMThresholdModes *tm)
{
  NMParams p    = *params;
  p.core_radius = opt->radii[0];

  PetscFunctionBeginUser;
  PetscCall(PetscMalloc2(opt->nmodes, &tm->critical, opt->nmodes, &tm->status));
  tm->first     = -1;
  tm->converged = PETSC_TRUE;
  for (PetscInt k = 0; k < opt->nmodes; k++) {
    PetscCall(NMThresholdFindMode(comm, &p, opt->param, opt->range, opt->tol, opt->modes[k], opt->core, &tm->critical[k], &tm->status[k]));
    if (tm->status[k] != NM_THRESHOLD_CONVERGED && tm->status[k] != NM_THRESHOLD_NO_CROSSING) tm->converged = PETSC_FALSE;
    if (tm->status[k] == NM_THRESHOLD_CONVERGED && (tm->first < 0 || tm->critical[k] < tm->critical[tm->first])) tm->first = k;
    if (opt->format == NM_SUMMARY_HUMAN) PetscCall(PetscFPrintf(comm, PETSC_STDERR, "  [%" PetscInt_FMT "/%" PetscInt_FMT "] mode m = %" PetscInt_FMT " done\n", k + 1, opt->nmodes, opt->modes[k]));
  }
  PetscFunctionReturn(PETSC_SUCCESS);
}

static void threshold_modes_json(const NMThresholdOptions *opt, const NMThresholdModes *tm, NMJson *js)
{
  nm_json_string(js, "core_model", NMCoreModels[opt->core]);
  nm_json_open(js, "critical_by_mode", '[');
  for (PetscInt k = 0; k < opt->nmodes; k++) {
    nm_json_open(js, NULL, '{');
    nm_json_int(js, "m", (long)opt->modes[k]);
    nm_json_real(js, "critical_value", tm->critical[k]);
    nm_json_string(js, "status", NMThresholdStatuses[tm->status[k]]);
    nm_json_close(js, '}');
  }
  nm_json_close(js, ']');
  if (tm->first >= 0) nm_json_int(js, "first_mode", (long)opt->modes[tm->first]);
  else nm_json_real(js, "first_mode", NAN);
  nm_json_real(js, "first_critical_value", tm->first >= 0 ? tm->critical[tm->first] : NAN);
  nm_json_bool(js, "modes_converged", tm->converged);
}

static PetscErrorCode threshold_modes_view(MPI_Comm comm, const NMThresholdOptions *opt, const NMThresholdModes *tm)
{
  PetscFunctionBeginUser;
  PetscCall(PetscPrintf(comm, "  angular modes (core model %s, core radius %g): where the shape block of mode m crosses zero\n", NMCoreModels[opt->core], (double)opt->radii[0]));
  PetscCall(PetscPrintf(comm, "    %4s  critical %-12s\n", "m", NMParamNames[opt->param]));
  for (PetscInt k = 0; k < opt->nmodes; k++) {
    if (tm->status[k] != NM_THRESHOLD_CONVERGED) PetscCall(PetscPrintf(comm, "    %4" PetscInt_FMT "  %s\n", opt->modes[k], status_phrase(tm->status[k])));
    else PetscCall(PetscPrintf(comm, "    %4" PetscInt_FMT "  %.10f\n", opt->modes[k], (double)tm->critical[k]));
  }
  if (tm->first >= 0) PetscCall(PetscPrintf(comm, "  first crossing from %s = %g: m = %" PetscInt_FMT " at %.10f\n", NMParamNames[opt->param], (double)opt->range[0], opt->modes[tm->first], (double)tm->critical[tm->first]));
  else PetscCall(PetscPrintf(comm, "  no angular mode crosses zero in this range\n"));
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* The JSON summary, on rank 0; the discretization's keys from a problem of the scene,
   made on every rank (NMProblemCreate is collective). */
static PetscErrorCode threshold_json(MPI_Comm comm, const NMParams *params, const NMThresholdOptions *opt, const PetscReal *critical, const NMThresholdStatus *status, const NMThresholdRichardson *rich, const NMThresholdModes *tm, PetscReal analytic,
                                     PetscReal extrapolated, PetscBool converged)
{
  NMProblem   prob;
  PetscMPIInt rank;

  PetscFunctionBeginUser;
  PetscCallMPI(MPI_Comm_rank(comm, &rank));
  PetscCall(NMProblemCreate(comm, params, &prob));
  if (rank == 0) {
    NMJson js;
    NMSummaryJsonBegin(&js, "nemamorph-threshold-summary-1", "threshold");
    nm_json_string(&js, "parameter", NMParamNames[opt->param]);
    nm_json_bool(&js, "converged", converged);
    nm_json_string(&js, "status", NMThresholdStatuses[status[0]]);
    nm_json_real(&js, "critical_value", critical[0]);
    nm_json_real(&js, "analytic_value", analytic);
    if (opt->richardson) {
      nm_json_int(&js, "richardson_order", (long)rich->order);
      nm_json_string(&js, "status_2n", NMThresholdStatuses[rich->status[0]]);
      nm_json_real(&js, "critical_2n", rich->critical[0]);
      nm_json_real(&js, "critical_extrapolated", rich->extrapolated[0]);
      nm_json_real(&js, "critical_error_estimate", rich->estimate[0]);
    }
    PetscCall(NMDiscretizationJson(prob, &js));
    nm_json_real(&js, "core_radius", opt->radii[0]);
    nm_json_real(&js, "phase", params->phase);
    nm_json_open(&js, "range", '[');
    nm_json_real(&js, NULL, opt->range[0]);
    nm_json_real(&js, NULL, opt->range[1]);
    nm_json_close(&js, ']');
    if (opt->nradii > 1) {
      nm_json_open(&js, "by_core_radius", '[');
      for (PetscInt k = 0; k < opt->nradii; k++) {
        nm_json_open(&js, NULL, '{');
        nm_json_real(&js, "core_radius", opt->radii[k]);
        nm_json_real(&js, "critical_value", critical[k]);
        nm_json_string(&js, "status", NMThresholdStatuses[status[k]]);
        if (opt->richardson) {
          nm_json_real(&js, "critical_2n", rich->critical[k]);
          nm_json_real(&js, "critical_extrapolated", rich->extrapolated[k]);
          nm_json_real(&js, "critical_error_estimate", rich->estimate[k]);
        }
        nm_json_close(&js, '}');
      }
      nm_json_close(&js, ']');
      nm_json_real(&js, "extrapolated_value", extrapolated);
    }
    if (opt->modes_set) threshold_modes_json(opt, tm, &js);
    PetscCall(NMParamsJson(params, &js));
    nm_json_end(&js);
  }
  PetscCall(NMProblemDestroy(&prob));
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* The human report of a threshold search. */
static PetscErrorCode threshold_view(MPI_Comm comm, const NMParams *params, const NMThresholdOptions *opt, const PetscReal *critical, const NMThresholdStatus *status, const NMThresholdRichardson *rich, PetscReal analytic, PetscReal extrapolated,
                                     PetscBool converged)
{
  PetscFunctionBeginUser;
  PetscCall(PetscPrintf(comm, "nemamorph threshold: %s in [%g, %g] where the flat state (psi = %g) loses shape stability; grid %s, n %" PetscInt_FMT "\n", NMParamNames[opt->param], (double)opt->range[0], (double)opt->range[1], (double)params->phase,
                        NMGridTypes[params->grid], params->n));
  PetscCall(PetscPrintf(comm, "  core_radius   critical %-12s\n", NMParamNames[opt->param]));
  for (PetscInt k = 0; k < opt->nradii; k++) {
    if (status[k] != NM_THRESHOLD_CONVERGED) PetscCall(PetscPrintf(comm, "  %-12.3g  %s\n", (double)opt->radii[k], status_phrase(status[k])));
    else PetscCall(PetscPrintf(comm, "  %-12.3g  %.10f\n", (double)opt->radii[k], (double)critical[k]));
  }
  if (opt->richardson) {
    PetscCall(PetscPrintf(comm, "  Richardson in the grid (order %" PetscInt_FMT "): critical %s on 2n = %" PetscInt_FMT " cells, extrapolated, error estimate of the 2n value\n", rich->order, NMParamNames[opt->param], 2 * params->n));
    for (PetscInt k = 0; k < opt->nradii; k++) {
      if (rich->status[k] != NM_THRESHOLD_CONVERGED) PetscCall(PetscPrintf(comm, "  %-12.3g  2n: %s\n", (double)opt->radii[k], status_phrase(rich->status[k])));
      else if (status[k] != NM_THRESHOLD_CONVERGED) PetscCall(PetscPrintf(comm, "  %-12.3g  %.10f  not extrapolated: no critical value on n cells\n", (double)opt->radii[k], (double)rich->critical[k]));
      else PetscCall(PetscPrintf(comm, "  %-12.3g  %.10f  %.10f  %+.3e\n", (double)opt->radii[k], (double)rich->critical[k], (double)rich->extrapolated[k], (double)rich->estimate[k]));
    }
  }
  if (opt->nradii > 1 && converged) PetscCall(PetscPrintf(comm, "  extrapolated to Delta -> 0 (least squares in 1/ln(1/Delta)^2): %.10f\n", (double)extrapolated));
  else if (opt->nradii > 1) PetscCall(PetscPrintf(comm, "  not extrapolated to Delta -> 0: some core radius has no critical value\n"));
  if (PetscIsInfOrNanReal(analytic)) PetscCall(PetscPrintf(comm, "  SI eq:43 (Delta -> 0): no crossing in this range\n"));
  else PetscCall(PetscPrintf(comm, "  SI eq:43 (Delta -> 0): %.10f\n", (double)analytic));
  PetscFunctionReturn(PETSC_SUCCESS);
}

static PetscErrorCode run_threshold(MPI_Comm comm, const NMParams *params, const NMThresholdOptions *opt, PetscBool *converged)
{
  PetscReal             critical[NM_MAX_RADII], extrapolated;
  NMThresholdStatus     status[NM_MAX_RADII];
  NMThresholdRichardson rich;
  NMThresholdModes      tm       = {NULL, NULL, -1, PETSC_TRUE};
  const PetscReal       analytic = NMThresholdAnalytic(params, opt->param, opt->range);

  PetscFunctionBeginUser;
  PetscCall(PetscMemzero(&rich, sizeof(rich)));
  *converged = PETSC_TRUE;
  for (PetscInt k = 0; k < opt->nradii; k++) {
    NMParams p    = *params;
    p.core_radius = opt->radii[k];
    PetscCall(NMThresholdFind(comm, &p, opt->param, opt->range, opt->tol, &critical[k], &status[k]));
    if (status[k] != NM_THRESHOLD_CONVERGED) *converged = PETSC_FALSE;
    if (opt->format == NM_SUMMARY_HUMAN) PetscCall(PetscFPrintf(comm, PETSC_STDERR, "  [%" PetscInt_FMT "/%" PetscInt_FMT "] core radius %g done\n", k + 1, opt->nradii, (double)opt->radii[k]));
  }
  if (opt->richardson) PetscCall(threshold_richardson(comm, params, opt, critical, status, &rich, converged));
  if (opt->modes_set) PetscCall(threshold_modes(comm, params, opt, &tm));
  extrapolated = *converged ? extrapolate(opt->radii, critical, opt->nradii) : NAN; /* from every radius or none */
  if (opt->format == NM_SUMMARY_JSON) PetscCall(threshold_json(comm, params, opt, critical, status, &rich, &tm, analytic, extrapolated, *converged));
  else PetscCall(threshold_view(comm, params, opt, critical, status, &rich, analytic, extrapolated, *converged));
  if (opt->modes_set && opt->format == NM_SUMMARY_HUMAN) PetscCall(threshold_modes_view(comm, opt, &tm));
  if (!tm.converged) *converged = PETSC_FALSE; /* for -strict */
  PetscCall(PetscFree2(tm.critical, tm.status));
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* "k1:0:1:41" */
static PetscErrorCode parse_scan(MPI_Comm comm, const char *spec, NMParamName *param, PetscReal *from, PetscReal *to, PetscInt *count)
{
  char      copy[256], *field[4], *end;
  double    a, b;
  PetscInt  m     = 0;
  int       nf    = 0;
  PetscBool match = PETSC_FALSE;

  PetscFunctionBeginUser;
  PetscCall(PetscStrncpy(copy, spec, sizeof(copy)));
  for (char *c = copy, *start = copy;; c++) {
    if (*c != ':' && *c != '\0') continue;
    const PetscBool last = (PetscBool)(*c == '\0');
    if (nf < 4) field[nf] = start;
    nf++, *c = '\0', start = c + 1;
    if (last) break;
  }
  PetscCheck(nf == 4, comm, PETSC_ERR_USER_INPUT, "Option -threshold_scan wants name:from:to:count, e.g. k1:0:1:41 (got \"%s\")", spec);
  a = strtod(field[1], &end);
  PetscCheck(end != field[1] && *end == '\0', comm, PETSC_ERR_USER_INPUT, "Option -threshold_scan wants name:from:to:count, e.g. k1:0:1:41 (got \"%s\")", spec);
  b = strtod(field[2], &end);
  PetscCheck(end != field[2] && *end == '\0', comm, PETSC_ERR_USER_INPUT, "Option -threshold_scan wants name:from:to:count, e.g. k1:0:1:41 (got \"%s\")", spec);
  const int bad = NMOptionsParseInt(field[3], &m);
  PetscCheck(bad != 1, comm, PETSC_ERR_USER_INPUT, "Option -threshold_scan wants name:from:to:count with an integer count, e.g. k1:0:1:41 (got \"%s\")", spec);
  PetscCheck(bad == 0 && m >= 2 && m <= 100000, comm, PETSC_ERR_USER_INPUT, "Option -threshold_scan: need 2 <= count <= 100000 (got count \"%s\" in \"%s\")", field[3], spec);
  PetscCall(NMParamsFind(field[0], PETSC_TRUE, param, &match));
  PetscCheck(match, comm, PETSC_ERR_USER_INPUT, "Option -threshold_scan: unknown parameter \"%s\" (k1, k2, k3, kB, sigma, phase, core_radius)", field[0]);
  PetscCheck(isfinite(a) && isfinite(b), comm, PETSC_ERR_USER_INPUT, "Option -threshold_scan: need finite ends (got \"%s\")", spec);
  *from = a, *to = b, *count = m;
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* The JSON summary of a scan, on rank 0; the discretization's keys as in threshold_json. */
static PetscErrorCode scan_json(MPI_Comm comm, const NMParams *params, NMParamName param, PetscReal from, PetscReal to, PetscInt count, const PetscReal *lambda, PetscBool converged)
{
  NMProblem   prob;
  PetscMPIInt rank;

  PetscFunctionBeginUser;
  PetscCallMPI(MPI_Comm_rank(comm, &rank));
  PetscCall(NMProblemCreate(comm, params, &prob));
  if (rank == 0) {
    NMJson js;
    NMSummaryJsonBegin(&js, "nemamorph-threshold-scan-summary-1", "threshold");
    nm_json_string(&js, "scan", NMParamNames[param]);
    nm_json_bool(&js, "converged", converged);
    nm_json_open(&js, "values", '[');
    for (PetscInt k = 0; k < count; k++) nm_json_real(&js, NULL, from + (to - from) * k / (count - 1));
    nm_json_close(&js, ']');
    nm_json_open(&js, "lambda_min_shape", '[');
    for (PetscInt k = 0; k < count; k++) nm_json_real(&js, NULL, lambda[k]);
    nm_json_close(&js, ']');
    PetscCall(NMDiscretizationJson(prob, &js));
    nm_json_real(&js, "core_radius", params->core_radius);
    PetscCall(NMParamsJson(params, &js));
    nm_json_end(&js);
  }
  PetscCall(NMProblemDestroy(&prob));
  PetscFunctionReturn(PETSC_SUCCESS);
}

static PetscErrorCode run_scan(MPI_Comm comm, const NMParams *params, const NMThresholdOptions *opt, PetscBool *converged)
{
  NMParamName param = NM_PARAM_K1;
  PetscReal   from = 0, to = 0, *lambda;
  PetscInt    count = 0;

  PetscFunctionBeginUser;
  PetscCall(parse_scan(comm, opt->scan, &param, &from, &to, &count));
  PetscCall(PetscMalloc1(count, &lambda));
  *converged = PETSC_TRUE;
  for (PetscInt k = 0; k < count; k++) {
    NMParams p = *params;
    PetscCall(NMParamsSetValue(&p, param, from + (to - from) * k / (count - 1)));
    PetscCall(NMParamsValidate(comm, &p));
    PetscCall(NMFlatShapeEigenvalue(comm, &p, &lambda[k]));
    if (PetscIsNanReal(lambda[k])) *converged = PETSC_FALSE; /* the eigen-solve did not converge */
  }
  if (opt->format == NM_SUMMARY_JSON) PetscCall(scan_json(comm, params, param, from, to, count, lambda, *converged));
  else {
    PetscCall(PetscPrintf(comm, "# %-14s lambda_min_shape (flat state, psi = %g)\n", NMParamNames[param], (double)params->phase));
    for (PetscInt k = 0; k < count; k++) {
      const double value = (double)(from + (to - from) * k / (count - 1));
      if (PetscIsNanReal(lambda[k])) PetscCall(PetscPrintf(comm, "  %-14.8g NOT CONVERGED (eigen-solve)\n", value));
      else PetscCall(PetscPrintf(comm, "  %-14.8g %+.10e\n", value, (double)lambda[k]));
    }
  }
  PetscCall(PetscFree(lambda));
  PetscFunctionReturn(PETSC_SUCCESS);
}

/*
  NMCommandThreshold - the threshold search (or scan) of the flat state's shape stability.
*/
PetscErrorCode NMCommandThreshold(MPI_Comm comm)
{
  NMParams           params;
  NMThresholdOptions opt;
  PetscBool          help, converged = PETSC_FALSE;

  PetscFunctionBeginUser;
  PetscCall(NMParamsSetDefaults(&params));
  PetscCall(NMParamsSetFromOptionsFor(comm, PETSC_TRUE, &params));
  PetscCall(threshold_options(comm, &params, &opt));
  PetscCall(NMSpectrumCheckEPSOptions(comm, "threshold_")); /* NMFlatShapeEigenvalue's -threshold_eps_* */
  PetscCall(PetscOptionsHasHelp(NULL, &help));
  if (help) { /* list the discretization's options (-quadrature), read where the problem is created */
    NMProblem prob;
    PetscCall(NMProblemCreate(comm, &params, &prob));
    PetscCall(NMProblemDestroy(&prob));
    PetscCall(PetscFree(opt.modes));
    PetscFunctionReturn(PETSC_SUCCESS);
  }
  PetscCall(check_modes(comm, &params, &opt));
  if (opt.do_scan) PetscCall(run_scan(comm, &params, &opt, &converged));
  else PetscCall(run_threshold(comm, &params, &opt, &converged));
  PetscCall(PetscFree(opt.modes));
  PetscCheck(!opt.strict || converged, comm, PETSC_ERR_NOT_CONVERGED, "Option -strict: %s (see the report)", opt.do_scan ? "an eigen-solve of the scan did not converge" : "a critical value was not found (or a mode's search failed)");
  PetscFunctionReturn(PETSC_SUCCESS);
}
