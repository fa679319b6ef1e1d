/* The lowest eigenpairs of the Hessian of the discrete energy at a state, restricted
   to the free unknowns, H v = lambda M v with the lumped area mass matrix, by SLEPc;
   a Sylvester count checks that no eigenvalue below the lowest one found was missed. */
#include <slepceps.h>

#include "nemamorph/private/optionstable.h"
#include "nemamorph/private/stabilityimpl.h"
#include "nemamorph/private/sysimpl.h"

const char *const NMBlocks[]          = {"shape", "director", "mixed", "NMBlock", "NM_BLOCK_", NULL};
const char *const NMVerdicts[]        = {"stable", "marginal", "unstable", "unknown", "NMVerdict", "NM_", NULL};
const char *const NMStabilityChecks[] = {"spectrum", "inertia", "NMStabilityCheck", "NM_CHECK_", NULL};

/*
  NMStabilityOptionsSetDefaults - the settings of a spectrum when no -stability_* option
  is given: the 6 lowest eigenpairs, marginal tolerance 1e-8, blocks decoupled below a
  coupling of 1e-12, both blocks solved, the eigen-solver's options under the prefix
  "stability_" (-stability_eps_type, -stability_st_type).

  Not collective.
*/
PetscErrorCode NMStabilityOptionsSetDefaults(NMStabilityOptions *opt)
{
  PetscFunctionBeginUser;
  opt->nev          = 6;
  opt->marginal_tol = 1e-8;
  opt->decouple_tol = 1e-12;
  opt->shape_only   = PETSC_FALSE;
  opt->eps_prefix   = "stability_";
  PetscFunctionReturn(PETSC_SUCCESS);
}

/*
  NMStabilityOptionsFromOptionsWithPrefix - the settings of a spectrum from -stability_nev
  and -stability_marginal_tol, checked, with the eigen-solver's options under eps_prefix
  (checked before any work, listed under -help: NMSpectrumCheckEPSOptions()).

  Collective.

  Input:
+ comm       - communicator of the options and of the error
- eps_prefix - the eigen-solver's options prefix, a string that outlives opt ("stability_",
               "solve_saddle_"; NULL: none, -eps_type)

  Output:
. opt - the settings for NMSpectrumCompute()
*/
PetscErrorCode NMStabilityOptionsFromOptionsWithPrefix(MPI_Comm comm, const char *eps_prefix, NMStabilityOptions *opt)
{
  const char *text;

  PetscFunctionBeginUser;
  PetscCall(NMStabilityOptionsSetDefaults(opt));
  opt->eps_prefix = eps_prefix;
  PetscOptionsBegin(comm, NULL, "nemamorph Hessian spectrum", "");
  PetscCall(NMOptionHelp("-stability_nev", &text));
  PetscCall(NMOptionsInt("-stability_nev", text, "", opt->nev, &opt->nev, NULL));
  PetscCall(NMOptionHelp("-stability_marginal_tol", &text));
  PetscCall(PetscOptionsReal("-stability_marginal_tol", text, "", opt->marginal_tol, &opt->marginal_tol, NULL));
  PetscOptionsEnd();
  PetscCheck(opt->nev >= 1, comm, PETSC_ERR_USER_INPUT, "Option -stability_nev must be >= 1 (got %" PetscInt_FMT ")", opt->nev);
  PetscCheck(!PetscIsInfOrNanReal(opt->marginal_tol) && opt->marginal_tol >= 0.0, comm, PETSC_ERR_USER_INPUT, "Option -stability_marginal_tol must be a finite number >= 0 (got %g)", (double)opt->marginal_tol);
  PetscCall(NMSpectrumCheckEPSOptions(comm, eps_prefix));
  PetscFunctionReturn(PETSC_SUCCESS);
}

/*
  NMStabilityOptionsFromOptions - NMStabilityOptionsFromOptionsWithPrefix() with the
  prefix "stability_": -stability_eps_type, -stability_st_type.

  Collective.
*/
PetscErrorCode NMStabilityOptionsFromOptions(MPI_Comm comm, NMStabilityOptions *opt)
{
  PetscFunctionBeginUser;
  PetscCall(NMStabilityOptionsFromOptionsWithPrefix(comm, "stability_", opt));
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* A bound is active (and its unknown left out of the spectrum, since the bound's
   multiplier, not the Hessian, decides there) when the unknown sits on it and the
   gradient pushes outward by more than this; an unknown on a bound with a vanishing
   gradient (psi = 0 everywhere, by the symmetry psi -> -psi) stays free. */
#define NM_ACTIVE_GRADIENT 1e-7

/* An unknown is free when it is not fixed (lower < upper) and not on an active bound. */
static inline PetscBool unknown_free(PetscReal lo, PetscReal hi, PetscReal x, PetscReal g)
{
  if (lo >= hi) return PETSC_FALSE;
  if (x <= lo && g > NM_ACTIVE_GRADIENT) return PETSC_FALSE;
  if (x >= hi && g < -NM_ACTIVE_GRADIENT) return PETSC_FALSE;
  return PETSC_TRUE;
}

/* The free unknowns of one field (0 phi, 1 psi) or of both (-1). */
static PetscErrorCode free_unknowns(NMProblem prob, Vec X, Vec G, PetscInt field, IS *is)
{
  const PetscScalar *lo, *hi, *x, *g;
  PetscInt           start, end, count = 0, *idx;
  MPI_Comm           comm;
  Vec                lower, upper;

  PetscFunctionBeginUser;
  PetscCall(NMProblemGetComm(prob, &comm));
  PetscCall(NMProblemGetBounds(prob, &lower, &upper));
  PetscCall(VecGetOwnershipRange(lower, &start, &end));
  PetscCall(VecGetArrayRead(lower, &lo));
  PetscCall(VecGetArrayRead(upper, &hi));
  PetscCall(VecGetArrayRead(X, &x));
  PetscCall(VecGetArrayRead(G, &g));
  PetscCall(PetscMalloc1(end - start, &idx));
  for (PetscInt k = start; k < end; k++) {
    const PetscInt j = k - start;
    if (field >= 0 && k % 2 != field) continue;
    if (unknown_free(PetscRealPart(lo[j]), PetscRealPart(hi[j]), PetscRealPart(x[j]), PetscRealPart(g[j]))) idx[count++] = k;
  }
  PetscCall(VecRestoreArrayRead(lower, &lo));
  PetscCall(VecRestoreArrayRead(upper, &hi));
  PetscCall(VecRestoreArrayRead(X, &x));
  PetscCall(VecRestoreArrayRead(G, &g));
  PetscCall(ISCreateGeneral(comm, count, idx, PETSC_OWN_POINTER, is));
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* The restricted pencil (A, B) on the unknowns `is`: B diagonal with A's pattern. */
static PetscErrorCode restricted_pencil(Mat H, Vec m, IS is, Mat *A, Mat *B)
{
  Vec msub;

  PetscFunctionBeginUser;
  PetscCall(MatCreateSubMatrix(H, is, is, MAT_INITIAL_MATRIX, A));
  PetscCall(MatDuplicate(*A, MAT_DO_NOT_COPY_VALUES, B));
  PetscCall(MatZeroEntries(*B));
  PetscCall(VecGetSubVector(m, is, &msub));
  PetscCall(MatDiagonalSet(*B, msub, INSERT_VALUES));
  PetscCall(VecRestoreSubVector(m, is, &msub));
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* Eigenpairs of one pencil from SLEPc, nearest `target` (shift-and-invert). */
typedef struct {
  PetscInt   nconv;
  PetscReal *values, *residuals;
  Vec       *vectors; /* in the restricted space */
} NMPairs;

static PetscErrorCode pairs_destroy(NMPairs *p)
{
  PetscFunctionBeginUser;
  for (PetscInt k = 0; k < p->nconv; k++) PetscCall(VecDestroy(&p->vectors[k]));
  PetscCall(PetscFree3(p->values, p->residuals, p->vectors));
  p->nconv = 0;
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* PETSc's own LU (fast on these band matrices) does not pivot, and H - target M is
   indefinite: it can meet a zero pivot on a nonsingular matrix (seen at k1 = k2 = 0).
   Try it once; fall back to MUMPS, which pivots, when it fails (and on several ranks). */
static PetscErrorCode factor_package(Mat A, Mat B, PetscReal target, MatSolverType *package)
{
  PetscMPIInt    size;
  Mat            C, F;
  IS             row, col;
  MatFactorInfo  info;
  MatFactorError err;

  PetscFunctionBeginUser;
  *package = MATSOLVERMUMPS;
  PetscCallMPI(MPI_Comm_size(PetscObjectComm((PetscObject)A), &size));
  if (size > 1) PetscFunctionReturn(PETSC_SUCCESS);
  PetscCall(MatDuplicate(A, MAT_COPY_VALUES, &C));
  PetscCall(MatAXPY(C, -target, B, SUBSET_NONZERO_PATTERN));
  PetscCall(MatGetFactor(C, MATSOLVERPETSC, MAT_FACTOR_LU, &F));
  PetscCall(MatGetOrdering(C, MATORDERINGND, &row, &col));
  PetscCall(MatFactorInfoInitialize(&info));
  info.zeropivot = 100.0 * PETSC_MACHINE_EPSILON; /* PCLU's default */
  info.fill      = 5.0;
  PetscCall(MatLUFactorSymbolic(F, C, row, col, &info));
  PetscCall(MatSetErrorIfFailure(C, PETSC_FALSE));
  PetscCall(MatSetErrorIfFailure(F, PETSC_FALSE));
  PetscCall(MatLUFactorNumeric(F, C, &info));
  PetscCall(MatFactorGetError(F, &err));
  if (err == MAT_FACTOR_NOERROR) *package = MATSOLVERPETSC;
  PetscCall(ISDestroy(&row));
  PetscCall(ISDestroy(&col));
  PetscCall(MatDestroy(&F));
  PetscCall(MatDestroy(&C));
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* The nev eigenpairs of (A, B) nearest target, by the eigen-solver whose options carry prefix. */
static PetscErrorCode eps_solve(Mat A, Mat B, PetscInt nev, PetscReal target, const char *prefix, NMPairs *pairs)
{
  MatSolverType package;
  MPI_Comm      comm = PetscObjectComm((PetscObject)A);
  PetscInt      N, nconv;
  EPS           eps;
  ST            st;
  KSP           ksp;
  PC            pc;

  PetscFunctionBeginUser;
  PetscCall(MatGetSize(A, &N, NULL));
  PetscCall(factor_package(A, B, target, &package));
  PetscCall(EPSCreate(comm, &eps));
  PetscCall(NMSpectrumEPSConfigure(eps, prefix));
  PetscCall(EPSSetOperators(eps, A, B));
  PetscCall(EPSSetDimensions(eps, PetscMin(nev, N), PETSC_DEFAULT, PETSC_DEFAULT));
  PetscCall(EPSGetST(eps, &st));
  PetscCall(STGetKSP(st, &ksp));
  PetscCall(KSPGetPC(ksp, &pc));
  PetscCall(PCFactorSetMatSolverType(pc, package));
  PetscCall(PetscLogEventBegin(NM_EVENT_EIGEN, A, B, 0, 0));
  PetscCall(NMSpectrumEPSSetUp(eps, prefix, target));
  PetscCall(NMSpectrumEPSSolve(eps, prefix));
  PetscCall(PetscLogEventEnd(NM_EVENT_EIGEN, A, B, 0, 0));
  PetscCall(EPSGetConverged(eps, &nconv));
  nconv = PetscMin(nconv, PetscMin(nev, N));
  PetscCall(PetscMalloc3(nconv, &pairs->values, nconv, &pairs->residuals, nconv, &pairs->vectors));
  for (PetscInt k = 0; k < nconv; k++) {
    PetscScalar lambda;
    PetscCall(MatCreateVecs(A, &pairs->vectors[k], NULL));
    PetscCall(EPSGetEigenpair(eps, k, &lambda, NULL, pairs->vectors[k], NULL));
    PetscCall(EPSComputeError(eps, k, EPS_ERROR_RELATIVE, &pairs->residuals[k]));
    pairs->values[k] = PetscRealPart(lambda);
  }
  pairs->nconv = nconv;
  PetscCall(PetscObjectViewFromOptions((PetscObject)eps, NULL, "-eps_view_post"));
  PetscCall(EPSDestroy(&eps));
  PetscFunctionReturn(PETSC_SUCCESS);
}

static PetscReal pairs_min(const NMPairs *p)
{
  PetscReal m = PETSC_MAX_REAL;
  for (PetscInt k = 0; k < p->nconv; k++) m = PetscMin(m, p->values[k]);
  return m;
}

/* Gershgorin's discs of B^-1 A, for (A, B) with B diagonal positive (B^-1 A is similar
   to the symmetric B^-1/2 A B^-1/2, so its eigenvalues are real), in one pass over the
   rows: `lower`, min_i (a_ii - sum_j!=i |a_ij|) / b_ii, bounds the eigenvalues from
   below; `norm`, max_i sum_j |a_ij| / b_ii = ||B^-1 A||_inf, scales their rounding
   error, eps ||B^-1 A||_inf. That grows like n^2 (1e-7 at n = 1e5 on Fig. 2c): a
   Sylvester count closer than this to an eigenvalue can see it on the wrong side.
   Collective. */
static PetscErrorCode gershgorin_bounds(Mat A, Mat B, PetscReal *lower, PetscReal *norm)
{
  const PetscScalar *bd;
  PetscInt           start, end;
  PetscReal          local[2] = {-PETSC_MAX_REAL, 0.0}, global[2]; /* -lower and norm, both maxima */
  Vec                b;

  PetscFunctionBeginUser;
  PetscCall(MatCreateVecs(B, &b, NULL));
  PetscCall(MatGetDiagonal(B, b));
  PetscCall(MatGetOwnershipRange(A, &start, &end));
  PetscCall(VecGetArrayRead(b, &bd));
  for (PetscInt i = start; i < end; i++) {
    PetscInt           ncols;
    const PetscInt    *cols;
    const PetscScalar *vals;
    PetscReal          diag = 0.0, off = 0.0;
    const PetscReal    w = PetscRealPart(bd[i - start]);
    PetscCall(MatGetRow(A, i, &ncols, &cols, &vals));
    for (PetscInt k = 0; k < ncols; k++) {
      if (cols[k] == i) diag = PetscRealPart(vals[k]);
      else off += PetscAbsScalar(vals[k]);
    }
    PetscCall(MatRestoreRow(A, i, &ncols, &cols, &vals));
    local[0] = PetscMax(local[0], -(diag - off) / w);
    local[1] = PetscMax(local[1], (PetscAbsReal(diag) + off) / w);
  }
  PetscCall(VecRestoreArrayRead(b, &bd));
  PetscCall(VecDestroy(&b));
  PetscCall(MPIU_Allreduce(local, global, 2, MPIU_REAL, MPIU_MAX, PetscObjectComm((PetscObject)A)));
  *lower = -global[0];
  *norm  = global[1];
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* The default first target: below zero, so that a pencil that is singular (at a
   threshold) is never factored at its zero eigenvalue. */
#define NM_DEFAULT_TARGET -1.0
/* Solves per block before the eigenvalues are reported as missed. */
#define NM_MAX_TARGETS 8

/* A target below every eigenvalue of (A, B) but near the lowest: from `from` (an
   eigenvalue found, with some below it) step down, doubling the step, until Sylvester's
   count below the target is zero, never past Gershgorin's bound `lower`. The lowest
   eigenvalue then lies within the last step above the target, so shift-and-invert
   converges to it at once; Gershgorin's bound itself can lie so far below (1e4 times the
   spectrum's width for the Hermite blocks of the angular modes) that every 1/(lambda -
   target) is alike and no pair converges. */
static PetscErrorCode target_below_all(Mat A, Mat B, PetscReal from, PetscReal lower, PetscReal *target)
{
  PetscReal step  = PetscMax(1.0, PetscAbsReal(from));
  PetscInt  below = 1;

  PetscFunctionBeginUser;
  *target = from;
  while (below > 0 && *target > lower) {
    *target = PetscMax(lower, *target - step);
    step *= 2.0;
    PetscCall(NMPencilCountBelow(A, B, *target, &below));
  }
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* The lowest `nev` eigenpairs of (A, B): solve near a target, then check with a
   Sylvester count that nothing lies below the lowest found. If something does, solve
   again from a target just below the whole spectrum (target_below_all), then further
   down.
   On return *below is the count of eigenvalues missed below the lowest found (0 when
   none) and pairs->nconv may be 0 (SLEPc converged no pair): the caller reports
   either as a spectrum that did not converge. */
static PetscErrorCode lowest_pairs(Mat A, Mat B, PetscInt nev, const char *prefix, NMPairs *pairs, PetscInt *below)
{
  PetscReal target = NM_DEFAULT_TARGET, lower = 0.0, norm = 0.0, rounding;

  PetscFunctionBeginUser;
  *below = 0;
  PetscCall(PetscOptionsGetReal(NULL, prefix, "-eps_target", &target, NULL));
  PetscCall(gershgorin_bounds(A, B, &lower, &norm));
  rounding = PETSC_MACHINE_EPSILON * norm;
  for (PetscInt attempt = 0; attempt < NM_MAX_TARGETS; attempt++) {
    PetscCall(eps_solve(A, B, nev, target, prefix, pairs));
    if (pairs->nconv == 0) PetscFunctionReturn(PETSC_SUCCESS);
    const PetscReal lowest = pairs_min(pairs);
    /* count below the lowest found, by more than its rounding error (x 100) */
    PetscCall(NMPencilCountBelow(A, B, lowest - PetscMax(1e-9 * PetscMax(1.0, PetscAbsReal(lowest)), 100 * rounding), below));
    if (*below == 0 || attempt == NM_MAX_TARGETS - 1) PetscFunctionReturn(PETSC_SUCCESS);
    if (attempt == 0) PetscCall(target_below_all(A, B, lowest, lower - 1e-2 * PetscMax(1.0, PetscAbsReal(lower)), &target));
    else target = lowest - 4.0 * PetscMax(1.0, PetscAbsReal(lowest - target));
    PetscCall(pairs_destroy(pairs));
  }
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* Mass-weighted fraction of a mode (full layout) in the shape unknowns. */
static PetscErrorCode shape_fraction(Vec v, Vec m, PetscReal *fraction)
{
  const PetscScalar *a, *w;
  PetscInt           start, end;
  PetscReal          local[2] = {0, 0}, sum[2];

  PetscFunctionBeginUser;
  PetscCall(VecGetOwnershipRange(v, &start, &end));
  PetscCall(VecGetArrayRead(v, &a));
  PetscCall(VecGetArrayRead(m, &w));
  for (PetscInt k = start; k < end; k++) local[k % 2] += PetscRealPart(w[k - start] * a[k - start] * a[k - start]);
  PetscCall(VecRestoreArrayRead(v, &a));
  PetscCall(VecRestoreArrayRead(m, &w));
  PetscCall(MPIU_Allreduce(local, sum, 2, MPIU_REAL, MPIU_SUM, PetscObjectComm((PetscObject)v)));
  *fraction = sum[0] / (sum[0] + sum[1]);
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* Append the pairs of one pencil on the unknowns `is` to the spectrum, as full-layout modes. */
static PetscErrorCode append_pairs(NMProblem prob, IS is, Vec m, const NMPairs *pairs, PetscInt block, NMSpectrum *spec)
{
  DM da;

  PetscFunctionBeginUser;
  PetscCall(NMProblemGetDM(prob, &da));
  for (PetscInt k = 0; k < pairs->nconv; k++) {
    const PetscInt j = spec->nconv++;
    PetscCall(DMCreateGlobalVector(da, &spec->modes[j]));
    PetscCall(VecSet(spec->modes[j], 0.0));
    PetscCall(VecISCopy(spec->modes[j], is, SCATTER_FORWARD, pairs->vectors[k]));
    spec->eigenvalues[j] = pairs->values[k];
    spec->residuals[j]   = pairs->residuals[k];
    if (block >= 0) spec->blocks[j] = (NMBlock)block;
    else {
      PetscReal f = 0.0;
      PetscCall(shape_fraction(spec->modes[j], m, &f));
      spec->blocks[j] = f > 0.9 ? NM_BLOCK_SHAPE : (f < 0.1 ? NM_BLOCK_DIRECTOR : NM_BLOCK_MIXED);
    }
  }
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* The pencil on the unknowns `is` (skipped when empty), appended to the spectrum. */
static PetscErrorCode solve_block(NMProblem prob, IS is, Vec m, const NMStabilityOptions *opt, PetscInt block, NMSpectrum *spec)
{
  PetscInt size, below;
  Mat      A, B;
  NMPairs  pairs;
  Mat      hessian;

  PetscFunctionBeginUser;
  PetscCall(NMProblemGetAssembledHessianMatrix(prob, &hessian));
  PetscCall(ISGetSize(is, &size));
  if (size == 0) PetscFunctionReturn(PETSC_SUCCESS);
  PetscCall(restricted_pencil(hessian, m, is, &A, &B));
  PetscCall(lowest_pairs(A, B, opt->nev, opt->eps_prefix, &pairs, &below));
  spec->below_count += below;
  if (pairs.nconv == 0) spec->failed_blocks++;
  PetscCall(append_pairs(prob, is, m, &pairs, block, spec));
  PetscCall(pairs_destroy(&pairs));
  PetscCall(MatDestroy(&A));
  PetscCall(MatDestroy(&B));
  PetscFunctionReturn(PETSC_SUCCESS);
}

static PetscErrorCode coupling_norm(Mat H, IS isphi, IS ispsi, PetscReal *coupling, PetscReal *total)
{
  PetscInt nphi, npsi;
  Mat      C;

  PetscFunctionBeginUser;
  PetscCall(MatNorm(H, NORM_FROBENIUS, total));
  PetscCall(ISGetSize(isphi, &nphi));
  PetscCall(ISGetSize(ispsi, &npsi));
  *coupling = 0.0;
  if (nphi == 0 || npsi == 0) PetscFunctionReturn(PETSC_SUCCESS);
  PetscCall(MatCreateSubMatrix(H, isphi, ispsi, MAT_INITIAL_MATRIX, &C));
  PetscCall(MatNorm(C, NORM_FROBENIUS, coupling));
  PetscCall(MatDestroy(&C));
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* Sort the eigenpairs ascending, derive the block minima and the verdict, keep the nev lowest. */
static PetscErrorCode finish_spectrum(NMSpectrum *spec, PetscInt nev)
{
  PetscFunctionBeginUser;
  for (PetscInt a = 1; a < spec->nconv; a++)
    for (PetscInt b = a; b > 0 && spec->eigenvalues[b] < spec->eigenvalues[b - 1]; b--) {
      PetscReal t;
      NMBlock   bl;
      Vec       v;
      t = spec->eigenvalues[b], spec->eigenvalues[b] = spec->eigenvalues[b - 1], spec->eigenvalues[b - 1] = t;
      t = spec->residuals[b], spec->residuals[b] = spec->residuals[b - 1], spec->residuals[b - 1] = t;
      bl = spec->blocks[b], spec->blocks[b] = spec->blocks[b - 1], spec->blocks[b - 1] = bl;
      v = spec->modes[b], spec->modes[b] = spec->modes[b - 1], spec->modes[b - 1] = v;
    }
  spec->lambda_min = spec->lambda_min_shape = spec->lambda_min_director = NAN;
  for (PetscInt k = spec->nconv - 1; k >= 0; k--) {
    spec->lambda_min = spec->eigenvalues[k];
    if (spec->blocks[k] == NM_BLOCK_SHAPE) spec->lambda_min_shape = spec->eigenvalues[k];
    if (spec->blocks[k] == NM_BLOCK_DIRECTOR) spec->lambda_min_director = spec->eigenvalues[k];
  }
  /* A converged negative eigenvalue makes the state unstable even when lower ones were
     missed; anything else from a spectrum that did not converge decides nothing. */
  spec->converged = (PetscBool)(spec->failed_blocks == 0 && spec->below_count == 0 && spec->nconv > 0);
  if (spec->lambda_min < -spec->marginal_tol) spec->verdict = NM_UNSTABLE;
  else if (!spec->converged) spec->verdict = NM_UNKNOWN;
  else if (spec->lambda_min > spec->marginal_tol) spec->verdict = NM_STABLE;
  else spec->verdict = NM_MARGINAL;
  for (PetscInt k = nev; k < spec->nconv; k++) PetscCall(VecDestroy(&spec->modes[k]));
  spec->nconv = PetscMin(spec->nconv, nev);
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* The restriction both the spectrum and the count work on: the Hessian assembled at X,
   the mass, the free unknowns of both fields and of each, and whether the two blocks
   are decoupled (their coupling below opt->decouple_tol of the whole Hessian). The
   times: before and after the assembly. */
typedef struct {
  IS        isall, isphi, ispsi;
  Vec       m;
  PetscReal coupling;
  PetscBool decoupled;
} NMRestriction;

/* What both restrictions (index sets here, a mask in count_below_seq) are made of: the
   Hessian at X assembled into the problem's matrix (timed in t0, t1 when not NULL), the
   lumped mass m and the energy gradient G (which bound-active unknowns are fixed). The
   caller destroys m and G. */
static PetscErrorCode hessian_mass_gradient(NMProblem prob, Vec X, Mat *hessian, Vec *m, Vec *G, PetscReal *t0, PetscReal *t1)
{
  DM        da;
  PetscReal F;

  PetscFunctionBeginUser;
  PetscCall(NMProblemGetDM(prob, &da));
  if (t0) PetscCall(PetscTime(t0));
  PetscCall(NMProblemHessianAssembled(prob, X, hessian));
  if (t1) PetscCall(PetscTime(t1));
  PetscCall(DMCreateGlobalVector(da, m));
  PetscCall(NMProblemLumpedMass(prob, *m));
  PetscCall(VecDuplicate(X, G));
  PetscCall(NMProblemEnergy(prob, X, &F, *G));
  PetscFunctionReturn(PETSC_SUCCESS);
}

static PetscErrorCode restriction_create(NMProblem prob, Vec X, const NMStabilityOptions *opt, NMRestriction *r, PetscReal *t0, PetscReal *t1)
{
  PetscReal total;
  Mat       hessian;
  Vec       G;

  PetscFunctionBeginUser;
  PetscCall(hessian_mass_gradient(prob, X, &hessian, &r->m, &G, t0, t1));
  PetscCall(free_unknowns(prob, X, G, -1, &r->isall));
  PetscCall(free_unknowns(prob, X, G, 0, &r->isphi));
  PetscCall(free_unknowns(prob, X, G, 1, &r->ispsi));
  PetscCall(VecDestroy(&G));
  PetscCall(coupling_norm(hessian, r->isphi, r->ispsi, &r->coupling, &total));
  r->decoupled = (PetscBool)(r->coupling <= opt->decouple_tol * total);
  PetscFunctionReturn(PETSC_SUCCESS);
}

static PetscErrorCode restriction_destroy(NMRestriction *r)
{
  PetscFunctionBeginUser;
  PetscCall(ISDestroy(&r->isall));
  PetscCall(ISDestroy(&r->isphi));
  PetscCall(ISDestroy(&r->ispsi));
  PetscCall(VecDestroy(&r->m));
  PetscFunctionReturn(PETSC_SUCCESS);
}

/*
  NMSpectrumCompute - the lowest eigenvalues of the Hessian at X on the free unknowns.

  When the shape-director coupling block vanishes (a flat state, by the reflection
  symmetry) the two blocks are solved separately, so that the lowest eigenvalue of
  each is found; otherwise the whole pencil is solved and each mode is attributed
  to the block holding more than 90% of its mass-weighted norm (else "mixed").

  Collective. Free with NMSpectrumDestroy().

  Input:
+ prob - the problem
. X    - the state (e.g. NMFlatState())
- opt  - the settings (NMStabilityOptionsFromOptions())

  Output:
. spec - the eigenvalues ascending, their blocks and modes, lambda_min and the verdict
*/
PetscErrorCode NMSpectrumCompute(NMProblem prob, Vec X, const NMStabilityOptions *opt, NMSpectrum *spec)
{
  NMRestriction r;
  PetscReal     t0, t1, t2;

  PetscFunctionBeginUser;
  PetscCall(NMInitializePackage());
  PetscCall(PetscMemzero(spec, sizeof(*spec)));
  spec->marginal_tol = opt->marginal_tol;
  PetscCall(restriction_create(prob, X, opt, &r, &t0, &t1));
  spec->coupling_norm = r.coupling;
  spec->decoupled     = r.decoupled;
  PetscCall(PetscMalloc4(2 * opt->nev, &spec->eigenvalues, 2 * opt->nev, &spec->residuals, 2 * opt->nev, &spec->blocks, 2 * opt->nev, &spec->modes));
  if (spec->decoupled) {
    PetscCall(solve_block(prob, r.isphi, r.m, opt, NM_BLOCK_SHAPE, spec));
    if (!opt->shape_only) PetscCall(solve_block(prob, r.ispsi, r.m, opt, NM_BLOCK_DIRECTOR, spec));
  } else PetscCall(solve_block(prob, r.isall, r.m, opt, -1, spec));
  PetscCall(PetscTime(&t2));
  spec->hessian_time = t1 - t0;
  spec->eigen_time   = t2 - t1;
  PetscCall(finish_spectrum(spec, opt->nev));
  PetscCall(restriction_destroy(&r));
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* The count of one block's pencil on the unknowns `is` (0 when empty). */
static PetscErrorCode count_block(NMProblem prob, IS is, Vec m, PetscReal shift, PetscInt *count)
{
  PetscInt size;
  Mat      A, B, hessian;

  PetscFunctionBeginUser;
  *count = 0;
  PetscCall(ISGetSize(is, &size));
  if (size == 0) PetscFunctionReturn(PETSC_SUCCESS);
  PetscCall(NMProblemGetAssembledHessianMatrix(prob, &hessian));
  PetscCall(restricted_pencil(hessian, m, is, &A, &B));
  PetscCall(NMPencilCountBelow(A, B, shift, count));
  PetscCall(MatDestroy(&A));
  PetscCall(MatDestroy(&B));
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* NMSpectrumCountBelow() on one process: the restriction of restriction_create() as a
   mask, the coupling norms in one pass over the Hessian's rows, and one band of the
   restricted pencil (NMBandCreateMasked: the two blocks apart when decoupled), without
   the index sets and sub-matrices of the parallel path. */
static PetscErrorCode count_below_seq(NMProblem prob, Vec X, const NMStabilityOptions *opt, PetscReal shift, PetscInt *count)
{
  const PetscScalar *lo, *hi, *x, *g, *w;
  PetscReal          sums[2] = {0.0, 0.0}, *d; /* the squares of the whole Hessian and of its free shape-director block */
  PetscBool         *keep, decoupled;
  PetscInt           N;
  Vec                G, m, lower, upper;
  Mat                hessian;
  NMBand             band;

  PetscFunctionBeginUser;
  PetscCall(NMProblemGetBounds(prob, &lower, &upper));
  PetscCall(hessian_mass_gradient(prob, X, &hessian, &m, &G, NULL, NULL));
  PetscCall(VecGetSize(X, &N));
  PetscCall(PetscMalloc2(N + 1, &keep, N + 1, &d));
  PetscCall(VecGetArrayRead(lower, &lo));
  PetscCall(VecGetArrayRead(upper, &hi));
  PetscCall(VecGetArrayRead(X, &x));
  PetscCall(VecGetArrayRead(G, &g));
  PetscCall(VecGetArrayRead(m, &w));
  for (PetscInt k = 0; k < N; k++) {
    keep[k] = unknown_free(PetscRealPart(lo[k]), PetscRealPart(hi[k]), PetscRealPart(x[k]), PetscRealPart(g[k]));
    d[k]    = shift * PetscRealPart(w[k]);
  }
  PetscCall(VecRestoreArrayRead(lower, &lo));
  PetscCall(VecRestoreArrayRead(upper, &hi));
  PetscCall(VecRestoreArrayRead(X, &x));
  PetscCall(VecRestoreArrayRead(G, &g));
  PetscCall(VecRestoreArrayRead(m, &w));
  for (PetscInt i = 0; i < N; i++) { /* coupling_norm(): H(free phi, free psi) against H */
    PetscInt           ncols;
    const PetscInt    *cols;
    const PetscScalar *vals;
    PetscCall(MatGetRow(hessian, i, &ncols, &cols, &vals));
    for (PetscInt k = 0; k < ncols; k++) {
      const PetscReal v2 = PetscRealPart(vals[k] * PetscConj(vals[k]));
      sums[0] += v2;
      if (i % 2 == 0 && cols[k] % 2 == 1 && keep[i] && keep[cols[k]]) sums[1] += v2;
    }
    PetscCall(MatRestoreRow(hessian, i, &ncols, &cols, &vals));
  }
  decoupled = (PetscBool)(PetscSqrtReal(sums[1]) <= opt->decouple_tol * PetscSqrtReal(sums[0]));
  if (decoupled && opt->shape_only)
    for (PetscInt k = 1; k < N; k += 2) keep[k] = PETSC_FALSE;
  PetscCall(NMBandCreateMasked(hessian, keep, decoupled, d, &band));
  PetscCall(NMBandFactor(band, PETSC_FALSE, NULL, count, NULL));
  PetscCall(NMBandDestroy(&band));
  PetscCall(PetscFree2(keep, d));
  PetscCall(VecDestroy(&G));
  PetscCall(VecDestroy(&m));
  PetscFunctionReturn(PETSC_SUCCESS);
}

/*
  NMSpectrumCountBelow - the number of eigenvalues below `shift` of the pencils that
  NMSpectrumCompute() solves at X (the same free unknowns, mass and split into
  blocks, opt->shape_only included), by Sylvester's count (NMPencilCountBelow): no
  eigen-solve. With shift = -opt->marginal_tol, the count is positive exactly when
  the spectrum's verdict is "unstable" (its lambda_min < -marginal_tol), up to the
  rounding of the two methods; unlike the spectrum it cannot fail to converge.

  Collective.
*/
PetscErrorCode NMSpectrumCountBelow(NMProblem prob, Vec X, const NMStabilityOptions *opt, PetscReal shift, PetscInt *count)
{
  NMRestriction r;
  PetscReal     t0, t1;
  PetscInt      c;
  PetscMPIInt   size;
  MPI_Comm      comm;

  PetscFunctionBeginUser;
  PetscCall(NMInitializePackage());
  PetscCall(NMProblemGetComm(prob, &comm));
  PetscCallMPI(MPI_Comm_size(comm, &size));
  if (size == 1) {
    PetscCall(count_below_seq(prob, X, opt, shift, count));
    PetscFunctionReturn(PETSC_SUCCESS);
  }
  PetscCall(restriction_create(prob, X, opt, &r, &t0, &t1));
  *count = 0;
  if (r.decoupled) {
    PetscCall(count_block(prob, r.isphi, r.m, shift, &c));
    *count += c;
    if (!opt->shape_only) {
      PetscCall(count_block(prob, r.ispsi, r.m, shift, &c));
      *count += c;
    }
  } else {
    PetscCall(count_block(prob, r.isall, r.m, shift, &c));
    *count += c;
  }
  PetscCall(restriction_destroy(&r));
  PetscFunctionReturn(PETSC_SUCCESS);
}

/*
  NMSpectrumDestroy - free the eigenvalues and modes of a spectrum.

  Collective.

  Input:
. spec - the spectrum of NMSpectrumCompute()
*/
PetscErrorCode NMSpectrumDestroy(NMSpectrum *spec)
{
  PetscFunctionBeginUser;
  for (PetscInt k = 0; k < spec->nconv; k++) PetscCall(VecDestroy(&spec->modes[k]));
  PetscCall(PetscFree4(spec->eigenvalues, spec->residuals, spec->blocks, spec->modes));
  PetscFunctionReturn(PETSC_SUCCESS);
}

/*
  NMSpectrumFreeUnknowns - the free unknowns at X of one field (0 phi, 1 psi) or both
  (-1), as NMSpectrumCompute() takes them: not fixed, not on an active bound.

  Collective.
*/
PetscErrorCode NMSpectrumFreeUnknowns(NMProblem prob, Vec X, PetscInt field, IS *is)
{
  Vec       G;
  PetscReal F;

  PetscFunctionBeginUser;
  PetscCall(VecDuplicate(X, &G));
  PetscCall(NMProblemEnergy(prob, X, &F, G));
  PetscCall(free_unknowns(prob, X, G, field, is));
  PetscCall(VecDestroy(&G));
  PetscFunctionReturn(PETSC_SUCCESS);
}

/*
  NMPencilLowest - the lowest nev eigenpairs of (H, diag(m)) restricted to the unknowns
  `is`, by the solve of NMSpectrumCompute() (shift-and-invert, Sylvester check and the
  retargeting below it), for the mode spectra of modes.c.

  Collective. The caller frees values with PetscFree() and each vector (in the
  restricted space) with VecDestroy() and the array with PetscFree().

  Output:
+ nconv   - eigenpairs found (0: SLEPc converged none)
. values  - their eigenvalues
. vectors - their eigenvectors
- below   - eigenvalues missed below the lowest found (0 when none)
*/
PetscErrorCode NMPencilLowest(Mat H, Vec m, IS is, PetscInt nev, const char *prefix, PetscInt *nconv, PetscReal **values, Vec **vectors, PetscInt *below)
{
  Mat     A, B;
  NMPairs pairs;

  PetscFunctionBeginUser;
  PetscCall(restricted_pencil(H, m, is, &A, &B));
  PetscCall(lowest_pairs(A, B, nev, prefix, &pairs, below));
  *nconv = pairs.nconv;
  PetscCall(PetscMalloc1(pairs.nconv, values));
  PetscCall(PetscMalloc1(pairs.nconv, vectors));
  for (PetscInt k = 0; k < pairs.nconv; k++) {
    (*values)[k]  = pairs.values[k];
    (*vectors)[k] = pairs.vectors[k];
  }
  pairs.nconv = 0; /* the vectors are the caller's now */
  PetscCall(pairs_destroy(&pairs));
  PetscCall(MatDestroy(&A));
  PetscCall(MatDestroy(&B));
  PetscFunctionReturn(PETSC_SUCCESS);
}
