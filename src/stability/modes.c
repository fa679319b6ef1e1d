/* The spectrum of every angular mode m of the flat state (issue 13, phase 1) or of a
   solved axisymmetric state (phase 2: the state's fields at each Gauss point, shape and
   director in one mixed block where they couple): per m the
   Hessian of the energy in the amplitudes of a perturbation cos(m theta), sin(m theta)
   of the height and of the director angle, from the two-dimensional density
   (nm_mode_hessian, src/model/density2d.c), on the radial grid; solved with the pencil
   solve of spectrum.c (NMPencilLowest). docs/stability.md, "Non-axisymmetric modes".

   m = 0: the unknowns and mass of NMSpectrumCompute() (P1 tangent angle and phase, lumped
   2 pi dt), the Hessian from nm_density2d_axisymmetric() and the projected cap: today's
   spectrum, computed from the 2-D density.
   m >= 1: h = r U(t) cos(m theta) (+ sin), Hermite cubic U on the log grid with nodal
   unknowns (U, S = U + U_t = h_r), P1 director angle B; lumped mass of
   int int |grad h|^2 dt dtheta = pi int (S^2 + m^2 U^2) dt and pi int B^2 dt (on a
   solved state too: the flat metric's mass, so the inertia is the state's and the
   eigenvalues are those of this mass). */
#include <errno.h>
#include <slepceps.h>

#include "nemamorph/private/optionstable.h"
#include "nemamorph/private/problemimpl.h"
#include "nemamorph/private/stabilityimpl.h"
#include "nemamorph/private/sysimpl.h"

const char *const NMCoreModels[] = {"projected", "intrinsic", "NMCoreModel", "NM_CORE_", NULL};

/* the largest m of -stability_modes */
#define NM_MODE_MAX 1000

static PetscErrorCode parse_int(MPI_Comm comm, const char *item, PetscInt *value)
{
  char *end;
  long  v;

  PetscFunctionBeginUser;
  errno = 0;
  v     = strtol(item, &end, 10);
  PetscCheck(item[0] && !*end && errno == 0, comm, PETSC_ERR_USER_INPUT, "Option -stability_modes: '%s' is not an integer (a list like 0,1,2 or 0:8)", item);
  PetscCheck(v >= 0 && v <= NM_MODE_MAX, comm, PETSC_ERR_USER_INPUT, "Option -stability_modes: m = %ld is out of range [0, %d]", v, NM_MODE_MAX);
  *value = (PetscInt)v;
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* "0,1,2", "0:8", "0,2:4": the modes in the order given, each once */
static PetscErrorCode parse_modes(MPI_Comm comm, const char *text, PetscInt *n, PetscInt **modes)
{
  char     buf[1024], *save = NULL;
  PetscInt count = 0, *list;

  PetscFunctionBeginUser;
  PetscCheck(text[0], comm, PETSC_ERR_USER_INPUT, "Option -stability_modes needs a list of angular modes, e.g. 0,1,2 or 0:8");
  PetscCall(PetscStrncpy(buf, text, sizeof(buf)));
  PetscCall(PetscMalloc1(NM_MODE_MAX + 1, &list));
  for (char *item = strtok_r(buf, ",", &save); item; item = strtok_r(NULL, ",", &save)) {
    char    *colon = strchr(item, ':');
    PetscInt a, b;
    if (colon) {
      *colon = '\0';
      PetscCall(parse_int(comm, item, &a));
      PetscCall(parse_int(comm, colon + 1, &b));
      PetscCheck(a <= b, comm, PETSC_ERR_USER_INPUT, "Option -stability_modes: the range %" PetscInt_FMT ":%" PetscInt_FMT " is empty", a, b);
    } else {
      PetscCall(parse_int(comm, item, &a));
      b = a;
    }
    for (PetscInt m = a; m <= b; m++) {
      for (PetscInt k = 0; k < count; k++) PetscCheck(list[k] != m, comm, PETSC_ERR_USER_INPUT, "Option -stability_modes: m = %" PetscInt_FMT " is listed twice", m);
      list[count++] = m;
    }
  }
  PetscCheck(count > 0, comm, PETSC_ERR_USER_INPUT, "Option -stability_modes needs a list of angular modes, e.g. 0,1,2 or 0:8 (got '%s')", text);
  *n     = count;
  *modes = list;
  PetscFunctionReturn(PETSC_SUCCESS);
}

/*
  NMModesFromOptions - -stability_modes (default 0) and -core_model (default projected).

  Collective.

  Output:
+ set    - whether -stability_modes was given
. nmodes - the number of modes
. modes  - the modes (free with PetscFree())
- core   - the core model
*/
PetscErrorCode NMModesFromOptions(MPI_Comm comm, PetscBool *set, PetscInt *nmodes, PetscInt **modes, NMCoreModel *core)
{
  char        text[1024] = "0";
  const char *help;

  PetscFunctionBeginUser;
  *core = NM_CORE_PROJECTED;
  PetscOptionsBegin(comm, NULL, "nemamorph angular modes", "");
  PetscCall(NMOptionHelp("-stability_modes", &help));
  PetscCall(PetscOptionsString("-stability_modes", help, "", text, text, sizeof(text), set));
  PetscCall(NMOptionHelp("-core_model", &help));
  PetscCall(PetscOptionsEnum("-core_model", help, "", NMCoreModels, (PetscEnum)*core, (PetscEnum *)core, NULL));
  PetscOptionsEnd();
  PetscCall(parse_modes(comm, text, nmodes, modes));
  if (*set) {
    NMProblemType gauge;
    PetscBool     monge;
    PetscCall(NMGaugeFromOptions(&gauge));
    PetscCall(PetscStrcmp(gauge, NMPROBLEMMONGE, &monge));
    PetscCheck(monge, comm, PETSC_ERR_USER_INPUT, "Option -stability_modes: the angular modes are implemented in the Monge gauge only (got -gauge %s)", gauge);
  }
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* ---------------------------------------------------------------- blocks and verdicts */

static NMVerdict block_verdict(PetscInt nconv, const PetscReal *values, PetscBool converged, PetscReal tol)
{
  if (nconv > 0 && values[0] < -tol) return NM_UNSTABLE;
  if (!converged) return NM_UNKNOWN;
  return values[0] > tol ? NM_STABLE : NM_MARGINAL;
}

static int cmp_real(const void *a, const void *b)
{
  const PetscReal x = *(const PetscReal *)a, y = *(const PetscReal *)b;
  return (x > y) - (x < y);
}

/* (x^T M v)^2 / ((x^T M x)(v^T M v)) */
static PetscErrorCode mass_overlap(Vec x, Vec v, Vec msub, PetscReal *overlap)
{
  Vec         mx;
  PetscScalar xv, xx, vv;

  PetscFunctionBeginUser;
  PetscCall(VecDuplicate(x, &mx));
  PetscCall(VecPointwiseMult(mx, msub, x));
  PetscCall(VecDot(mx, v, &xv));
  PetscCall(VecDot(mx, x, &xx));
  PetscCall(VecPointwiseMult(mx, msub, v));
  PetscCall(VecDot(mx, v, &vv));
  PetscCall(VecDestroy(&mx));
  *overlap = PetscRealPart(xv * xv / (xx * vv));
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* A rigid motion v (full layout, zero off `is`) is a zero mode of the pencil when its
   Rayleigh quotient is zero to rounding: below 1000 eps max_i H_ii / m_i. */
static PetscErrorCode is_zero_mode(Mat H, Vec mass, Vec v, PetscBool *zero)
{
  Vec         Hv, d;
  PetscScalar vHv, vMv;
  PetscReal   scale;

  PetscFunctionBeginUser;
  PetscCall(VecDuplicate(v, &Hv));
  PetscCall(VecDuplicate(v, &d));
  PetscCall(MatMult(H, v, Hv));
  PetscCall(VecDot(v, Hv, &vHv));
  PetscCall(VecPointwiseMult(Hv, mass, v));
  PetscCall(VecDot(Hv, v, &vMv));
  PetscCall(MatGetDiagonal(H, d));
  PetscCall(VecPointwiseDivide(d, d, mass));
  PetscCall(VecNorm(d, NORM_INFINITY, &scale));
  PetscCall(VecDestroy(&Hv));
  PetscCall(VecDestroy(&d));
  *zero = (PetscBool)(PetscAbsScalar(vHv / vMv) <= 1e3 * PETSC_MACHINE_EPSILON * scale);
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* Solve the pencil (H, diag(mass)) on `is` for one block and fill it. `rigid` (may be
   NULL): a rigid motion allowed by the boundary conditions, full layout; when it is a
   zero mode, one more pair is computed and the pair along it removed. With `paired`
   (the cos and sin parts solved together) 2 nev pairs are computed and each double
   eigenvalue kept once. */
static PetscErrorCode solve_mode_block(Mat H, Vec mass, IS is, Vec rigid, PetscInt nev, PetscBool paired, PetscReal tol, const char *eps_prefix, NMModeBlock *blk)
{
  PetscInt   nconv, below, nzero = 0, want, count = 0;
  PetscReal *values;
  Vec       *vectors, rsub = NULL, msub = NULL;
  PetscBool  zero = PETSC_FALSE;

  PetscFunctionBeginUser;
  if (rigid) PetscCall(is_zero_mode(H, mass, rigid, &zero));
  nzero = zero ? 1 : 0;
  want  = (paired ? 2 * nev : nev) + nzero;
  PetscCall(NMPencilLowest(H, mass, is, want, eps_prefix, &nconv, &values, &vectors, &below));
  PetscCall(PetscMalloc1(nconv + 1, &blk->eigenvalues));
  if (zero) {
    PetscCall(VecGetSubVector(rigid, is, &rsub));
    PetscCall(VecGetSubVector(mass, is, &msub));
  }
  for (PetscInt k = 0; k < nconv; k++) {
    PetscReal overlap = 0.0;
    if (zero && blk->zero_modes < nzero) PetscCall(mass_overlap(vectors[k], rsub, msub, &overlap));
    if (overlap > 0.5) blk->zero_modes++;
    else blk->eigenvalues[count++] = values[k];
    PetscCall(VecDestroy(&vectors[k]));
  }
  if (zero) {
    PetscCall(VecRestoreSubVector(rigid, is, &rsub));
    PetscCall(VecRestoreSubVector(mass, is, &msub));
  }
  qsort(blk->eigenvalues, (size_t)count, sizeof(PetscReal), cmp_real);
  blk->multiplicity = paired ? 2 : 1;
  if (paired) {
    /* the cos and sin copies: every eigenvalue is double (the rotation by pi/(2m) maps
       one copy to the other), but the Krylov solve may return one copy of a pair or both:
       keep each value once */
    PetscInt unique = 0;
    for (PetscInt k = 0; k < count; k++)
      if (unique == 0 || PetscAbsReal(blk->eigenvalues[k] - blk->eigenvalues[unique - 1]) > 1e-7 * PetscMax(1.0, PetscAbsReal(blk->eigenvalues[k]))) blk->eigenvalues[unique++] = blk->eigenvalues[k];
    count = unique;
  }
  blk->nconv       = PetscMin(count, nev);
  blk->below_count = below;
  /* a zero mode expected but not found among the pairs: it was not removed, say so */
  blk->converged = (PetscBool)(nconv > 0 && below == 0 && blk->zero_modes == nzero);
  blk->verdict   = block_verdict(blk->nconv, blk->eigenvalues, blk->converged, tol);
  PetscCall(PetscFree(values));
  PetscCall(PetscFree(vectors));
  PetscFunctionReturn(PETSC_SUCCESS);
}

static PetscErrorCode block_norm(Mat H, IS a, IS b, PetscReal *norm)
{
  PetscInt na, nb;
  Mat      C;

  PetscFunctionBeginUser;
  *norm = 0.0;
  PetscCall(ISGetSize(a, &na));
  PetscCall(ISGetSize(b, &nb));
  if (na == 0 || nb == 0) PetscFunctionReturn(PETSC_SUCCESS);
  PetscCall(MatCreateSubMatrix(H, a, b, MAT_INITIAL_MATRIX, &C));
  PetscCall(MatNorm(C, NORM_FROBENIUS, norm));
  PetscCall(MatDestroy(&C));
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* ---------------------------------------------------------------- the core */

/* The state's nematic energy per unit t and theta at the core, r^2 f sqrt(g) at
   r = Delta without the tension, for the intrinsic core: on the flat state
   k1 cos^2 psi + k3 sin^2 psi. x: the state's nodes (local array). */
static PetscReal core_nematic(NMProblem prob, const NMNode *x)
{
  const PetscReal width      = prob->x[1] - prob->x[0];
  const NMMetric  met        = NMProblemElementMetric_Monge(prob, 0, 0.0);
  const PetscReal u[NM_NARG] = {PetscRealPart(x[0].phi), PetscRealPart(x[1].phi - x[0].phi) / width, PetscRealPart(x[0].psi), PetscRealPart(x[1].psi - x[0].psi) / width};
  NMModuli        no_tension = prob->params.moduli;

  no_tension.sigma = 0.0;
  return nm_density2d_axisymmetric(&no_tension, met, u, NULL, NULL) * met.r / met.drdx;
}

/* The core's Hessian of mode m >= 1 in (U, U_t): the projected cap (linearized about the
   disc r < Delta), and with the intrinsic core the ring the annulus gains. */
static void core_hessian(NMProblem prob, const NMNode *x, NMCoreModel core, PetscInt m, PetscReal C[4])
{
  nm_mode_core_hessian(&prob->params.moduli, prob->params.core_radius, (int)m, C);
  if (core == NM_CORE_INTRINSIC) {
    PetscReal Ci[4];
    nm_mode_core_intrinsic_hessian(prob->params.core_radius, (int)m, core_nematic(prob, x), Ci);
    for (int k = 0; k < 4; k++) C[k] += Ci[k];
  }
}

/* The core's second derivative at m = 0 in phi0 = phi(Delta): model.md's cap at the
   state's phi0 (today's), with the intrinsic core the ring along phi0 = U + U_t. On the
   flat state the cap's is nm_mode_core_hessian()'s at m = 0. */
static PetscReal core_hessian_m0(NMProblem prob, const NMNode *x, NMCoreModel core)
{
  PetscReal d2, Ci[4];

  (void)nm_core_energy(&prob->params.moduli, prob->params.core_radius, PetscRealPart(x[0].phi), NULL, &d2);
  if (core != NM_CORE_INTRINSIC) return d2;
  nm_mode_core_intrinsic_hessian(prob->params.core_radius, 0, core_nematic(prob, x), Ci);
  return d2 + Ci[3];
}

/* ---------------------------------------------------------------- m = 0 */

/* The Hessian at the axisymmetric state x (local array) from the 2-D density, in the
   problem's layout and quadrature, with the core at node 0. */
static PetscErrorCode assemble_m0(NMProblem prob, const NMNode *x, NMCoreModel core_model, Mat H)
{
  const NMElement  *elem = &((NMProblem_Monge *)prob->data)->elem; /* P1 (NMModeSpectrumCompute checks) */
  const NMQuadRule *rule = &elem->rule;
  const NMModuli   *mod  = &prob->params.moduli;
  PetscInt          xs, xm;

  PetscFunctionBeginUser;
  PetscCall(MatZeroEntries(H));
  PetscCall(DMDAGetCorners(prob->da, &xs, NULL, NULL, &xm, NULL, NULL));
  for (PetscInt i = xs; i < PetscMin(xs + xm, prob->params.n); i++) {
    const PetscReal width = prob->x[i + 1] - prob->x[i];
    PetscReal       E[16] = {0};
    MatStencil      nodes[2];
    for (PetscInt q = 0; q < rule->npoints; q++) {
      const PetscReal xi = rule->xi[q], w = 2.0 * PETSC_PI * width * rule->w[q];
      const NMMetric  met = NMProblemElementMetric_Monge(prob, i, xi);
      PetscReal       u[NM_NARG], hess[16], A[NM_NARG][4] = {{0}};
      NMElementArguments(elem, elem->shape[q], elem->dshape[q], width, &x[i], u);
      (void)nm_density2d_axisymmetric(mod, met, u, NULL, hess);
      /* element unknowns (phi_i, psi_i, phi_i+1, psi_i+1) to (phi, phi_x, psi, psi_x) */
      A[NM_ARG_PHI][0] = 1.0 - xi, A[NM_ARG_PHI][2] = xi;
      A[NM_ARG_DPHI][0] = -1.0 / width, A[NM_ARG_DPHI][2] = 1.0 / width;
      A[NM_ARG_PSI][1] = 1.0 - xi, A[NM_ARG_PSI][3] = xi;
      A[NM_ARG_DPSI][1] = -1.0 / width, A[NM_ARG_DPSI][3] = 1.0 / width;
      for (int a = 0; a < 4; a++)
        for (int b = 0; b < 4; b++)
          for (int k = 0; k < NM_NARG; k++)
            for (int l = 0; l < NM_NARG; l++) E[a * 4 + b] += w * A[k][a] * hess[k * NM_NARG + l] * A[l][b];
    }
    nodes[0].i = i;
    nodes[1].i = i + 1;
    PetscCall(MatSetValuesBlockedStencil(H, 2, nodes, 2, nodes, E, ADD_VALUES));
  }
  if (xs == 0) {
    const PetscReal C0   = core_hessian_m0(prob, x, core_model);
    MatStencil      core = {0};
    PetscCall(MatSetValuesStencil(H, 1, &core, 1, &core, &C0, ADD_VALUES));
  }
  PetscCall(MatAssemblyBegin(H, MAT_FINAL_ASSEMBLY));
  PetscCall(MatAssemblyEnd(H, MAT_FINAL_ASSEMBLY));
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* m = 0: today's unknowns, mass and blocks. On a solved state shape and director couple:
   when their block does not vanish, one mixed block of both. */
static PetscErrorCode mode_zero(NMProblem prob, Vec X, const NMNode *x, PetscBool solved, const NMStabilityOptions *opt, NMCoreModel core, NMModeBlock blk[2], PetscInt *nblk)
{
  const NMParams *params = &prob->params;
  Mat             H;
  Vec             mass, rigid = NULL;
  IS              isphi, ispsi, isall;
  PetscInt        nphi, npsi, npsi_all;
  PetscReal       total, sd;

  PetscFunctionBeginUser;
  PetscCall(MatDuplicate(prob->hessian, MAT_DO_NOT_COPY_VALUES, &H));
  PetscCall(assemble_m0(prob, x, core, H));
  PetscCall(DMCreateGlobalVector(prob->da, &mass));
  PetscCall(NMProblemLumpedMass(prob, mass));
  PetscCall(NMSpectrumFreeUnknowns(prob, X, 0, &isphi));
  PetscCall(NMSpectrumFreeUnknowns(prob, X, 1, &ispsi));
  PetscCall(ISGetSize(isphi, &nphi));
  PetscCall(ISGetSize(ispsi, &npsi));
  PetscCall(MatNorm(H, NORM_FROBENIUS, &total));
  PetscCall(block_norm(H, isphi, ispsi, &sd));
  npsi_all = params->n + 1;
  *nblk    = 0;
  /* the uniform rotation of the director: a rigid motion when every phase is free */
  if (npsi > 0 && npsi == npsi_all) {
    PetscCall(VecDuplicate(X, &rigid));
    PetscCall(VecSet(rigid, 0.0));
    PetscCall(VecStrideSet(rigid, 1, 1.0));
  }
  if (solved && sd > opt->decouple_tol * total) {
    PetscCall(NMSpectrumFreeUnknowns(prob, X, -1, &isall)); /* both fields */
    blk[*nblk].m        = 0;
    blk[*nblk].block    = NM_BLOCK_MIXED;
    blk[*nblk].coupling = sd / total;
    PetscCall(solve_mode_block(H, mass, isall, rigid, opt->nev, PETSC_FALSE, opt->marginal_tol, opt->eps_prefix, &blk[(*nblk)++]));
    PetscCall(ISDestroy(&isall));
  } else {
    if (nphi > 0) {
      blk[*nblk].m        = 0;
      blk[*nblk].block    = NM_BLOCK_SHAPE;
      blk[*nblk].coupling = sd / total;
      PetscCall(solve_mode_block(H, mass, isphi, NULL, opt->nev, PETSC_FALSE, opt->marginal_tol, opt->eps_prefix, &blk[(*nblk)++]));
    }
    if (npsi > 0) {
      blk[*nblk].m        = 0;
      blk[*nblk].block    = NM_BLOCK_DIRECTOR;
      blk[*nblk].coupling = sd / total;
      PetscCall(solve_mode_block(H, mass, ispsi, rigid, opt->nev, PETSC_FALSE, opt->marginal_tol, opt->eps_prefix, &blk[(*nblk)++]));
    }
  }
  PetscCall(VecDestroy(&rigid));
  PetscCall(ISDestroy(&isphi));
  PetscCall(ISDestroy(&ispsi));
  PetscCall(VecDestroy(&mass));
  PetscCall(MatDestroy(&H));
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* ---------------------------------------------------------------- m >= 1 */

/* node dofs: U and S = U + U_t of the cos and sin parts, then B of the cos and sin parts */
enum { DOF_UC, DOF_SC, DOF_US, DOF_SS, DOF_BC, DOF_BS, NDOF };
#define NCELL (2 * NDOF)

/* four-point Gauss-Legendre on [0, 1]: exact for the degree-6 products of the Hermite cubics */
static const PetscReal gauss4_xi[4] = {0.5 - 0.5 * 0.8611363115940526, 0.5 - 0.5 * 0.3399810435848563, 0.5 + 0.5 * 0.3399810435848563, 0.5 + 0.5 * 0.8611363115940526};
static const PetscReal gauss4_w[4]  = {0.5 * 0.3478548451374538, 0.5 * 0.6521451548625461, 0.5 * 0.6521451548625461, 0.5 * 0.3478548451374538};

/* The map from the 12 cell unknowns to the 10 amplitudes at xi of a cell of width h. */
static void cell_map_m(PetscReal xi, PetscReal h, PetscReal Bm[NM_MODE_NZ][NCELL])
{
  /* Hermite cubics and their first two derivatives in xi */
  const PetscReal Hb[3][4] = {{1 - 3 * xi * xi + 2 * xi * xi * xi, xi - 2 * xi * xi + xi * xi * xi, 3 * xi * xi - 2 * xi * xi * xi, -xi * xi + xi * xi * xi},
                              {-6 * xi + 6 * xi * xi, 1 - 4 * xi + 3 * xi * xi, 6 * xi - 6 * xi * xi, -2 * xi + 3 * xi * xi},
                              {-6 + 12 * xi, -4 + 6 * xi, 6 - 12 * xi, -2 + 6 * xi}};
  PetscMemzero(Bm, sizeof(PetscReal) * NM_MODE_NZ * NCELL);
  for (int part = 0; part < 2; part++) { /* cos, sin */
    const int zU = part ? NM_MODE_US : NM_MODE_UC, dU = part ? DOF_US : DOF_UC, dS = part ? DOF_SS : DOF_SC;
    const int zB = part ? NM_MODE_BS : NM_MODE_BC, dB = part ? DOF_BS : DOF_BC;
    for (int d = 0; d < 3; d++) {
      const PetscReal f = PetscPowReal(h, -d);
      /* U = H0 U_i + h H1 (S_i - U_i) + H2 U_i+1 + h H3 (S_i+1 - U_i+1) */
      Bm[zU + d][dU]        = f * (Hb[d][0] - h * Hb[d][1]);
      Bm[zU + d][dS]        = f * h * Hb[d][1];
      Bm[zU + d][NDOF + dU] = f * (Hb[d][2] - h * Hb[d][3]);
      Bm[zU + d][NDOF + dS] = f * h * Hb[d][3];
    }
    Bm[zB][dB]            = 1.0 - xi;
    Bm[zB][NDOF + dB]     = xi;
    Bm[zB + 1][dB]        = -1.0 / h;
    Bm[zB + 1][NDOF + dB] = 1.0 / h;
  }
}

/* The state's (phi, phi_t, psi, psi_t) at xi of cell i of the log grid (x = t): P1 nodes. */
static void state_at(NMProblem prob, const NMNode *x, PetscInt i, PetscReal xi, PetscReal base[NM_NARG])
{
  const PetscReal h = prob->x[i + 1] - prob->x[i];
  base[NM_ARG_PHI]  = PetscRealPart((1.0 - xi) * x[i].phi + xi * x[i + 1].phi);
  base[NM_ARG_DPHI] = PetscRealPart(x[i + 1].phi - x[i].phi) / h;
  base[NM_ARG_PSI]  = PetscRealPart((1.0 - xi) * x[i].psi + xi * x[i + 1].psi);
  base[NM_ARG_DPSI] = PetscRealPart(x[i + 1].psi - x[i].psi) / h;
}

/* The Hessian and the lumped mass of mode m >= 1 about the state x (local array). On the
   flat state (solved false) the local fields do not depend on r (h_r, h_theta/r and their
   r d/dr, d/dtheta; chi and its) and the density's only r is the tension's sigma r^2: the
   mode Hessian at r is K0 + sigma r^2 Ks, two evaluations per m. On a solved state the
   fields are the state's at each Gauss point (state_at), one evaluation per point. */
static PetscErrorCode assemble_m(NMProblem prob, const NMNode *x, PetscBool solved, PetscInt m, NMCoreModel core, DM dm, Mat H, Vec mass)
{
  const NMParams *params        = &prob->params;
  const PetscReal base[NM_NARG] = {0.0, 0.0, params->phase, 0.0};
  PetscInt        xs, xm;
  PetscScalar    *w;
  NMModuli        bare = params->moduli, tension = {0, 1.0, 0, 0, 0};
  PetscReal       K0[NM_MODE_NZ * NM_MODE_NZ], Ks[NM_MODE_NZ * NM_MODE_NZ];

  PetscFunctionBeginUser;
  bare.sigma = 0.0;
  if (!solved) {
    nm_mode_hessian(&bare, 1.0, base, (int)m, K0);
    nm_mode_hessian(&tension, 1.0, base, (int)m, Ks);
  }
  PetscCall(MatZeroEntries(H));
  PetscCall(DMDAGetCorners(dm, &xs, NULL, NULL, &xm, NULL, NULL));
  for (PetscInt i = xs; i < PetscMin(xs + xm, params->n); i++) {
    const PetscReal h                = prob->x[i + 1] - prob->x[i];
    PetscReal       E[NCELL * NCELL] = {0};
    MatStencil      nodes[2];
    for (int q = 0; q < 4; q++) {
      const PetscReal r = PetscExpReal(prob->x[i] + gauss4_xi[q] * h);
      PetscReal       K[NM_MODE_NZ * NM_MODE_NZ], Bm[NM_MODE_NZ][NCELL], KB[NM_MODE_NZ][NCELL];
      if (solved) {
        PetscReal local[NM_NARG];
        state_at(prob, x, i, gauss4_xi[q], local);
        nm_mode_hessian(&params->moduli, r, local, (int)m, K);
      } else
        for (int k = 0; k < NM_MODE_NZ * NM_MODE_NZ; k++) K[k] = K0[k] + params->moduli.sigma * r * r * Ks[k];
      cell_map_m(gauss4_xi[q], h, Bm);
      for (int k = 0; k < NM_MODE_NZ; k++)
        for (int b = 0; b < NCELL; b++) {
          KB[k][b] = 0.0;
          for (int l = 0; l < NM_MODE_NZ; l++) KB[k][b] += K[k * NM_MODE_NZ + l] * Bm[l][b];
        }
      for (int a = 0; a < NCELL; a++)
        for (int b = 0; b < NCELL; b++)
          for (int k = 0; k < NM_MODE_NZ; k++) E[a * NCELL + b] += h * gauss4_w[q] * Bm[k][a] * KB[k][b];
    }
    nodes[0].i = i;
    nodes[1].i = i + 1;
    PetscCall(MatSetValuesBlockedStencil(H, 2, nodes, 2, nodes, E, ADD_VALUES));
  }
  if (xs == 0) { /* the core cap, in (U, U_t) = (U, S - U) of each part */
    PetscReal C[4], Cs[4];
    core_hessian(prob, x, core, m, C);
    /* T = [[1, 0], [-1, 1]] maps (U, S) to (U, U_t); Cs = T^T C T */
    Cs[0] = C[0] - C[1] - C[2] + C[3];
    Cs[1] = C[1] - C[3];
    Cs[2] = C[2] - C[3];
    Cs[3] = C[3];
    for (int part = 0; part < 2; part++) {
      MatStencil rc[2] = {{0}, {0}};
      rc[0].c          = part ? DOF_US : DOF_UC;
      rc[1].c          = part ? DOF_SS : DOF_SC;
      PetscCall(MatSetValuesStencil(H, 2, rc, 2, rc, Cs, ADD_VALUES));
    }
  }
  PetscCall(MatAssemblyBegin(H, MAT_FINAL_ASSEMBLY));
  PetscCall(MatAssemblyEnd(H, MAT_FINAL_ASSEMBLY));
  /* lumped mass: half of each neighbouring cell, pi (S^2 + m^2 U^2) and pi B^2 */
  PetscCall(DMDAVecGetArray(dm, mass, &w));
  for (PetscInt i = xs; i < xs + xm; i++) {
    PetscReal half = 0.0;
    if (i > 0) half += 0.5 * (prob->x[i] - prob->x[i - 1]);
    if (i < params->n) half += 0.5 * (prob->x[i + 1] - prob->x[i]);
    PetscScalar *node = &w[i * NDOF];
    node[DOF_UC] = node[DOF_US] = PETSC_PI * half * (PetscReal)(m * m);
    node[DOF_SC] = node[DOF_SS] = node[DOF_BC] = node[DOF_BS] = PETSC_PI * half;
  }
  PetscCall(DMDAVecRestoreArray(dm, mass, &w));
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* The DMDA of mode m >= 1 (NDOF per node), its Hessian about the state x and its mass. */
static PetscErrorCode create_mode_system(NMProblem prob, const NMNode *x, PetscBool solved, PetscInt m, NMCoreModel core, DM *dm, Mat *H, Vec *mass)
{
  PetscFunctionBeginUser;
  PetscCall(DMDACreate1d(prob->comm, DM_BOUNDARY_NONE, prob->params.n + 1, NDOF, 1, NULL, dm));
  PetscCall(DMSetUp(*dm));
  PetscCall(DMCreateMatrix(*dm, H));
  PetscCall(DMCreateGlobalVector(*dm, mass));
  PetscCall(assemble_m(prob, x, solved, m, core, *dm, *H, *mass));
  PetscFunctionReturn(PETSC_SUCCESS);
}

/*
  NMModeHessian - the Hessian of mode m >= 1 (all nodes, no boundary condition applied;
  the core at node 0 included) and its lumped mass, about the axisymmetric state X (NULL:
  the flat state), on a DMDA with six unknowns per node: Uc, Sc, Us, Ss (the height's
  U and S = U + U_t of the cos and sin parts), Bc, Bs (the director angle's). For tests.

  Collective. The caller destroys dm, H and mass.
*/
PetscErrorCode NMModeHessian(NMProblem prob, Vec X, PetscInt m, NMCoreModel core, DM *dm, Mat *H, Vec *mass)
{
  Vec           Xg, Xl;
  const NMNode *x;

  PetscFunctionBeginUser;
  PetscCheck(m >= 1 && prob->params.grid == NM_GRID_LOG && prob->fe_order == 1, prob->comm, PETSC_ERR_SUP, "NMModeHessian: m >= 1 on -grid log with -fe_order 1 only");
  PetscCall(DMCreateGlobalVector(prob->da, &Xg));
  if (X) PetscCall(VecCopy(X, Xg));
  else PetscCall(NMFlatState(prob, prob->params.phase, Xg));
  PetscCall(DMGetLocalVector(prob->da, &Xl));
  PetscCall(DMGlobalToLocal(prob->da, Xg, INSERT_VALUES, Xl));
  PetscCall(DMDAVecGetArrayRead(prob->da, Xl, &x));
  PetscCall(create_mode_system(prob, x, (PetscBool)(X != NULL), m, core, dm, H, mass));
  PetscCall(DMDAVecRestoreArrayRead(prob->da, Xl, &x));
  PetscCall(DMRestoreLocalVector(prob->da, &Xl));
  PetscCall(VecDestroy(&Xg));
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* The free unknowns of mode m >= 1 among `dofs` (node dofs, count ndofs): the edge height
   is pinned (U = 0 at r = 1), the edge slope (S) when clamped, the edge phase (B) when
   fixed; no director unknowns with a prescribed phase. */
static PetscErrorCode free_unknowns_m(NMProblem prob, DM dm, const int dofs[], int ndofs, IS *is)
{
  const NMParams *params = &prob->params;
  PetscInt        xs, xm, count = 0, *idx;

  PetscFunctionBeginUser;
  PetscCall(DMDAGetCorners(dm, &xs, NULL, NULL, &xm, NULL, NULL));
  PetscCall(PetscMalloc1(xm * ndofs, &idx));
  for (PetscInt i = xs; i < xs + xm; i++)
    for (int k = 0; k < ndofs; k++) {
      const int d     = dofs[k];
      const int is_B  = d == DOF_BC || d == DOF_BS;
      const int is_U  = d == DOF_UC || d == DOF_US;
      const int is_S  = d == DOF_SC || d == DOF_SS;
      const int edge  = i == params->n;
      PetscBool fixed = PETSC_FALSE;
      if (is_B && params->phase_mode == NM_PHASE_PRESCRIBED) fixed = PETSC_TRUE;
      if (edge && is_U) fixed = PETSC_TRUE;
      if (edge && is_S && params->bc_slope == NM_SLOPE_CLAMPED) fixed = PETSC_TRUE;
      if (edge && is_B && params->bc_phase == NM_EDGE_PHASE_FIXED) fixed = PETSC_TRUE;
      if (!fixed) idx[count++] = i * NDOF + d;
    }
  PetscCall(ISCreateGeneral(PetscObjectComm((PetscObject)dm), count, idx, PETSC_OWN_POINTER, is));
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* Solve the block on the unknowns `dofs` of mode m >= 1, with the cos and sin parts
   `even` and `odd` (each ndofs/2 dofs, the same spectrum: the rotation by pi/(2m) maps
   one to the other) apart when they decouple, else together (a spiral). */
static PetscErrorCode solve_parts(NMProblem prob, DM dm, Mat H, Vec mass, PetscReal total, const int even[], const int odd[], const int dofs[], int ndofs, const NMStabilityOptions *opt, NMModeBlock *b)
{
  IS        is_e, is_o, is_all;
  PetscReal cs;

  PetscFunctionBeginUser;
  PetscCall(free_unknowns_m(prob, dm, even, ndofs / 2, &is_e));
  PetscCall(free_unknowns_m(prob, dm, odd, ndofs / 2, &is_o));
  PetscCall(free_unknowns_m(prob, dm, dofs, ndofs, &is_all));
  PetscCall(block_norm(H, is_e, is_o, &cs));
  b->cos_sin_coupled = (PetscBool)(cs > opt->decouple_tol * total);
  if (b->cos_sin_coupled) PetscCall(solve_mode_block(H, mass, is_all, NULL, opt->nev, PETSC_TRUE, opt->marginal_tol, opt->eps_prefix, b));
  else {
    PetscCall(solve_mode_block(H, mass, is_e, NULL, opt->nev, PETSC_FALSE, opt->marginal_tol, opt->eps_prefix, b));
    b->multiplicity = 2;
  }
  PetscCall(ISDestroy(&is_e));
  PetscCall(ISDestroy(&is_o));
  PetscCall(ISDestroy(&is_all));
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* The mixed block of a solved state, where shape and director couple. Under theta ->
   -theta (chi -> -chi) an aster's or a vortex's perturbation (U cos, B sin) is even and
   (U sin, B cos) odd: those parts decouple; otherwise try (U cos, B cos) against
   (U sin, B sin); a spiral couples both (solve_parts then solves all six together). */
static PetscErrorCode solve_mixed(NMProblem prob, DM dm, Mat H, Vec mass, PetscReal total, const NMStabilityOptions *opt, NMModeBlock *b)
{
  const int all[] = {DOF_UC, DOF_SC, DOF_US, DOF_SS, DOF_BC, DOF_BS};
  const int ev[] = {DOF_UC, DOF_SC, DOF_BS}, od[] = {DOF_US, DOF_SS, DOF_BC};
  const int cc[] = {DOF_UC, DOF_SC, DOF_BC}, ss[] = {DOF_US, DOF_SS, DOF_BS};
  IS        is_e, is_o;
  PetscReal reflect;

  PetscFunctionBeginUser;
  PetscCall(free_unknowns_m(prob, dm, ev, 3, &is_e));
  PetscCall(free_unknowns_m(prob, dm, od, 3, &is_o));
  PetscCall(block_norm(H, is_e, is_o, &reflect));
  PetscCall(ISDestroy(&is_e));
  PetscCall(ISDestroy(&is_o));
  if (reflect <= opt->decouple_tol * total) PetscCall(solve_parts(prob, dm, H, mass, total, ev, od, all, 6, opt, b));
  else PetscCall(solve_parts(prob, dm, H, mass, total, cc, ss, all, 6, opt, b));
  PetscFunctionReturn(PETSC_SUCCESS);
}

static PetscErrorCode mode_m(NMProblem prob, const NMNode *x, PetscBool solved, PetscInt m, const NMStabilityOptions *opt, NMCoreModel core, NMModeBlock blk[2], PetscInt *nblk)
{
  const int shape_c[] = {DOF_UC, DOF_SC}, shape_s[] = {DOF_US, DOF_SS}, shape[] = {DOF_UC, DOF_SC, DOF_US, DOF_SS};
  const int dir_c[] = {DOF_BC}, dir_s[] = {DOF_BS}, dir[] = {DOF_BC, DOF_BS};
  DM        dm;
  Mat       H;
  Vec       mass;
  IS        is_s, is_d;
  PetscReal total, sd;
  PetscInt  nshape, ndir;

  PetscFunctionBeginUser;
  PetscCall(create_mode_system(prob, x, solved, m, core, &dm, &H, &mass));
  PetscCall(free_unknowns_m(prob, dm, shape, 4, &is_s));
  PetscCall(free_unknowns_m(prob, dm, dir, 2, &is_d));
  PetscCall(MatNorm(H, NORM_FROBENIUS, &total));
  PetscCall(block_norm(H, is_s, is_d, &sd));
  /* the flat state is even under h -> -h: docs/stability.md; a solved one need not be */
  PetscCheck(solved || sd <= opt->decouple_tol * total, prob->comm, PETSC_ERR_PLIB, "Mode %" PetscInt_FMT ": the shape-director block of a flat state is not zero (%g of %g)", m, (double)sd, (double)total);
  PetscCall(ISGetSize(is_s, &nshape));
  PetscCall(ISGetSize(is_d, &ndir));
  *nblk = 0;
  if (sd > opt->decouple_tol * total) {
    NMModeBlock *b = &blk[(*nblk)++];
    b->m           = m;
    b->block       = NM_BLOCK_MIXED;
    b->coupling    = sd / total;
    PetscCall(solve_mixed(prob, dm, H, mass, total, opt, b));
  } else {
    if (nshape > 0) {
      NMModeBlock *b = &blk[(*nblk)++];
      b->m           = m;
      b->block       = NM_BLOCK_SHAPE;
      b->coupling    = sd / total;
      PetscCall(solve_parts(prob, dm, H, mass, total, shape_c, shape_s, shape, 4, opt, b));
    }
    if (ndir > 0) {
      NMModeBlock *b = &blk[(*nblk)++];
      b->m           = m;
      b->block       = NM_BLOCK_DIRECTOR;
      b->coupling    = sd / total;
      PetscCall(solve_parts(prob, dm, H, mass, total, dir_c, dir_s, dir, 2, opt, b));
    }
  }
  PetscCall(ISDestroy(&is_s));
  PetscCall(ISDestroy(&is_d));
  PetscCall(VecDestroy(&mass));
  PetscCall(MatDestroy(&H));
  PetscCall(DMDestroy(&dm));
  PetscFunctionReturn(PETSC_SUCCESS);
}

/*
  NMModeSpectrumCompute - the lowest eigenvalues of every requested angular mode m of the
  flat state phi = 0, psi = -phase, or of a solved axisymmetric state: per m a shape
  block and (unless the phase is prescribed) a director block, or on a solved state where
  they couple one mixed block, with the zero modes removed and counted.

  Collective. Free with NMModeSpectrumDestroy().

  Input:
+ prob   - the problem (log grid for m >= 1)
. state  - the solved state (a converged stationary point of the axisymmetric problem),
           or NULL for the flat state
. opt    - nev, marginal tolerance, decoupling tolerance
. nmodes - number of modes
. modes  - the modes m >= 0
- core   - the core model (projected, intrinsic)

  Output:
. ms - the blocks in the order of the modes, the verdict (stable only if every block is)
*/
PetscErrorCode NMModeSpectrumCompute(NMProblem prob, Vec state, const NMStabilityOptions *opt, PetscInt nmodes, const PetscInt modes[], NMCoreModel core, NMModeSpectrum *ms)
{
  const NMParams *params = &prob->params;
  const PetscBool solved = (PetscBool)(state != NULL);
  PetscReal       t0, t1;
  Vec             X, Xl;
  const NMNode   *x;
  PetscBool       any_unknown = PETSC_FALSE, any_marginal = PETSC_FALSE, any_unstable = PETSC_FALSE;

  PetscFunctionBeginUser;
  PetscCall(NMInitializePackage());
  PetscCall(PetscMemzero(ms, sizeof(*ms)));
  PetscCheck(prob->fe_order == 1, prob->comm, PETSC_ERR_SUP, "Option -stability_modes is implemented for -fe_order 1 only (got -fe_order %" PetscInt_FMT ")", prob->fe_order);
  for (PetscInt k = 0; k < nmodes; k++) {
    if (modes[k] == 0) continue;
    PetscCheck(params->grid == NM_GRID_LOG, prob->comm, PETSC_ERR_SUP, "Option -stability_modes: the modes m >= 1 need -grid log (got -grid %s)", NMGridTypes[params->grid]);
    if (solved) continue; /* the solve met the boundary conditions */
    PetscCheck(params->bc_slope == NM_SLOPE_FREE || params->slope == 0.0, prob->comm, PETSC_ERR_USER_INPUT, "Option -stability_modes: the modes m >= 1 are those of the flat state, which needs -slope 0 with -bc_slope clamped (got %g)",
               (double)params->slope);
    PetscCheck(params->bc_phase == NM_EDGE_PHASE_FREE || params->phase_edge == params->phase, prob->comm, PETSC_ERR_USER_INPUT,
               "Option -stability_modes: the modes m >= 1 are those of the flat state with uniform phase, which needs -phase_edge equal to -phase (got %g and %g)", (double)params->phase_edge, (double)params->phase);
  }
  ms->core   = core;
  ms->solved = solved;
  PetscCall(PetscTime(&t0));
  PetscCall(PetscCalloc1(2 * nmodes, &ms->blocks));
  PetscCall(DMCreateGlobalVector(prob->da, &X));
  if (solved) PetscCall(VecCopy(state, X));
  else PetscCall(NMFlatState(prob, params->phase, X));
  PetscCall(DMGetLocalVector(prob->da, &Xl));
  PetscCall(DMGlobalToLocal(prob->da, X, INSERT_VALUES, Xl));
  PetscCall(DMDAVecGetArrayRead(prob->da, Xl, &x));
  for (PetscInt k = 0; k < nmodes; k++) {
    PetscInt nblk = 0;
    if (modes[k] == 0) PetscCall(mode_zero(prob, X, x, solved, opt, core, &ms->blocks[ms->nblocks], &nblk));
    else PetscCall(mode_m(prob, x, solved, modes[k], opt, core, &ms->blocks[ms->nblocks], &nblk));
    ms->nblocks += nblk;
  }
  PetscCall(DMDAVecRestoreArrayRead(prob->da, Xl, &x));
  PetscCall(DMRestoreLocalVector(prob->da, &Xl));
  PetscCall(VecDestroy(&X));
  PetscCall(PetscTime(&t1));
  ms->time      = t1 - t0;
  ms->converged = PETSC_TRUE;
  for (PetscInt b = 0; b < ms->nblocks; b++) {
    const NMModeBlock *blk = &ms->blocks[b];
    if (!blk->converged) ms->converged = PETSC_FALSE;
    if (blk->verdict == NM_UNSTABLE) any_unstable = PETSC_TRUE;
    if (blk->verdict == NM_UNKNOWN) any_unknown = PETSC_TRUE;
    if (blk->verdict == NM_MARGINAL) any_marginal = PETSC_TRUE;
  }
  ms->verdict = any_unstable ? NM_UNSTABLE : (any_unknown ? NM_UNKNOWN : (any_marginal ? NM_MARGINAL : NM_STABLE));
  PetscFunctionReturn(PETSC_SUCCESS);
}

/*
  NMModeSpectrumDestroy - free the blocks of a mode spectrum.

  Not collective.
*/
PetscErrorCode NMModeSpectrumDestroy(NMModeSpectrum *ms)
{
  PetscFunctionBeginUser;
  for (PetscInt b = 0; b < ms->nblocks; b++) PetscCall(PetscFree(ms->blocks[b].eigenvalues));
  PetscCall(PetscFree(ms->blocks));
  ms->nblocks = 0;
  PetscFunctionReturn(PETSC_SUCCESS);
}
