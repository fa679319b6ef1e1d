/* nemamorph stability: the Hessian spectrum of the flat state (or of a state solved
   in the same run, or of a stored state), its blocks and the verdict. */
#include "commands.h"
#include "nemamorph/private/optionstable.h"
#include "nemamorph/private/sysimpl.h"

typedef enum { NM_STABILITY_FLAT, NM_STABILITY_SOLVED, NM_STABILITY_FILE } NMStabilityState;
static const char *const NMStabilityStates[] = {"flat", "solved", "file", "NMStabilityState", "NM_STABILITY_", NULL};

/* -stability_state against -initial_state: file is the default with a stored state and
   needs one; flat takes none. */
static PetscErrorCode check_state_choice(MPI_Comm comm, PetscBool state_set, PetscBool from_file, const char *initial_state, NMStabilityState *which)
{
  PetscFunctionBeginUser;
  if (from_file && !state_set) *which = NM_STABILITY_FILE;
  PetscCheck(!from_file || initial_state[0], comm, PETSC_ERR_USER_INPUT, "Option -initial_state needs a file name (FILE.h5 or FILE.h5:/minima/0)");
  PetscCheck(*which != NM_STABILITY_FILE || from_file, comm, PETSC_ERR_USER_INPUT, "Option -stability_state file needs -initial_state FILE.h5[:PATH]");
  PetscCheck(*which != NM_STABILITY_FLAT || !from_file, comm, PETSC_ERR_USER_INPUT, "Option -initial_state is not used by -stability_state flat (give -stability_state file for the stored state, or solved to solve from it)");
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* The stored state st in X, with its label in state. */
static PetscErrorCode stored_state(NMProblem prob, const NMStoredState *st, Vec X, char *state, size_t len)
{
  NMProfile prof;

  PetscFunctionBeginUser;
  PetscCall(NMStoredStateFill(prob, st, X));
  PetscCall(NMProfileCompute(prob, X, &prof));
  PetscCall(NMLabelState(&prof, state, len));
  PetscCall(NMProfileDestroy(&prof));
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* The angular modes (-stability_modes): one JSON entry per m and block. */
static void modes_json(const NMModeSpectrum *ms, NMJson *js)
{
  nm_json_string(js, "core_model", NMCoreModels[ms->core]);
  nm_json_string(js, "modes_state", ms->solved ? "solved" : "flat");
  nm_json_string(js, "modes_verdict", NMVerdicts[ms->verdict]);
  nm_json_bool(js, "modes_converged", ms->converged);
  nm_json_real(js, "modes_time", ms->time);
  nm_json_open(js, "modes", '[');
  for (PetscInt b = 0; b < ms->nblocks; b++) {
    const NMModeBlock *blk = &ms->blocks[b];
    nm_json_open(js, NULL, '{');
    nm_json_int(js, "m", (long)blk->m);
    nm_json_string(js, "block", NMBlocks[blk->block]);
    nm_json_open(js, "eigenvalues", '[');
    for (PetscInt k = 0; k < blk->nconv; k++) nm_json_real(js, NULL, blk->eigenvalues[k]);
    nm_json_close(js, ']');
    nm_json_int(js, "multiplicity", (long)blk->multiplicity);
    nm_json_bool(js, "cos_sin_coupled", blk->cos_sin_coupled);
    nm_json_real(js, "shape_director_coupling", blk->coupling);
    nm_json_int(js, "zero_modes", (long)blk->zero_modes);
    nm_json_int(js, "missed_below", (long)blk->below_count);
    nm_json_bool(js, "converged", blk->converged);
    nm_json_string(js, "verdict", NMVerdicts[blk->verdict]);
    nm_json_close(js, '}');
  }
  nm_json_close(js, ']');
}

static PetscErrorCode modes_view(MPI_Comm comm, const NMModeSpectrum *ms)
{
  PetscFunctionBeginUser;
  PetscCall(PetscPrintf(comm, "  angular modes of the %s state (core model %s): verdict %s over every requested m%s\n", ms->solved ? "solved" : "flat", NMCoreModels[ms->core], NMVerdicts[ms->verdict], ms->converged ? "" : " (NOT CONVERGED)"));
  PetscCall(PetscPrintf(comm, "    %4s  %-8s  %-8s  %4s  %4s  %s\n", "m", "block", "verdict", "mult", "zero", "lowest eigenvalues"));
  for (PetscInt b = 0; b < ms->nblocks; b++) {
    const NMModeBlock *blk = &ms->blocks[b];
    PetscCall(PetscPrintf(comm, "    %4" PetscInt_FMT "  %-8s  %-8s  %4" PetscInt_FMT "  %4" PetscInt_FMT " ", blk->m, NMBlocks[blk->block], NMVerdicts[blk->verdict], blk->multiplicity, blk->zero_modes));
    for (PetscInt k = 0; k < blk->nconv; k++) PetscCall(PetscPrintf(comm, " %.9g", (double)blk->eigenvalues[k]));
    if (ms->solved) PetscCall(PetscPrintf(comm, "  (shape-director coupling %.2e)", (double)blk->coupling));
    PetscCall(PetscPrintf(comm, "%s\n", blk->converged ? "" : "  NOT CONVERGED"));
  }
  PetscFunctionReturn(PETSC_SUCCESS);
}

static PetscErrorCode stability_json(NMProblem prob, const NMSpectrum *spec, NMStabilityState which, const char *state, PetscBool state_converged, const NMModeSpectrum *ms)
{
  PetscMPIInt     rank;
  NMJson          js;
  const NMParams *params;
  MPI_Comm        comm;

  PetscFunctionBeginUser;
  PetscCall(NMProblemGetParams(prob, &params));
  PetscCall(NMProblemGetComm(prob, &comm));
  PetscCallMPI(MPI_Comm_rank(comm, &rank));
  if (rank) PetscFunctionReturn(PETSC_SUCCESS);
  NMSummaryJsonBegin(&js, "nemamorph-stability-summary-1", "stability");
  nm_json_string(&js, "stability_state", NMStabilityStates[which]);
  nm_json_string(&js, "state", state);
  nm_json_bool(&js, "converged", spec->converged && state_converged);
  nm_json_bool(&js, "state_converged", state_converged);
  PetscCall(NMDiscretizationJson(prob, &js));
  nm_json_real(&js, "core_radius", params->core_radius);
  PetscCall(NMSpectrumJson(spec, &js));
  if (ms) modes_json(ms, &js);
  PetscCall(NMParamsJson(params, &js));
  nm_json_end(&js);
  PetscFunctionReturn(PETSC_SUCCESS);
}

/*
  NMCommandStability - the spectrum of the flat state with uniform phase -phase, or
  (-stability_state solved) of the answer of a multi-start solve, or (-stability_state
  file, the default with -initial_state) of a stored state.
*/
PetscErrorCode NMCommandStability(MPI_Comm comm)
{
  const char        *text;
  NMParams           params;
  NMStabilityOptions sopt;
  NMSummaryFormat    format = NM_SUMMARY_HUMAN;
  NMStabilityState   which  = NM_STABILITY_FLAT;
  NMProblem          prob;
  NMSolver           solver = NULL;
  NMSpectrum         spec;
  NMSolveResult      res;
  Vec                X;
  char               state[64] = "flat", output[PETSC_MAX_PATH_LEN] = "", initial_state[PETSC_MAX_PATH_LEN] = "";
  NMStoredState      st = {.count = 0};
  PetscBool          state_set, from_file;
  NMModeSpectrum     ms;
  NMCoreModel        core;
  PetscInt           nmodes, *modes = NULL;
  PetscBool          modes_set = PETSC_FALSE, modes_converged = PETSC_TRUE;
  PetscBool          help, solved = PETSC_FALSE, write_output, strict = PETSC_FALSE, state_converged = PETSC_TRUE, spectrum_converged;
  DM                 da;

  PetscFunctionBeginUser;
  PetscCall(NMInitializePackage()); /* the log stages */
  PetscCall(PetscLogStagePush(NM_STAGE_SETUP));
  PetscCall(NMParamsSetDefaults(&params));
  PetscCall(NMParamsSetFromOptionsFor(comm, PETSC_TRUE, &params));
  PetscCall(NMStabilityOptionsFromOptions(comm, &sopt));
  PetscCall(NMModesFromOptions(comm, &modes_set, &nmodes, &modes, &core));
  PetscOptionsBegin(comm, NULL, "nemamorph stability: state and output", "");
  PetscCall(NMOptionHelp("-stability_state", &text));
  PetscCall(PetscOptionsEnum("-stability_state", text, "", NMStabilityStates, (PetscEnum)which, (PetscEnum *)&which, &state_set));
  PetscCall(NMOptionCommandHelp("-initial_state", NM_CMD_STABILITY, &text));
  PetscCall(PetscOptionsString("-initial_state", text, "", initial_state, initial_state, sizeof(initial_state), &from_file));
  PetscCall(NMOptionCommandHelp("-summary_format", NM_CMD_STABILITY, &text));
  PetscCall(PetscOptionsEnum("-summary_format", text, "", NMSummaryFormats, (PetscEnum)format, (PetscEnum *)&format, NULL));
  PetscCall(NMOptionCommandHelp("-output", NM_CMD_STABILITY, &text));
  PetscCall(PetscOptionsString("-output", text, "", output, output, sizeof(output), &write_output));
  PetscCall(NMOptionCommandHelp("-strict", NM_CMD_STABILITY, &text));
  PetscCall(PetscOptionsBool("-strict", text, "", strict, &strict, NULL));
  PetscOptionsEnd();
  PetscCheck(!write_output || output[0], comm, PETSC_ERR_USER_INPUT, "Option -output needs a file name");
  PetscCall(check_state_choice(comm, state_set, from_file, initial_state, &which));
  if (write_output) PetscCall(NMOutputCheckWritable(comm, "-output", output));
  PetscCall(NMProblemCreate(comm, &params, &prob));
  PetscCall(PetscOptionsHasHelp(NULL, &help));
  if (help || which == NM_STABILITY_SOLVED) { /* every solver option read before any work */
    PetscCall(NMSolverCreate(comm, &solver));
    PetscCall(NMSolverSetFromOptions(solver));
    PetscCall(NMSolverSetUp(solver, prob));
  }
  if (from_file && !help) PetscCall(NMInitialStateLoad(prob, initial_state, &st));
  if (solver && st.count) PetscCall(NMSolverSetInitialState(solver, &st)); /* solved: the solve starts from it */
  PetscCall(PetscLogStagePop());
  if (help) {
    PetscCall(PetscFree(modes));
    PetscCall(NMSolverDestroy(&solver));
    PetscCall(NMProblemDestroy(&prob));
    PetscFunctionReturn(PETSC_SUCCESS);
  }
  PetscCall(NMProblemGetDM(prob, &da));
  PetscCall(DMCreateGlobalVector(da, &X));
  if (which == NM_STABILITY_FLAT) PetscCall(NMFlatState(prob, params.phase, X));
  else if (which == NM_STABILITY_FILE) {
    PetscCall(stored_state(prob, &st, X, state, sizeof(state)));
    solved = PETSC_TRUE; /* the modes of this state, not of the flat one */
  } else {
    const NMMinimum *m;
    PetscCall(PetscLogStagePush(NM_STAGE_STARTS));
    PetscCall(NMSolverSolve(solver, prob, &res));
    PetscCall(PetscLogStagePop());
    /* the answer; when every converged state was a saddle, the lowest saddle */
    m = res.nminima ? &res.minima[0] : (res.nsaddles ? &res.saddles[0] : NMSolveResultAnswer(&res));
    PetscCheck(m, comm, PETSC_ERR_USER_INPUT, "Option -stability_state solved: the solve had no start");
    PetscCall(VecCopy(m->X, X));
    PetscCall(PetscStrncpy(state, m->state, sizeof(state)));
    state_converged = m->converged;
    solved          = PETSC_TRUE;
    /* the second variation is the stability of a stationary point only */
    PetscCheck(!modes_set || (m->converged && !m->gauge_limited), comm, PETSC_ERR_USER_INPUT, "Option -stability_modes with -stability_state solved needs a converged state inside the Monge gauge (the solve's answer '%s' is %s)", m->state,
               m->converged ? "gauge-limited" : "not converged");
  }
  PetscCall(PetscLogStagePush(NM_STAGE_STABILITY));
  PetscCall(NMSpectrumCompute(prob, X, &sopt, &spec));
  if (modes_set) PetscCall(NMModeSpectrumCompute(prob, solved ? X : NULL, &sopt, nmodes, modes, core, &ms));
  PetscCall(PetscLogStagePop());
  PetscCall(PetscLogStagePush(NM_STAGE_OUTPUT));
  if (format == NM_SUMMARY_JSON) PetscCall(stability_json(prob, &spec, which, state, state_converged, modes_set ? &ms : NULL));
  else {
    PetscCall(PetscPrintf(comm, "nemamorph stability: %s state (%s); kB %g  sigma %g  k1 %g  k2 %g  k3 %g  core_radius %g; grid %s, n %" PetscInt_FMT "\n", NMStabilityStates[which], state, (double)params.moduli.kB, (double)params.moduli.sigma,
                          (double)params.moduli.k1, (double)params.moduli.k2, (double)params.moduli.k3, (double)params.core_radius, NMGridTypes[params.grid], params.n));
    if (which == NM_STABILITY_FILE) PetscCall(PetscPrintf(comm, "  stored state %s of %s, as stored (interpolated when its nodes differ), with the scene's boundary conditions\n", st.name, initial_state));
    if (which == NM_STABILITY_FLAT) PetscCall(PetscPrintf(comm, "  flat state phi = 0, psi = %g (%s)\n", (double)params.phase, params.phase_mode == NM_PHASE_PRESCRIBED ? "prescribed: no director unknowns" : "director unknowns free"));
    if (!state_converged) PetscCall(PetscPrintf(comm, "  NOT CONVERGED: no start of the solve converged; this is the spectrum of the lowest failed start, not of a stationary state\n"));
    PetscCall(NMSpectrumView(comm, &spec));
    if (modes_set) PetscCall(modes_view(comm, &ms));
  }
  if (write_output) PetscCall(NMSpectrumWriteHDF5(prob, X, &spec, modes_set ? &ms : NULL, output));
  if (modes_set) {
    modes_converged = ms.converged;
    PetscCall(NMModeSpectrumDestroy(&ms));
  }
  PetscCall(PetscFree(modes));
  PetscCall(PetscLogStagePop());
  spectrum_converged = spec.converged;
  PetscCall(NMSpectrumDestroy(&spec));
  if (which == NM_STABILITY_SOLVED) PetscCall(NMSolveResultDestroy(&res));
  PetscCall(NMStoredStateDestroy(&st));
  PetscCall(VecDestroy(&X));
  PetscCall(NMSolverDestroy(&solver));
  PetscCall(NMProblemDestroy(&prob));
  PetscCheck(!strict || state_converged, comm, PETSC_ERR_NOT_CONVERGED, "Option -strict: the solved state is not converged, so its spectrum is not that of a stationary state (see the report)");
  PetscCheck(!strict || spectrum_converged, comm, PETSC_ERR_NOT_CONVERGED, "Option -strict: the eigen-solve did not converge (see the report)");
  PetscCheck(!strict || modes_converged, comm, PETSC_ERR_NOT_CONVERGED, "Option -strict: the eigen-solve of an angular mode did not converge (see the report)");
  PetscFunctionReturn(PETSC_SUCCESS);
}
