/* Multi-start minimization: one TAO solve per documented start, then the distinct
   converged minima sorted by energy; a solve from a given state. */
#include "nemamorph/private/solveimpl.h"
#include "nemamorph/private/sysimpl.h"

/* With the reflection symmetry, report the branch with zeta(0) >= 0. */
static PetscErrorCode choose_branch(NMProblem prob, Vec X, NMProfile *prof)
{
  PetscInt        xs, xm;
  NMNode         *x;
  const NMParams *params;
  DM              da;

  PetscFunctionBeginUser;
  PetscCall(NMProblemGetParams(prob, &params));
  PetscCall(NMProblemGetDM(prob, &da));
  if (!NMParamsReflectionSymmetric(params) || prof->apex_height >= 0.0) PetscFunctionReturn(PETSC_SUCCESS);
  PetscCall(DMDAGetCorners(da, &xs, NULL, NULL, &xm, NULL, NULL));
  PetscCall(DMDAVecGetArray(da, X, &x));
  for (PetscInt i = xs; i < xs + xm; i++) x[i].phi = -x[i].phi;
  PetscCall(DMDAVecRestoreArray(da, X, &x));
  PetscCall(NMProfileDestroy(prof));
  PetscCall(NMProfileCompute(prob, X, prof));
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* Minimize from m->X (TAO, then the Newton polish when it stops unconverged) and
   derive the summary numbers of the state. */
PetscErrorCode NMMinimize(NMSolver solver, NMProblem prob, NMMinimum *m)
{
  NMProfile       prof;
  const NMParams *params;

  PetscFunctionBeginUser;
  PetscCall(NMProblemGetParams(prob, &params));
  m->lambda_min = NAN;
  m->stable     = PETSC_TRUE;
  PetscCall(NMTaoSolverRun(solver, prob, NM_ROLE_PRIMARY, m));
  m->primary_reason = m->reason;
  if (!m->converged && solver->opt.polish) {
    /* a first-order method stalls where F's rounding hides further decrease: finish with Newton */
    PetscCall(PetscInfo(NULL, "nemamorph: start %s: the first TAO stopped unconverged (%s, projected gradient %g, rounding floor %g): the Newton polish runs\n", m->start, TaoConvergedReasons[m->reason], (double)m->gnorm, (double)m->gradient_floor));
    PetscCall(NMTaoSolverRun(solver, prob, NM_ROLE_POLISH, m));
    m->polished = PETSC_TRUE;
    PetscCall(PetscInfo(NULL, "nemamorph: start %s: the Newton polish stopped with %s, projected gradient %g: %s\n", m->start, TaoConvergedReasons[m->reason], (double)m->gnorm, m->converged ? "converged" : "not converged"));
  } else if (!m->converged) PetscCall(PetscInfo(NULL, "nemamorph: start %s: the first TAO stopped unconverged (%s); no Newton polish (-solve_polish false)\n", m->start, TaoConvergedReasons[m->reason]));
  if (solver->opt.print_reason) { /* -tao_converged_reason: the start's final reason (TAO's own print is off) */
    PetscViewer viewer      = PETSC_VIEWER_STDOUT_(solver->comm);
    char        polish[128] = "";
    if (m->polished) PetscCall(PetscSNPrintf(polish, sizeof(polish), "; the first TAO stopped with %s, then the Newton polish ran", TaoConvergedReasons[m->primary_reason]));
    PetscCall(PetscViewerASCIIPrintf(viewer, "  TAO solve %s due to %s iterations %" PetscInt_FMT " (start %s%s)\n", m->reason > 0 ? "converged" : "did not converge", TaoConvergedReasons[m->reason], m->iterations, m->start, polish));
  }
  PetscCall(NMProfileCompute(prob, m->X, &prof));
  PetscCall(choose_branch(prob, m->X, &prof));
  PetscCall(NMProblemEnergy(prob, m->X, &m->energy, NULL));
  m->apex_height   = prof.apex_height;
  m->psi_center    = prof.psi_center;
  m->psi_edge      = prof.psi_edge;
  m->phi_core      = prof.phi_core;
  m->max_abs_phi   = prof.max_abs_phi;
  m->gauge_limited = (PetscBool)(prof.max_abs_phi >= NMProblemGetPhiBound(prob) - 1e-8);
  /* the gauge's bound without its margin: pi/2 (Monge) or pi (arclength) */
  m->near_gauge_bound = (PetscBool)(!m->gauge_limited && prof.max_abs_phi >= NMProblemGetPhiBound(prob) + params->gauge_margin - NM_NEAR_GAUGE_DEG * PETSC_PI / 180);
  m->overhang         = prof.overhang;
  m->min_radius       = prof.min_radius;
  m->self_contact     = prof.self_contact;
  PetscCall(NMLabelState(&prof, m->state, sizeof(m->state)));
  if (m->self_contact) { /* not a membrane: never a minimum, never the answer while another start converges */
    PetscCall(PetscInfo(NULL, "nemamorph: start %s: the meridian of the state meets itself (self-contact): not converged\n", m->start));
    PetscCall(PetscStrlcat(m->state, " (self-contact)", sizeof(m->state)));
    m->converged = PETSC_FALSE;
  }
  PetscCall(NMProfileDestroy(&prof));
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* Reflect psi into [0, pi/2] (the energy is even about 0 and pi/2) and clip phi into the gauge. */
PetscErrorCode NMReflectIntoBounds(NMProblem prob, Vec X)
{
  NMNode  *x;
  PetscInt xs, xm;
  DM       da;

  PetscFunctionBeginUser;
  PetscCall(NMProblemGetDM(prob, &da));
  PetscCall(DMDAGetCorners(da, &xs, NULL, NULL, &xm, NULL, NULL));
  PetscCall(DMDAVecGetArray(da, X, &x));
  for (PetscInt i = xs; i < xs + xm; i++) {
    if (x[i].psi < 0) x[i].psi = -x[i].psi;
    if (x[i].psi > PETSC_PI / 2) x[i].psi = PETSC_PI - x[i].psi;
  }
  PetscCall(DMDAVecRestoreArray(da, X, &x));
  PetscCall(NMProblemProject(prob, X));
  PetscFunctionReturn(PETSC_SUCCESS);
}

/*
  NMSolverSolveFromState - minimize from the state X0 (copied; e.g. a neighbour's
  solution in a continuation), with the TAO options of the run and the Newton polish,
  and classify the result (lambda_min, stable) as NMSolverSolve() does. `name`
  becomes the start's name.

  Collective. Destroy m->X when done.
*/
PetscErrorCode NMSolverSolveFromState(NMSolver solver, NMProblem prob, Vec X0, const char *name, NMMinimum *m)
{
  Vec mode;

  PetscFunctionBeginUser;
  PetscCall(NMSolverBind(solver, prob));
  PetscCall(PetscMemzero(m, sizeof(*m)));
  PetscCall(PetscStrncpy(m->start, name, sizeof(m->start)));
  PetscCall(VecDuplicate(X0, &m->X));
  PetscCall(VecCopy(X0, m->X));
  PetscCall(NMReflectIntoBounds(prob, m->X));
  PetscCall(NMMinimize(solver, prob, m));
  if (m->converged && solver->opt.check) {
    PetscCall(NMClassify(solver, prob, m, &mode));
    PetscCall(VecDestroy(&mode));
  }
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* Minimize the start on the grid 2^levels times coarser (NMProblemGetCoarse), then
   interpolate each level's answer to the next finer grid and minimize again there;
   levels = 0 is a direct solve. The iterations reported are the finest level's; the
   time is that of all levels. */
static PetscErrorCode solve_one(NMSolver solver, NMProblem prob, const NMStart *start, NMMinimum *m)
{
  const PetscInt levels = solver->opt.levels;
  NMProblem     *chain;
  PetscReal      coarse_time = 0.0;
  DM             da;

  PetscFunctionBeginUser;
  PetscCall(PetscMalloc1(levels + 1, &chain));
  chain[0] = prob;
  for (PetscInt l = 1; l <= levels; l++) PetscCall(NMProblemGetCoarse(chain[l - 1], &chain[l]));
  PetscCall(PetscMemzero(m, sizeof(*m)));
  PetscCall(NMStartName(start, m->start, sizeof(m->start)));
  PetscCall(NMProblemGetDM(chain[levels], &da));
  PetscCall(DMCreateGlobalVector(da, &m->X));
  PetscCall(NMStartFill(chain[levels], start, m->X));
  for (PetscInt l = levels; l >= 0; l--) {
    if (l < levels) {
      Vec fine;
      PetscCall(NMProblemGetDM(chain[l], &da));
      PetscCall(DMCreateGlobalVector(da, &fine));
      PetscCall(NMProblemInterpolate(chain[l + 1], m->X, fine));
      PetscCall(VecDestroy(&m->X));
      m->X = fine;
      PetscCall(NMProblemProject(chain[l], m->X));
      coarse_time += m->solve_time;
      m->solve_time = 0.0;
      m->iterations = 0;
      m->polished   = PETSC_FALSE;
    }
    PetscCall(NMMinimize(solver, chain[l], m));
  }
  m->solve_time += coarse_time;
  PetscCall(PetscFree(chain));
  PetscFunctionReturn(PETSC_SUCCESS);
}

/*
  NMSameState - whether two states are the same one: the rule of `solve`'s
  deduplication and of the sweep's (docs/model.md, "Distinct minima"). They are
  when their energies agree to NM_SAME_ENERGY_RTOL relative (to the first energy,
  at least 1) and every nodal value to NM_SAME_FIELD_ATOL absolute (radians; the
  max norm of the difference). xa and xb hold the n entries of this rank; the
  answer is reduced over comm.

  Collective on comm.

  Input:
+ comm     - the communicator the states are distributed over (PETSC_COMM_SELF: whole arrays)
. ea, xa   - energy and local nodal values of the first state
. eb, xb   - those of the second
- n        - local number of values

  Output:
. same - PETSC_TRUE when they are the same state
*/
PetscErrorCode NMSameState(MPI_Comm comm, PetscReal ea, const PetscScalar *xa, PetscReal eb, const PetscScalar *xb, PetscInt n, PetscBool *same)
{
  PetscBool local = PETSC_TRUE;

  PetscFunctionBeginUser;
  *same = PETSC_FALSE;
  if (PetscAbsReal(ea - eb) > NM_SAME_ENERGY_RTOL * PetscMax(1.0, PetscAbsReal(ea))) PetscFunctionReturn(PETSC_SUCCESS);
  for (PetscInt k = 0; k < n && local; k++) local = (PetscBool)(PetscAbsScalar(xb[k] - xa[k]) <= NM_SAME_FIELD_ATOL);
  PetscCall(MPIU_Allreduce(&local, same, 1, MPIU_BOOL, MPI_LAND, comm));
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* NMSameState() of two solved states. */
static PetscErrorCode same_minimum(const NMMinimum *a, const NMMinimum *b, PetscBool *same)
{
  const PetscScalar *xa, *xb;
  PetscInt           n;

  PetscFunctionBeginUser;
  PetscCall(VecGetLocalSize(a->X, &n));
  PetscCall(VecGetArrayRead(a->X, &xa));
  PetscCall(VecGetArrayRead(b->X, &xb));
  PetscCall(NMSameState(PetscObjectComm((PetscObject)a->X), a->energy, xa, b->energy, xb, n, same));
  PetscCall(VecRestoreArrayRead(a->X, &xa));
  PetscCall(VecRestoreArrayRead(b->X, &xb));
  PetscFunctionReturn(PETSC_SUCCESS);
}

static int compare_energy(const void *a, const void *b)
{
  const PetscReal ea = ((const NMMinimum *)a)->energy, eb = ((const NMMinimum *)b)->energy;
  return (ea > eb) - (ea < eb);
}

/* Append m to list[*count] if it is new there; otherwise free it. */
PetscErrorCode NMKeepDistinct(NMMinimum *list, PetscInt *count, NMMinimum *m, PetscBool *kept)
{
  PetscFunctionBeginUser;
  *kept = PETSC_FALSE;
  for (PetscInt k = 0; k < *count; k++) {
    PetscBool same;
    PetscCall(same_minimum(&list[k], m, &same));
    if (same) {
      PetscCall(PetscInfo(NULL, "nemamorph: start %s: the same state as that of start %s (energies %.12g and %.12g): not kept\n", m->start, list[k].start, (double)m->energy, (double)list[k].energy));
      PetscCall(VecDestroy(&m->X));
      PetscFunctionReturn(PETSC_SUCCESS);
    }
  }
  PetscCall(PetscInfo(NULL, "nemamorph: start %s: a new state (energy %.12g), distinct state %" PetscInt_FMT " so far\n", m->start, (double)m->energy, *count + 1));
  list[(*count)++] = *m;
  *kept            = PETSC_TRUE;
  PetscFunctionReturn(PETSC_SUCCESS);
}

/*
  NMSolverSolve - minimize from every start (-starts, -start_phases) and collect the
  distinct converged minima, lowest energy first (with NMSolverSetModes: those no
  requested m destabilizes first), the saddles and the failed starts.

  Collective. Free with NMSolveResultDestroy().

  Input:
+ solver - the solver, with its options read (NMSolverSetFromOptions())
- prob   - the problem

  Output:
. res - what the starts found
*/
PetscErrorCode NMSolverSolve(NMSolver solver, NMProblem prob, NMSolveResult *res)
{
  NMStart        *starts;
  PetscReal       t0, t1;
  NMTaoSolver    *primary;
  TaoType         type;
  const NMParams *params;
  NMFeedback      fb;

  PetscFunctionBeginUser;
  PetscCall(NMSolverBind(solver, prob));
  PetscCall(NMProblemGetParams(prob, &params));
  PetscCall(PetscMemzero(res, sizeof(*res)));
  PetscCall(NMStartListCreate(&solver->starts, params, &starts, &res->nstarts));
  /* every start, and two escapes from each saddle, can add one entry */
  PetscCall(PetscMalloc3(3 * res->nstarts, &res->minima, 3 * res->nstarts, &res->failed, 3 * res->nstarts, &res->saddles));
  /* the TAO type the options select, for the summary */
  PetscCall(NMTaoSolverGet(solver, prob, NM_ROLE_PRIMARY, &primary));
  PetscCall(TaoGetType(primary->tao, &type));
  PetscCall(PetscStrncpy(res->tao_type, type, sizeof(res->tao_type)));
  PetscCall(NMSolverCheckGridSequence(solver, prob));
  res->polish = solver->opt.polish;
  PetscCall(PetscTime(&t0));
  PetscCall(NMFeedbackBegin(solver, res->nstarts, &fb));
  for (PetscInt s = 0; s < res->nstarts; s++) {
    NMMinimum m;
    char      name[sizeof(m.start)];
    PetscBool kept;

    PetscCall(NMStartName(&starts[s], name, sizeof(name)));
    PetscCall(NMFeedbackStartBegin(solver, prob, &fb, s, name));
    PetscCall(solve_one(solver, prob, &starts[s], &m));
    PetscCall(NMFeedbackStartEnd(solver, &fb, s, &m));
    if (m.self_contact) res->nself_contact++;
    if (m.converged) PetscCall(NMKeepDistinct(res->minima, &res->nminima, &m, &kept));
    else res->failed[res->nfailed++] = m;
  }
  PetscCall(NMFeedbackEnd(&fb));
  PetscCall(PetscTime(&t1));
  res->solve_time = t1 - t0;
  qsort(res->minima, (size_t)res->nminima, sizeof(NMMinimum), compare_energy);
  if (solver->opt.check) {
    PetscCall(PetscLogStagePush(NM_STAGE_STABILITY));
    PetscCall(NMSeparateSaddles(solver, prob, res));
    PetscCall(PetscLogStagePop());
  }
  qsort(res->minima, (size_t)res->nminima, sizeof(NMMinimum), compare_energy);
  qsort(res->saddles, (size_t)res->nsaddles, sizeof(NMMinimum), compare_energy);
  qsort(res->failed, (size_t)res->nfailed, sizeof(NMMinimum), compare_energy);
  if (solver->nmodes > 0) { /* -stability_modes: the angular modes of every minimum, modes-stable ones first */
    PetscCall(PetscLogStagePush(NM_STAGE_STABILITY));
    PetscCall(NMCheckMinimaModes(solver, prob, res));
    PetscCall(PetscLogStagePop());
  }
  PetscCall(PetscFree(starts));
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* NMSolveResultDestroy - free the states of a result. Not collective. */
PetscErrorCode NMSolveResultDestroy(NMSolveResult *res)
{
  PetscFunctionBeginUser;
  for (PetscInt k = 0; k < res->nminima; k++) PetscCall(VecDestroy(&res->minima[k].X));
  for (PetscInt k = 0; k < res->nfailed; k++) PetscCall(VecDestroy(&res->failed[k].X));
  for (PetscInt k = 0; k < res->nsaddles; k++) PetscCall(VecDestroy(&res->saddles[k].X));
  PetscCall(VecDestroy(&res->richardson.fine.X));
  PetscCall(PetscFree3(res->minima, res->failed, res->saddles));
  PetscFunctionReturn(PETSC_SUCCESS);
}
