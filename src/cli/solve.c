/* nemamorph solve: one scene, minimized from every start; summary and HDF5 output. */
#include "commands.h"
#include "nemamorph/private/optionstable.h"
#include "nemamorph/private/sysimpl.h"

typedef struct {
  NMSummaryFormat format;
  char            output[PETSC_MAX_PATH_LEN];
  PetscBool       write_output;
  char            output_xdmf[PETSC_MAX_PATH_LEN];
  PetscBool       write_xdmf;
  PetscBool       strict, quiet;
  PetscBool       richardson, observed_order;
  char            initial_state[PETSC_MAX_PATH_LEN];
  PetscBool       from_file;
} NMSolveOptions;

static PetscErrorCode solve_options(MPI_Comm comm, NMSolveOptions *opt)
{
  const char *text;

  PetscFunctionBeginUser;
  PetscCall(PetscMemzero(opt, sizeof(*opt)));
  opt->format = NM_SUMMARY_HUMAN;
  PetscOptionsBegin(comm, NULL, "nemamorph solve output", "");
  PetscCall(NMOptionCommandHelp("-summary_format", NM_CMD_SOLVE, &text));
  PetscCall(PetscOptionsEnum("-summary_format", text, "", NMSummaryFormats, (PetscEnum)opt->format, (PetscEnum *)&opt->format, NULL));
  PetscCall(NMOptionCommandHelp("-output", NM_CMD_SOLVE, &text));
  PetscCall(PetscOptionsString("-output", text, "", opt->output, opt->output, sizeof(opt->output), &opt->write_output));
  PetscCall(NMOptionCommandHelp("-strict", NM_CMD_SOLVE, &text));
  PetscCall(PetscOptionsBool("-strict", text, "", opt->strict, &opt->strict, NULL));
  PetscCall(NMOptionCommandHelp("-solve_richardson", NM_CMD_SOLVE, &text));
  PetscCall(PetscOptionsBool("-solve_richardson", text, "", opt->richardson, &opt->richardson, NULL));
  PetscCall(NMOptionCommandHelp("-solve_richardson_observed_order", NM_CMD_SOLVE, &text));
  PetscCall(PetscOptionsBool("-solve_richardson_observed_order", text, "", opt->observed_order, &opt->observed_order, NULL));
  PetscCall(NMOptionCommandHelp("-initial_state", NM_CMD_SOLVE, &text));
  PetscCall(PetscOptionsString("-initial_state", text, "", opt->initial_state, opt->initial_state, sizeof(opt->initial_state), &opt->from_file));
  PetscCall(NMOptionHelp("-quiet", &text));
  PetscCall(PetscOptionsBool("-quiet", text, "", opt->quiet, &opt->quiet, NULL));
  PetscCall(NMOptionHelp("-output_xdmf", &text));
  PetscCall(PetscOptionsString("-output_xdmf", text, "", opt->output_xdmf, opt->output_xdmf, sizeof(opt->output_xdmf), &opt->write_xdmf));
  PetscOptionsEnd();
  PetscCheck(!opt->write_output || opt->output[0], comm, PETSC_ERR_USER_INPUT, "Option -output needs a file name");
  PetscCheck(!opt->from_file || opt->initial_state[0], comm, PETSC_ERR_USER_INPUT, "Option -initial_state needs a file name (FILE.h5 or FILE.h5:/minima/0)");
  PetscCheck(!opt->write_xdmf || opt->output_xdmf[0], comm, PETSC_ERR_USER_INPUT, "Option -output_xdmf needs a file name");
  PetscCheck(!opt->observed_order || opt->richardson, comm, PETSC_ERR_USER_INPUT, "Option -solve_richardson_observed_order needs -solve_richardson");
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* -stability_modes (and -core_model): the angular modes of every distinct minimum. */
static PetscErrorCode solve_modes(MPI_Comm comm, NMProblem prob, NMSolver solver)
{
  PetscBool   set;
  PetscInt    nmodes, *modes = NULL;
  NMCoreModel core;

  PetscFunctionBeginUser;
  PetscCall(NMModesFromOptions(comm, &set, &nmodes, &modes, &core));
  if (set) {
    PetscCall(NMModesCheckProblem(prob, nmodes, modes));
    PetscCall(NMSolverSetModes(solver, nmodes, modes, core));
  }
  PetscCall(PetscFree(modes));
  PetscFunctionReturn(PETSC_SUCCESS);
}

/*
  NMCommandSolve - read the scene, minimize from every start, print the summary and
  optionally write HDF5. With -help it lists the options and solves nothing.
*/
PetscErrorCode NMCommandSolve(MPI_Comm comm)
{
  NMParams       params;
  NMSolveOptions opt;
  NMProblem      prob;
  NMSolver       solver;
  NMSolveResult  res;
  PetscBool      help;
  char           surface[PETSC_MAX_PATH_LEN];

  PetscFunctionBeginUser;
  PetscCall(NMInitializePackage()); /* the log stages */
  PetscCall(PetscLogStagePush(NM_STAGE_SETUP));
  PetscCall(NMParamsSetDefaults(&params));
  PetscCall(NMParamsSetFromOptions(comm, &params));
  PetscCall(solve_options(comm, &opt));
  if (opt.richardson) PetscCall(NMRichardsonCheckParams(comm, &params, opt.observed_order ? 3 : 2));
  if (opt.write_output) PetscCall(NMOutputCheckWritable(comm, "-output", opt.output));
  if (opt.write_xdmf) {
    /* the XDMF file and its surface file (an HDF5 file), each an output of its own */
    const char *options[3] = {"-output", "-output_xdmf", "-output_xdmf (its surface file)"};
    const char *paths[3]   = {opt.write_output ? opt.output : NULL, opt.output_xdmf, surface};
    PetscCall(NMSolveXDMFSurfacePath(opt.output_xdmf, surface, sizeof(surface)));
    PetscCall(NMOutputCheckTarget(comm, "-output_xdmf", opt.output_xdmf, NM_OUTPUT_TEXT));
    PetscCall(NMOutputCheckWritable(comm, "-output_xdmf (its surface file)", surface));
    PetscCall(NMOutputCheckDistinct(comm, 3, options, paths));
  }
  PetscCall(NMProblemCreate(comm, &params, &prob));
  PetscCall(PetscOptionsHasHelp(NULL, &help));
  /* read every solver option now (with -help: list them), so that a bad one, such as a
     -polish_tao_type that is only used when a start stalls, stops the run before any work */
  PetscCall(NMSolverCreate(comm, &solver));
  PetscCall(NMSolverSetFromOptions(solver));
  PetscCall(NMSolverSetUp(solver, prob));
  PetscCall(NMSolverSetProgress(solver, (PetscBool)!opt.quiet));
  PetscCall(solve_modes(comm, prob, solver));
  if (opt.from_file && !help) { /* the stored state: the only start, or the first with -starts */
    NMStoredState st;
    PetscCall(NMInitialStateLoad(prob, opt.initial_state, &st));
    PetscCall(NMSolverSetInitialState(solver, &st));
    PetscCall(NMStoredStateDestroy(&st));
  }
  PetscCall(PetscLogStagePop());
  if (!help) {
    PetscCall(PetscLogStagePush(NM_STAGE_STARTS)); /* the saddle check inside is the Stability stage */
    PetscCall(NMSolverSolve(solver, prob, &res));
    if (opt.richardson) PetscCall(NMSolverSolveRichardson(solver, prob, opt.observed_order ? 3 : 2, &res));
    PetscCall(PetscLogStagePop());
    PetscCall(PetscLogStagePush(NM_STAGE_OUTPUT));
    PetscCall(NMSolveSummaryView(prob, &res, opt.format));
    if (opt.write_output) PetscCall(NMSolveWriteHDF5(prob, &res, opt.output));
    if (opt.write_xdmf) PetscCall(NMSolveWriteXDMF(prob, &res, opt.output_xdmf, NULL));
    PetscCall(PetscLogStagePop());
    {
      const NMMinimum *best      = NMSolveResultAnswer(&res);
      const PetscBool  converged = (PetscBool)(best && best->converged && res.nminima > 0);
      PetscCall(NMSolveResultDestroy(&res));
      PetscCheck(!opt.strict || converged, comm, PETSC_ERR_NOT_CONVERGED, "Option -strict: the answer is not a converged minimum (see the summary)");
    }
  }
  PetscCall(NMSolverDestroy(&solver));
  PetscCall(NMProblemDestroy(&prob));
  PetscFunctionReturn(PETSC_SUCCESS);
}
