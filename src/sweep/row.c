/* One segment of a sweep row, solved on PETSC_COMM_SELF: multi-start, then
   continuation forward (from the previous point's answer) and backward (from the
   next point's final answer); each point keeps the lowest stable minimum found
   (docs/sweep.md, "Continuation"). */
#include <stdio.h>
#include <string.h>

#include "nemamorph/stability.h"
#include "nemamorph/sweep.h"

/* A state with its nodal values (2 (n + 1) reals, the DMDA layout); `forward`: it was
   first found by forward continuation from the previous point (track mode does not
   continue it back there, where it came from). */
typedef struct {
  NMSweepState info;
  NMMinimum    summary; /* the solve's NMMinimum, its X left out (NULL) */
  PetscScalar *x;
  PetscBool    forward;
} Candidate;

/* The kinds of fallback answers when no stable minimum was found, best first; an
   error is a solve that raised a PETSc error (its message is kept, it has no state). */
enum { KIND_MINIMUM = 0, KIND_SADDLE = 1, KIND_FAILED = 2, KIND_ERROR = 3, KIND_NONE = 4 };

typedef struct {
  PetscInt   nmin, cap;
  Candidate *min;      /* distinct stable minima, in the order found */
  Candidate  fallback; /* the lowest saddle, else the lowest failed solve */
  int        fallback_kind;
  PetscInt   best; /* index into min[], or -1: the answer is the fallback */
  PetscReal  lambda_shape, time;
} Point;

static PetscErrorCode candidate_from(const NMMinimum *m, PetscInt size, Candidate *c)
{
  const PetscScalar *x;

  PetscFunctionBeginUser;
  PetscCall(PetscMemzero(c, sizeof(*c)));
  c->info.energy      = m->energy;
  c->info.apex_height = m->apex_height;
  c->info.psi_center  = m->psi_center;
  c->info.psi_edge    = m->psi_edge;
  c->info.lambda_min  = m->lambda_min;
  c->info.converged   = m->converged;
  c->info.stable      = (PetscBool)(m->converged && m->stable);
  PetscCall(PetscStrncpy(c->info.state, m->state, sizeof(c->info.state)));
  PetscCall(PetscStrncpy(c->info.start, m->start, sizeof(c->info.start)));
  c->summary   = *m;
  c->summary.X = NULL;
  PetscCall(PetscMalloc1(size, &c->x));
  PetscCall(VecGetArrayRead(m->X, &x));
  PetscCall(PetscArraycpy(c->x, x, size));
  PetscCall(VecRestoreArrayRead(m->X, &x));
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* Take c (its array is owned by the point afterwards or freed); returns in *index
   the position of the minimum c is, new or already known. */
static PetscErrorCode add_minimum(Point *pt, Candidate *c, PetscInt size, PetscInt *index)
{
  PetscFunctionBeginUser;
  for (PetscInt k = 0; k < pt->nmin; k++) {
    PetscBool same;
    /* solve's rule (NMSameState) on the whole arrays */
    PetscCall(NMSameState(PETSC_COMM_SELF, pt->min[k].info.energy, pt->min[k].x, c->info.energy, c->x, size, &same));
    if (same) {
      PetscCall(PetscFree(c->x));
      *index = k;
      PetscFunctionReturn(PETSC_SUCCESS);
    }
  }
  if (pt->nmin == pt->cap) {
    Candidate *grown;
    pt->cap = pt->cap ? 2 * pt->cap : 8;
    PetscCall(PetscMalloc1(pt->cap, &grown));
    if (pt->nmin) PetscCall(PetscArraycpy(grown, pt->min, pt->nmin));
    PetscCall(PetscFree(pt->min));
    pt->min = grown;
  }
  pt->min[pt->nmin] = *c;
  *index            = pt->nmin++;
  PetscFunctionReturn(PETSC_SUCCESS);
}

static PetscErrorCode offer_fallback(Point *pt, Candidate *c, int kind)
{
  PetscFunctionBeginUser;
  if (kind < pt->fallback_kind || (kind == pt->fallback_kind && c->info.energy < pt->fallback.info.energy)) {
    PetscCall(PetscFree(pt->fallback.x));
    pt->fallback      = *c;
    pt->fallback_kind = kind;
  } else PetscCall(PetscFree(c->x));
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* File one solve's result at the point; *index: its minimum, or -1. */
static PetscErrorCode offer(Point *pt, const NMMinimum *m, PetscInt size, int kind, PetscInt *index)
{
  Candidate c;

  PetscFunctionBeginUser;
  *index = -1;
  PetscCall(candidate_from(m, size, &c));
  PetscCall(PetscStrcmp(m->start, "forward", &c.forward));
  if (kind == KIND_MINIMUM) PetscCall(add_minimum(pt, &c, size, index));
  else PetscCall(offer_fallback(pt, &c, kind));
  PetscFunctionReturn(PETSC_SUCCESS);
}

static int kind_of(const NMMinimum *m)
{
  if (!m->converged) return KIND_FAILED;
  return m->stable ? KIND_MINIMUM : KIND_SADDLE;
}

/* The lowest-energy minimum (the first found on ties), or -1. */
static PetscInt lowest(const Point *pt)
{
  PetscInt best = -1;
  for (PetscInt k = 0; k < pt->nmin; k++)
    if (best < 0 || pt->min[k].info.energy < pt->min[best].info.energy) best = k;
  return best;
}

static const Candidate *answer(const Point *pt)
{
  if (pt->best >= 0) return &pt->min[pt->best];
  return pt->fallback_kind == KIND_NONE ? NULL : &pt->fallback;
}

/* The state a neighbour continues from: the answer, when it has one. */
static const PetscScalar *continuation_state(const Point *pt)
{
  const Candidate *c = answer(pt);
  return c ? c->x : NULL;
}

/* ---- errors of one solve are recorded, not fatal: a sweep of a thousand points
   should not stop at one point where a solver breaks down ---- */

static char trap_message[256];

static PetscErrorCode trap_handler(MPI_Comm comm, int line, const char *func, const char *file, PetscErrorCode code, PetscErrorType type, const char *message, void *ctx)
{
  (void)comm, (void)line, (void)file, (void)ctx;
  if (type == PETSC_ERROR_INITIAL) snprintf(trap_message, sizeof(trap_message), "%s (in %s)", message ? message : "error", func ? func : "?");
  return code;
}

static PetscErrorCode offer_error(Point *pt, PetscErrorCode code)
{
  Candidate c;

  PetscFunctionBeginUser;
  PetscCall(PetscMemzero(&c, sizeof(c)));
  c.info.energy = c.info.apex_height = c.info.psi_center = c.info.psi_edge = c.info.lambda_min = NAN;
  PetscCall(PetscStrncpy(c.info.state, "error", sizeof(c.info.state)));
  PetscCall(PetscSNPrintf(c.info.start, sizeof(c.info.start), "error %d: %s", (int)code, trap_message));
  if (pt->fallback_kind > KIND_ERROR) {
    pt->fallback      = c;
    pt->fallback_kind = KIND_ERROR;
  }
  PetscFunctionReturn(PETSC_SUCCESS);
}

static PetscErrorCode multistart(NMSolver solver, NMProblem prob, Point *pt, PetscInt size)
{
  NMSolveResult res;
  PetscInt      index;

  PetscFunctionBeginUser;
  PetscCall(NMSolverSolve(solver, prob, &res));
  for (PetscInt k = 0; k < res.nminima; k++) PetscCall(offer(pt, &res.minima[k], size, KIND_MINIMUM, &index));
  if (res.nsaddles > 0) PetscCall(offer(pt, &res.saddles[0], size, KIND_SADDLE, &index));
  if (res.nfailed > 0) PetscCall(offer(pt, &res.failed[0], size, KIND_FAILED, &index));
  PetscCall(NMSolveResultDestroy(&res));
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* Track mode: a continued branch that ends on a saddle (a flat state carried past its
   threshold stays on it, being stationary) is left along its unstable mode, both ways,
   by solve's escape step (NMSaddleEscapeStart), and minimized again: this follows the
   branch that bifurcates there. */

static PetscErrorCode escape_continued(NMSolver solver, NMProblem prob, const NMMinimum *saddle, const char *name, Point *pt, PetscInt size)
{
  NMStabilityOptions opt;
  NMSpectrum         spec;
  PetscBool          ok = PETSC_FALSE;

  PetscFunctionBeginUser;
  PetscCall(NMSolverGetStabilityOptions(solver, &opt));
  opt.nev = 1;
  PetscCall(NMSpectrumCompute(prob, saddle->X, &opt, &spec));
  ok = (PetscBool)(spec.nconv > 0 && spec.lambda_min < 0.0);
  for (PetscInt sign = 1; ok && sign >= -1; sign -= 2) {
    NMMinimum m;
    Vec       X0;
    char      start[64];
    PetscInt  index;

    PetscCall(VecDuplicate(saddle->X, &X0));
    PetscCall(NMSaddleEscapeStart(saddle->X, spec.modes[0], sign, X0, &ok));
    if (!ok) {
      PetscCall(VecDestroy(&X0));
      break;
    }
    PetscCall(PetscSNPrintf(start, sizeof(start), "escape%c %s", sign > 0 ? '+' : '-', name));
    PetscCall(NMSolverSolveFromState(solver, prob, X0, start, &m));
    PetscCall(offer(pt, &m, size, kind_of(&m), &index));
    PetscCall(VecDestroy(&m.X));
    PetscCall(VecDestroy(&X0));
  }
  PetscCall(NMSpectrumDestroy(&spec));
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* Minimize at prob from the state x of a neighbour; *index: the minimum it gave, or -1.
   With `escape`, a saddle reached is left along its unstable mode. */
static PetscErrorCode continue_from(NMSolver solver, NMProblem prob, const PetscScalar *x, const char *name, PetscBool escape, Point *pt, PetscInt size, PetscInt *index)
{
  NMMinimum    m;
  Vec          X0;
  PetscScalar *a;
  DM           da;

  PetscFunctionBeginUser;
  PetscCall(NMProblemGetDM(prob, &da));
  PetscCall(DMCreateGlobalVector(da, &X0));
  PetscCall(VecGetArray(X0, &a));
  PetscCall(PetscArraycpy(a, x, size));
  PetscCall(VecRestoreArray(X0, &a));
  PetscCall(NMSolverSolveFromState(solver, prob, X0, name, &m));
  PetscCall(offer(pt, &m, size, kind_of(&m), index));
  if (escape && kind_of(&m) == KIND_SADDLE) PetscCall(escape_continued(solver, prob, &m, name, pt, size));
  PetscCall(VecDestroy(&m.X));
  PetscCall(VecDestroy(&X0));
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* One multi-start (x NULL) or one continuation from x, on a problem of its own, with
   a PETSc error caught and filed as an error candidate (the objects of the broken
   solve are leaked). *index: the minimum found, or -1. */
static PetscErrorCode solve_guarded(NMSolver solver, const NMParams *p, const PetscScalar *x, const char *name, PetscBool escape, Point *pt, PetscInt size, PetscInt *index)
{
  NMProblem      prob = NULL;
  PetscErrorCode ierr;

  PetscFunctionBeginUser;
  *index          = -1;
  trap_message[0] = '\0';
  PetscCall(PetscPushErrorHandler(trap_handler, NULL));
  ierr = NMProblemCreate(PETSC_COMM_SELF, p, &prob);
  if (!ierr) ierr = x ? continue_from(solver, prob, x, name, escape, pt, size, index) : multistart(solver, prob, pt, size);
  if (!ierr) ierr = NMProblemDestroy(&prob);
  PetscCall(PetscPopErrorHandler());
  if (ierr) PetscCall(offer_error(pt, ierr));
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* Track mode: continue every branch of a neighbour, its `branches` lowest stable
   minima (all of them when branches is 0), skipping those marked `forward` when
   going backward (they came from this point). */
static PetscErrorCode continue_branches(NMSolver solver, const NMSweepSpec *spec, const NMParams *p, const Point *from, const char *name, Point *pt, PetscInt size)
{
  PetscInt *order, nbranch = 0;

  PetscFunctionBeginUser;
  PetscCall(PetscMalloc1(from->nmin + 1, &order));
  for (PetscInt k = 0; k < from->nmin; k++) {
    PetscInt j = nbranch++;
    /* insertion by energy; equal energies keep the order found, so the run is deterministic */
    while (j > 0 && from->min[order[j - 1]].info.energy > from->min[k].info.energy) {
      order[j] = order[j - 1];
      j--;
    }
    order[j] = k;
  }
  if (spec->branches > 0) nbranch = PetscMin(nbranch, spec->branches);
  for (PetscInt b = 0; b < nbranch; b++) {
    const Candidate *c = &from->min[order[b]];
    PetscInt         index;
    PetscBool        backward;

    PetscCall(PetscStrcmp(name, "backward", &backward));
    if (backward && c->forward) continue;
    PetscCall(solve_guarded(solver, p, c->x, name, PETSC_TRUE, pt, size, &index));
  }
  PetscCall(PetscFree(order));
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* Track mode: where the flat state loses (or regains) shape stability between two
   neighbours, the branch born at that threshold need not be among the continued ones
   (the neighbour's answer may be another flat state of a degenerate family): continue
   from the flat state itself, exact and stationary at every point, so that its saddle
   escape follows the new branch. */
static PetscErrorCode seed_flat_at_crossing(NMSolver solver, const NMSweepSpec *spec, const NMParams *p, const Point *neighbour, Point *pt, PetscInt size)
{
  PetscScalar *x;
  PetscReal    phase;
  PetscInt     index;

  PetscFunctionBeginUser;
  if (spec->starts != NM_SWEEP_STARTS_TRACK || PetscIsInfOrNanReal(pt->lambda_shape) || PetscIsInfOrNanReal(neighbour->lambda_shape)) PetscFunctionReturn(PETSC_SUCCESS);
  if ((pt->lambda_shape < 0.0) == (neighbour->lambda_shape < 0.0)) PetscFunctionReturn(PETSC_SUCCESS);
  PetscCall(NMSweepFlatPhase(p, &phase));
  PetscCall(PetscMalloc1(size, &x));
  for (PetscInt k = 0; k < size; k += 2) x[k] = 0.0, x[k + 1] = phase; /* (phi, psi) per node */
  PetscCall(solve_guarded(solver, p, x, "flat seed", PETSC_TRUE, pt, size, &index));
  PetscCall(PetscFree(x));
  PetscFunctionReturn(PETSC_SUCCESS);
}

static PetscErrorCode flat_eigenvalue(const NMSweepSpec *spec, const NMParams *p, PetscReal *lambda)
{
  NMParams       flat = *p;
  PetscErrorCode ierr;

  PetscFunctionBeginUser;
  *lambda = NAN;
  /* without the reflection symmetry the flat disc is not a stationary state */
  if (!spec->flat_stability || !NMParamsReflectionSymmetric(p)) PetscFunctionReturn(PETSC_SUCCESS);
  PetscCall(NMSweepFlatPhase(p, &flat.phase));
  PetscCall(PetscPushErrorHandler(trap_handler, NULL));
  ierr = NMFlatShapeEigenvalue(PETSC_COMM_SELF, &flat, lambda);
  PetscCall(PetscPopErrorHandler());
  if (ierr) *lambda = NAN; /* recorded as not computed */
  PetscFunctionReturn(PETSC_SUCCESS);
}

static int compare_state_energy(const void *a, const void *b)
{
  const PetscReal ea = ((const NMSweepState *)a)->energy, eb = ((const NMSweepState *)b)->energy;
  return (ea > eb) - (ea < eb);
}

/* -sweep_store_fields: the answer's summary numbers and nodal values (NMSweepRecord.fields). */
static PetscErrorCode keep_fields(const Candidate *best, PetscInt size, NMSweepRecord *rec)
{
  PetscFunctionBeginUser;
  if (!best || !best->x) PetscFunctionReturn(PETSC_SUCCESS); /* an error or no answer: no state */
  PetscCall(PetscMalloc1(NM_SWEEP_FIELD_HEAD + size, &rec->fields));
  rec->fields[NM_SWEEP_FIELD_REASON]        = (PetscReal)best->summary.reason;
  rec->fields[NM_SWEEP_FIELD_ITERATIONS]    = (PetscReal)best->summary.iterations;
  rec->fields[NM_SWEEP_FIELD_GAUGE_LIMITED] = (PetscReal)best->summary.gauge_limited;
  rec->fields[NM_SWEEP_FIELD_PHI_CORE]      = best->summary.phi_core;
  rec->fields[NM_SWEEP_FIELD_MAX_ABS_PHI]   = best->summary.max_abs_phi;
  PetscCall(PetscArraycpy(rec->fields + NM_SWEEP_FIELD_HEAD, best->x, size));
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* The angular modes of the point's answer m (its X the answer's nodal values x). */
static PetscErrorCode modes_of(NMSolver solver, const NMSweepSpec *spec, const NMParams *p, const PetscScalar *x, PetscInt size, NMMinimum *m)
{
  NMStabilityOptions opt;
  NMProblem          prob;
  PetscScalar       *a;
  DM                 da;

  PetscFunctionBeginUser;
  PetscCall(NMSolverGetStabilityOptions(solver, &opt));
  PetscCall(NMProblemCreate(PETSC_COMM_SELF, p, &prob));
  PetscCall(NMProblemGetDM(prob, &da));
  PetscCall(DMCreateGlobalVector(da, &m->X));
  PetscCall(VecGetArray(m->X, &a));
  PetscCall(PetscArraycpy(a, x, size));
  PetscCall(VecRestoreArray(m->X, &a));
  PetscCall(NMMinimumCheckModes(prob, &opt, spec->nmodes, spec->modes, spec->core, m));
  PetscCall(VecDestroy(&m->X));
  PetscCall(NMProblemDestroy(&prob));
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* -stability_modes: the angular modes of the answer when it is a minimum (a saddle is
   unstable already; a failed solve is no stationary state); the answer is then stable
   only if every requested m is. A PETSc error leaves them not computed (NaN, -1). */
static PetscErrorCode answer_modes(NMSolver solver, const NMSweepSpec *spec, const NMParams *p, const Point *pt, PetscInt size, NMSweepRecord *rec)
{
  NMMinimum      m;
  PetscErrorCode ierr;

  PetscFunctionBeginUser;
  rec->modes            = (PetscBool)(spec->nmodes > 0);
  rec->modes_lambda_min = NAN;
  rec->modes_m_min      = -1;
  if (!rec->modes || pt->best < 0) PetscFunctionReturn(PETSC_SUCCESS);
  m               = pt->min[pt->best].summary;
  trap_message[0] = '\0';
  PetscCall(PetscPushErrorHandler(trap_handler, NULL));
  ierr = modes_of(solver, spec, p, pt->min[pt->best].x, size, &m);
  PetscCall(PetscPopErrorHandler());
  if (ierr) {
    PetscCall(PetscInfo(NULL, "nemamorph: sweep point %" PetscInt_FMT ": the angular modes raised error %d (%s): not computed\n", rec->index, (int)ierr, trap_message));
    PetscFunctionReturn(PETSC_SUCCESS);
  }
  rec->modes_lambda_min = m.modes_lambda_min;
  rec->modes_m_min      = m.modes_m_min;
  if (m.modes_verdict == NM_UNSTABLE) rec->best.stable = PETSC_FALSE;
  PetscFunctionReturn(PETSC_SUCCESS);
}

static PetscErrorCode fill_record(NMSolver solver, const NMSweepSpec *spec, const NMSweepGrid *grid, PetscInt index, const Point *pt, PetscInt size, NMSweepRecord *rec)
{
  const Candidate *best = answer(pt);
  PetscInt         row  = 0;

  PetscFunctionBeginUser;
  PetscCall(NMSweepRecordReset(rec));
  while (grid->row_start[row + 1] <= index) row++;
  rec->index = index;
  rec->row   = row;
  rec->pos   = index - grid->row_start[row];
  PetscCall(PetscArraycpy(rec->values, &grid->values[index * NM_SWEEP_NVALUES], NM_SWEEP_NVALUES));
  if (best) rec->best = best->info;
  else {
    rec->best.energy = rec->best.apex_height = rec->best.psi_center = rec->best.psi_edge = rec->best.lambda_min = NAN;
    PetscCall(PetscStrncpy(rec->best.state, "none", sizeof(rec->best.state)));
    PetscCall(PetscStrncpy(rec->best.start, "none", sizeof(rec->best.start)));
  }
  rec->lambda_min_shape = pt->lambda_shape;
  rec->solve_time       = pt->time;
  rec->nminima          = pt->nmin;
  PetscCall(PetscMalloc1(PetscMax(pt->nmin, 1), &rec->minima));
  for (PetscInt k = 0; k < pt->nmin; k++) rec->minima[k] = pt->min[k].info;
  qsort(rec->minima, (size_t)pt->nmin, sizeof(NMSweepState), compare_state_energy);
  if (spec->store_fields) PetscCall(keep_fields(best, size, rec));
  PetscCall(answer_modes(solver, spec, &grid->params[index], pt, size, rec));
  PetscFunctionReturn(PETSC_SUCCESS);
}

/*
  NMSweepRecordReset - free a record's minima and fields and zero it.
*/
PetscErrorCode NMSweepRecordReset(NMSweepRecord *rec)
{
  PetscFunctionBeginUser;
  PetscCall(PetscFree(rec->minima));
  PetscCall(PetscFree(rec->fields));
  PetscCall(PetscMemzero(rec, sizeof(*rec)));
  PetscFunctionReturn(PETSC_SUCCESS);
}

/*
  NMSweepSolveSegment - solve the points first .. first + count - 1 (consecutive
  points of one row) on PETSC_COMM_SELF, with a solver on PETSC_COMM_SELF whose options
  were read once (NMSolverSetFromOptions()); every point's problem is its own, the
  solver rebinds its TAO objects to each.

  Forward, point by point: the multi-start (every point with -sweep_starts full; the
  first point, and any point whose forward continuation ends on no stable minimum,
  with first), and from the second point on a solve from the previous point's
  answer. With a seed (-sweep_initial_state) the first point is continued from the
  seed as the others from their neighbour (its multi-start then runs only with full,
  or where that continuation ends on no stable minimum). Backward, from the
  second-to-last point down: a solve from the next point's final answer, kept when
  lower. The answer of a point is its lowest stable minimum;
  every distinct one found is recorded. Nothing depends on the rank or on other
  segments, so the results are the same for any number of ranks.
*/
PetscErrorCode NMSweepSolveSegment(NMSolver solver, const NMSweepSpec *spec, const NMSweepGrid *grid, PetscInt first, PetscInt count, const PetscScalar *seed, NMSweepRecord *records, NMSweepPoll poll, void *ctx)
{
  Point         *pts;
  const PetscInt size = 2 * (grid->params[first].n + 1);

  PetscFunctionBeginUser;
  for (PetscInt i = 1; i < count; i++) PetscCheck(grid->params[first + i].n == grid->params[first].n, PETSC_COMM_SELF, PETSC_ERR_PLIB, "Points of one row must have the same grid");
  PetscCall(PetscCalloc1(count, &pts));
  for (PetscInt i = 0; i < count; i++) {
    pts[i].best          = -1;
    pts[i].fallback_kind = KIND_NONE;
  }
  /* forward */
  for (PetscInt i = 0; i < count; i++) {
    const NMParams *p = &grid->params[first + i];
    PetscReal       t0, t1;
    PetscInt        index = -1;
    Point          *pt    = &pts[i];

    PetscCall(PetscTime(&t0));
    PetscCall(flat_eigenvalue(spec, p, &pt->lambda_shape));
    if ((i == 0 && !seed) || spec->starts == NM_SWEEP_STARTS_FULL) PetscCall(solve_guarded(solver, p, NULL, NULL, PETSC_FALSE, pt, size, &index));
    if (i > 0 && spec->starts == NM_SWEEP_STARTS_TRACK) {
      PetscCall(continue_branches(solver, spec, p, &pts[i - 1], "forward", pt, size));
      PetscCall(seed_flat_at_crossing(solver, spec, p, &pts[i - 1], pt, size));
      if (pt->nmin == 0) PetscCall(solve_guarded(solver, p, NULL, NULL, PETSC_FALSE, pt, size, &index));
    } else if (i > 0 || seed) {
      /* the first point continues from the seed as the others from their neighbour
         (track: the seed is its one branch, left along its unstable mode on a saddle) */
      const PetscBool    track = (PetscBool)(spec->starts == NM_SWEEP_STARTS_TRACK);
      const PetscScalar *prev  = i == 0 ? seed : continuation_state(&pts[i - 1]);
      index                    = -1;
      if (prev) PetscCall(solve_guarded(solver, p, prev, i == 0 ? NM_SWEEP_SEED_START : "forward", track, pt, size, &index));
      if (spec->starts != NM_SWEEP_STARTS_FULL && (track ? pt->nmin == 0 : index < 0)) PetscCall(solve_guarded(solver, p, NULL, NULL, PETSC_FALSE, pt, size, &index));
    }
    pt->best = lowest(pt);
    PetscCall(PetscTime(&t1));
    pt->time += t1 - t0;
    if (poll) PetscCall(poll(ctx, PETSC_TRUE));
  }
  /* backward */
  for (PetscInt i = count - 2; i >= 0; i--) {
    PetscReal          t0, t1;
    PetscInt           index;
    Point             *pt   = &pts[i];
    const PetscScalar *next = continuation_state(&pts[i + 1]);

    if (!next) continue;
    PetscCall(PetscTime(&t0));
    if (spec->starts == NM_SWEEP_STARTS_TRACK) {
      PetscCall(continue_branches(solver, spec, &grid->params[first + i], &pts[i + 1], "backward", pt, size));
      PetscCall(seed_flat_at_crossing(solver, spec, &grid->params[first + i], &pts[i + 1], pt, size));
      pt->best = lowest(pt);
    } else {
      PetscCall(solve_guarded(solver, &grid->params[first + i], next, "backward", PETSC_FALSE, pt, size, &index));
      if (index >= 0 && (pt->best < 0 || pt->min[index].info.energy < pt->min[pt->best].info.energy)) pt->best = index;
    }
    PetscCall(PetscTime(&t1));
    pt->time += t1 - t0;
    if (poll) PetscCall(poll(ctx, PETSC_FALSE));
  }
  for (PetscInt i = 0; i < count; i++) {
    PetscCall(fill_record(solver, spec, grid, first + i, &pts[i], size, &records[i]));
    for (PetscInt k = 0; k < pts[i].nmin; k++) PetscCall(PetscFree(pts[i].min[k].x));
    PetscCall(PetscFree(pts[i].min));
    PetscCall(PetscFree(pts[i].fallback.x));
  }
  PetscCall(PetscFree(pts));
  PetscFunctionReturn(PETSC_SUCCESS);
}
