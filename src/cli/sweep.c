/* nemamorph sweep: a phase diagram, a grid of scenes over one or two parameters,
   solved with multi-start and continuation over the MPI ranks, journaled, written
   to one HDF5 file; or, with -sweep_solve analytic, the closed forms of every point
   only (docs/sweep.md). */
#include <string.h>

#include "commands.h"
#include "nemamorph/private/optionstable.h"
#include "nemamorph/sweep.h"

typedef struct {
  NMSweepRunOptions run;
  NMSummaryFormat   format;
} NMSweepCliOptions;

static PetscErrorCode sweep_run_options(MPI_Comm comm, const NMSweepSpec *spec, NMSweepCliOptions *opt)
{
  const char *text;
  PetscBool   set_output, set_journal, set_resume, set_overwrite;

  PetscFunctionBeginUser;
  PetscCall(PetscMemzero(opt, sizeof(*opt)));
  PetscCall(PetscStrncpy(opt->run.output, "sweep.h5", sizeof(opt->run.output)));
  opt->format = NM_SUMMARY_HUMAN;
  PetscOptionsBegin(comm, NULL, "nemamorph sweep: output, journal and progress", "");
  PetscCall(NMOptionHelp("-sweep_output", &text));
  PetscCall(PetscOptionsString("-sweep_output", text, "", opt->run.output, opt->run.output, sizeof(opt->run.output), &set_output));
  PetscCall(NMOptionHelp("-sweep_journal", &text));
  PetscCall(PetscOptionsString("-sweep_journal", text, "", opt->run.journal, opt->run.journal, sizeof(opt->run.journal), &set_journal));
  PetscCall(NMOptionHelp("-sweep_resume", &text));
  PetscCall(PetscOptionsBool("-sweep_resume", text, "", opt->run.resume, &opt->run.resume, &set_resume));
  PetscCall(NMOptionHelp("-sweep_overwrite", &text));
  PetscCall(PetscOptionsBool("-sweep_overwrite", text, "", opt->run.overwrite, &opt->run.overwrite, &set_overwrite));
  PetscCall(NMOptionHelp("-sweep_quiet", &text));
  PetscCall(PetscOptionsBool("-sweep_quiet", text, "", opt->run.quiet, &opt->run.quiet, NULL));
  PetscCall(NMOptionCommandHelp("-summary_format", NM_CMD_SWEEP, &text));
  PetscCall(PetscOptionsEnum("-summary_format", text, "", NMSummaryFormats, (PetscEnum)opt->format, (PetscEnum *)&opt->format, NULL));
  PetscOptionsEnd();
  if (spec->solve != NM_SWEEP_SOLVE_NUMERIC) {
    /* an analytic sweep takes milliseconds and writes no journal */
    PetscCheck(!set_journal, comm, PETSC_ERR_USER_INPUT, "Option -sweep_journal is only meaningful with -sweep_solve numeric (an analytic sweep keeps no journal)");
    PetscCheck(!set_resume, comm, PETSC_ERR_USER_INPUT, "Option -sweep_resume is only meaningful with -sweep_solve numeric (an analytic sweep keeps no journal)");
    PetscCheck(!set_overwrite, comm, PETSC_ERR_USER_INPUT, "Option -sweep_overwrite is only meaningful with -sweep_solve numeric (an analytic sweep keeps no journal)");
  }
  PetscCheck(opt->run.output[0], comm, PETSC_ERR_USER_INPUT, "Option -sweep_output needs a file name");
  PetscCheck(!set_journal || opt->run.journal[0], comm, PETSC_ERR_USER_INPUT, "Option -sweep_journal needs a file name");
  PetscCheck(!(opt->run.resume && opt->run.overwrite), comm, PETSC_ERR_USER_INPUT, "Option -sweep_overwrite contradicts -sweep_resume: give one of them");
  if (!set_journal) PetscCall(PetscSNPrintf(opt->run.journal, sizeof(opt->run.journal), "%s.journal", opt->run.output));
  PetscCheck(strcmp(opt->run.journal, opt->run.output), comm, PETSC_ERR_USER_INPUT, "Option -sweep_journal must differ from -sweep_output (both are %s)", opt->run.output);
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* The distinct answer labels and how many points have each, in order of first appearance. */
typedef struct {
  char     label[64];
  PetscInt count;
} LabelCount;

static PetscErrorCode count_labels(const NMSweepRecord *rec, PetscInt np, LabelCount **labels, PetscInt *nlabels)
{
  PetscFunctionBeginUser;
  *nlabels = 0;
  PetscCall(PetscMalloc1(np + 1, labels));
  for (PetscInt k = 0; k < np; k++) {
    PetscInt j;
    for (j = 0; j < *nlabels; j++)
      if (!strcmp((*labels)[j].label, rec[k].best.state)) break;
    if (j == *nlabels) {
      PetscCall(PetscStrncpy((*labels)[j].label, rec[k].best.state, sizeof((*labels)[j].label)));
      (*labels)[j].count = 0;
      (*nlabels)++;
    }
    (*labels)[j].count++;
  }
  PetscFunctionReturn(PETSC_SUCCESS);
}

static PetscErrorCode summary(MPI_Comm comm, const NMSweepCliOptions *opt, const NMSweepSpec *spec, const NMSweepGrid *grid, const NMParams *params, const NMSweepRecord *rec, const NMSweepSummary *sum)
{
  PetscMPIInt rank;
  LabelCount *labels;
  PetscInt    nlabels;
  PetscReal   lo = PETSC_MAX_REAL, hi = -PETSC_MAX_REAL;

  PetscFunctionBeginUser;
  PetscCallMPI(MPI_Comm_rank(comm, &rank));
  if (rank) PetscFunctionReturn(PETSC_SUCCESS);
  PetscCall(count_labels(rec, grid->npoints, &labels, &nlabels));
  for (PetscInt k = 0; k < grid->npoints; k++)
    if (!PetscIsInfOrNanReal(rec[k].best.apex_height)) lo = PetscMin(lo, rec[k].best.apex_height), hi = PetscMax(hi, rec[k].best.apex_height);
  if (opt->format == NM_SUMMARY_JSON) {
    NMJson    js;
    NMProblem prob; /* the discretization's keys: a problem of the first point, as every rank solves it */
    PetscCall(NMProblemCreate(PETSC_COMM_SELF, &grid->params[0], &prob));
    NMSummaryJsonBegin(&js, "nemamorph-sweep-summary-1", "sweep");
    nm_json_string(&js, "space", NMSweepSpaces[spec->space]);
    nm_json_string(&js, "description", grid->description);
    nm_json_int(&js, "points", (long)sum->npoints);
    nm_json_int(&js, "rows", (long)sum->nrows);
    nm_json_int(&js, "ranks", (long)sum->nranks);
    nm_json_int(&js, "solved_points", (long)sum->solved_points);
    nm_json_int(&js, "resumed_points", (long)sum->resumed_points);
    nm_json_int(&js, "converged", (long)sum->converged);
    nm_json_int(&js, "stable", (long)sum->stable);
    if (spec->nmodes > 0) { /* -stability_modes */
      nm_json_string(&js, "core_model", NMCoreModels[spec->core]);
      nm_json_open(&js, "stability_modes", '[');
      for (PetscInt k = 0; k < spec->nmodes; k++) nm_json_int(&js, NULL, (long)spec->modes[k]);
      nm_json_close(&js, ']');
      nm_json_int(&js, "modes_unstable", (long)sum->modes_unstable);
    }
    nm_json_int(&js, "failed", (long)sum->failed);
    nm_json_int(&js, "errors", (long)sum->errors);
    nm_json_real(&js, "wall_time", sum->wall_time);
    nm_json_real(&js, "points_per_second", sum->wall_time > 0 ? sum->solved_points / sum->wall_time : NAN);
    nm_json_string(&js, "output", opt->run.output);
    nm_json_string(&js, "journal", opt->run.journal);
    nm_json_string(&js, "starts", NMSweepStartModes[spec->starts]);
    PetscCall(NMDiscretizationJson(prob, &js));
    PetscCall(NMProblemDestroy(&prob));
    nm_json_real(&js, "apex_height_min", lo <= hi ? lo : NAN);
    nm_json_real(&js, "apex_height_max", lo <= hi ? hi : NAN);
    nm_json_open(&js, "states", '{');
    for (PetscInt j = 0; j < nlabels; j++) nm_json_int(&js, labels[j].label, (long)labels[j].count);
    nm_json_close(&js, '}');
    PetscCall(NMParamsJson(params, &js));
    nm_json_end(&js);
  } else {
    PetscCall(PetscPrintf(PETSC_COMM_SELF, "nemamorph sweep: %s\n", grid->description));
    PetscCall(PetscPrintf(PETSC_COMM_SELF, "  %" PetscInt_FMT " points in %" PetscInt_FMT " rows on %d ranks, n %" PetscInt_FMT ", starts %s: %" PetscInt_FMT " solved, %" PetscInt_FMT " resumed from the journal, in %.2f s\n", sum->npoints,
                          sum->nrows, (int)sum->nranks, params->n, NMSweepStartModes[spec->starts], sum->solved_points, sum->resumed_points, (double)sum->wall_time));
    PetscCall(PetscPrintf(PETSC_COMM_SELF, "  answers: %" PetscInt_FMT " stable minima, %" PetscInt_FMT " saddles, %" PetscInt_FMT " not converged; apex height in [%g, %g]\n", sum->stable, sum->converged - sum->stable, sum->failed,
                          lo <= hi ? (double)lo : NAN, lo <= hi ? (double)hi : NAN));
    if (spec->nmodes > 0)
      PetscCall(PetscPrintf(PETSC_COMM_SELF, "  angular modes (core model %s): %" PetscInt_FMT " answers are axisymmetric minima unstable at a requested m (counted as saddles above)\n", NMCoreModels[spec->core], sum->modes_unstable));
    if (sum->errors) PetscCall(PetscPrintf(PETSC_COMM_SELF, "  warning: at %" PetscInt_FMT " points every solve raised a PETSc error (state \"error\"; the message is in /sweep/start)\n", sum->errors));
    for (PetscInt j = 0; j < nlabels; j++) PetscCall(PetscPrintf(PETSC_COMM_SELF, "    %6" PetscInt_FMT "  %s\n", labels[j].count, labels[j].label));
    PetscCall(PetscPrintf(PETSC_COMM_SELF, "  output %s, journal %s\n", opt->run.output, opt->run.journal));
  }
  PetscCall(PetscFree(labels));
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* The closed forms of every point into the file, on rank 0 (no solver, no journal). */
static PetscErrorCode analytic_sweep(MPI_Comm comm, const NMSweepCliOptions *opt, const NMSweepSpec *spec, const NMSweepGrid *grid, const NMParams *params)
{
  PetscMPIInt rank, size;
  PetscReal   t0, t1, *cone;
  PetscInt    ncone = 0, nfinite = 0;
  PetscReal   lo = PETSC_MAX_REAL, hi = -PETSC_MAX_REAL;

  PetscFunctionBeginUser;
  PetscCallMPI(MPI_Comm_rank(comm, &rank));
  PetscCallMPI(MPI_Comm_size(comm, &size));
  PetscCall(PetscTime(&t0));
  {
    /* rank 0 writes; its failure is every rank's error (no rank waits forever) */
    int  err                           = 0;
    char msg[PETSC_MAX_PATH_LEN + 512] = "";
    if (rank == 0) {
      PetscCall(PetscPushErrorHandler(PetscReturnErrorHandler, NULL));
      err = (int)NMSweepWriteHDF5(spec, grid, params, NULL, opt->run.output);
      PetscCall(PetscPopErrorHandler());
      if (err) { /* its one line, which names the option and the reason */
        char *specific = NULL;
        PetscCall(PetscErrorMessage(err, NULL, &specific));
        PetscCall(PetscStrncpy(msg, specific ? specific : "", sizeof(msg)));
      }
    }
    PetscCallMPI(MPI_Bcast(&err, 1, MPI_INT, 0, comm));
    PetscCallMPI(MPI_Bcast(msg, (PetscMPIInt)sizeof(msg), MPI_CHAR, 0, comm));
    PetscCheck(!err || !msg[0], comm, PETSC_ERR_FILE_WRITE, "%s", msg);
    PetscCheck(!err, comm, PETSC_ERR_FILE_WRITE, "Option -sweep_output: cannot write %s", opt->run.output);
  }
  PetscCall(PetscTime(&t1));
  if (rank) PetscFunctionReturn(PETSC_SUCCESS);
  PetscCall(PetscMalloc1(NM_SWEEP_NANALYTIC, &cone));
  for (PetscInt k = 0; k < grid->npoints; k++) {
    PetscCall(NMSweepAnalyticValues(&grid->params[k], (PetscBool)(spec->solve == NM_SWEEP_SOLVE_ANALYTIC_DELTA0), cone));
    if (cone[NM_SWEEP_A_CONE_SLOPE2] > 0) ncone++;
    if (!PetscIsInfOrNanReal(cone[NM_SWEEP_A_CONE_HEIGHT])) nfinite++, lo = PetscMin(lo, cone[NM_SWEEP_A_CONE_HEIGHT]), hi = PetscMax(hi, cone[NM_SWEEP_A_CONE_HEIGHT]);
  }
  PetscCall(PetscFree(cone));
  if (opt->format == NM_SUMMARY_JSON) {
    NMJson js;
    NMSummaryJsonBegin(&js, "nemamorph-sweep-analytic-summary-1", "sweep");
    nm_json_string(&js, "solve", NMSweepSolveModes[spec->solve]);
    nm_json_string(&js, "space", NMSweepSpaces[spec->space]);
    nm_json_string(&js, "description", grid->description);
    nm_json_int(&js, "points", (long)grid->npoints);
    nm_json_int(&js, "rows", (long)grid->nrows);
    nm_json_int(&js, "ranks", (long)size);
    nm_json_int(&js, "cone_points", (long)ncone);
    nm_json_real(&js, "cone_height_min", lo <= hi ? lo : NAN);
    nm_json_real(&js, "cone_height_max", lo <= hi ? hi : NAN);
    nm_json_real(&js, "wall_time", t1 - t0);
    nm_json_string(&js, "output", opt->run.output);
    PetscCall(NMParamsJson(params, &js));
    nm_json_end(&js);
  } else {
    PetscCall(PetscPrintf(PETSC_COMM_SELF, "nemamorph sweep (%s, closed forms only): %s\n", NMSweepSolveModes[spec->solve], grid->description));
    PetscCall(PetscPrintf(PETSC_COMM_SELF, "  %" PetscInt_FMT " points in %.3f s: SI eq:m2SI > 0 (a cone) at %" PetscInt_FMT "; cone height in [%g, %g] over the %" PetscInt_FMT " finite values\n", grid->npoints, (double)(t1 - t0), ncone,
                          lo <= hi ? (double)lo : NAN, lo <= hi ? (double)hi : NAN, nfinite));
    PetscCall(PetscPrintf(PETSC_COMM_SELF, "  output %s\n", opt->run.output));
  }
  PetscFunctionReturn(PETSC_SUCCESS);
}

/*
  NMCommandSweep - read the scene and the sweep, solve every point over the ranks,
  write the HDF5 file and print the summary. With -help it lists the options.
*/
/* Read every solver option (with -help: list them) on a problem of the scene, so
   that a bad one fails before any point. */
static PetscErrorCode solve_options_view(MPI_Comm comm, const NMParams *params, const NMSweepSpec *spec)
{
  NMProblem prob;
  NMSolver  solver;

  PetscFunctionBeginUser;
  PetscCall(NMProblemCreate(comm, params, &prob));
  PetscCall(NMSolverCreate(comm, &solver));
  PetscCall(NMSolverSetFromOptions(solver));
  PetscCall(NMSolverSetUp(solver, prob));
  if (spec->nmodes > 0) PetscCall(NMModesCheckProblem(prob, spec->nmodes, spec->modes)); /* -fe_order 1, -grid log */
  PetscCall(NMSolverDestroy(&solver));
  PetscCall(NMProblemDestroy(&prob));
  PetscFunctionReturn(PETSC_SUCCESS);
}

PetscErrorCode NMCommandSweep(MPI_Comm comm)
{
  NMParams          params;
  NMSweepSpec       spec;
  NMSweepCliOptions opt;
  NMSweepGrid       grid;
  NMSweepRecord    *records;
  NMSweepSummary    sum;
  PetscBool         help;

  PetscFunctionBeginUser;
  PetscCall(NMParamsSetDefaults(&params));
  PetscCall(NMParamsSetFromOptions(comm, &params));
  {
    PetscBool richardson = PETSC_FALSE;
    PetscCall(PetscOptionsGetBool(NULL, NULL, "-solve_richardson", &richardson, NULL));
    PetscCheck(!richardson, comm, PETSC_ERR_USER_INPUT, "Option -solve_richardson is not supported by sweep (it extrapolates one solve or one threshold search): use nemamorph solve or threshold");
  }
  PetscCall(NMSweepSpecSetFromOptions(comm, &params, &spec));
  PetscCall(sweep_run_options(comm, &spec, &opt));
  if (spec.flat_stability) PetscCall(NMSpectrumCheckEPSOptions(comm, "threshold_")); /* NMFlatShapeEigenvalue's -threshold_eps_* */
  PetscCall(PetscOptionsHasHelp(NULL, &help));
  if (help) {
    PetscCall(solve_options_view(comm, &params, &spec));
    PetscFunctionReturn(PETSC_SUCCESS);
  }
  PetscCall(NMOutputCheckWritable(comm, "-sweep_output", opt.run.output));
  if (spec.solve == NM_SWEEP_SOLVE_NUMERIC) {
    /* the journal is an output too; it must name another file than the sweep file */
    const char *options[2] = {"-sweep_output", "-sweep_journal"};
    const char *paths[2]   = {opt.run.output, opt.run.journal};
    PetscCall(NMOutputCheckTarget(comm, "-sweep_journal", opt.run.journal, NM_OUTPUT_TEXT));
    PetscCall(NMOutputCheckDistinct(comm, 2, options, paths));
  }
  PetscCall(NMSweepGridCreate(comm, &spec, &params, &grid));
  if (spec.solve != NM_SWEEP_SOLVE_NUMERIC) {
    PetscCall(analytic_sweep(comm, &opt, &spec, &grid, &params));
    PetscCall(NMSweepGridDestroy(&grid));
    PetscFunctionReturn(PETSC_SUCCESS);
  }
  {
    /* the solve options are read now, once, so that a bad one fails before any point */
    PetscCall(solve_options_view(comm, &grid.params[0], &spec));
  }
  PetscCall(NMSweepRun(comm, &spec, &grid, &params, &opt.run, &records, &sum));
  PetscCall(summary(comm, &opt, &spec, &grid, &params, records, &sum));
  PetscCall(NMSweepRecordsDestroy(grid.npoints, &records));
  PetscCall(NMSweepGridDestroy(&grid));
  PetscFunctionReturn(PETSC_SUCCESS);
}
