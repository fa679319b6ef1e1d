/* NMProblem: the radial grid, the DMDA of the nodal fields (phi, psi), the bounds
   that carry the boundary conditions, and the Hessian matrix. */
#include "nemamorph/private/optionstable.h"
#include "nemamorph/private/paramsimpl.h"
#include "nemamorph/private/problemimpl.h"

const char *const NMQuadratureTypes[] = {"midpoint", "gauss", "NMQuadratureType", "NM_QUADRATURE_", NULL};
/* The gauges -gauge chooses from: the problem types of the library (NMProblemSetType
   takes any registered one). */
const char *const NMGaugeTypes[] = {NMPROBLEMMONGE, NMPROBLEMARCLENGTH, "NMGaugeType", "NM_GAUGE_", NULL};

static PetscFunctionList NMProblemList       = NULL;
static PetscBool         NMProblemRegistered = PETSC_FALSE;

static PetscErrorCode NMProblemFinalizeTypes(void)
{
  PetscFunctionBeginUser;
  PetscCall(PetscFunctionListDestroy(&NMProblemList));
  NMProblemRegistered = PETSC_FALSE;
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* The types of the library, registered on first use (as PETSc's XXRegisterAll). */
static PetscErrorCode NMProblemRegisterAll(void)
{
  PetscFunctionBeginUser;
  if (NMProblemRegistered) PetscFunctionReturn(PETSC_SUCCESS);
  NMProblemRegistered = PETSC_TRUE;
  PetscCall(NMProblemRegister(NMPROBLEMMONGE, NMProblemCreate_Monge));
  PetscCall(NMProblemRegister(NMPROBLEMARCLENGTH, NMProblemCreate_Arclength));
  PetscCall(PetscRegisterFinalize(NMProblemFinalizeTypes));
  PetscFunctionReturn(PETSC_SUCCESS);
}

/*
  NMProblemRegister - add a discretization type: `create` fills the problem's ops
  (NMProblemOps, include/nemamorph/private/problemimpl.h) and may set its data.

  Not collective.
*/
PetscErrorCode NMProblemRegister(const char name[], PetscErrorCode (*create)(NMProblem))
{
  PetscFunctionBeginUser;
  PetscCall(NMInitializePackage());
  PetscCall(PetscFunctionListAdd(&NMProblemList, name, create));
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* Free what a type set up: its data, the grid and the bounds. */
static PetscErrorCode reset_type(NMProblem prob)
{
  PetscFunctionBeginUser;
  if (prob->ops.destroy) PetscCall((*prob->ops.destroy)(prob));
  PetscCall(PetscFree2(prob->x, prob->r));
  PetscCall(VecDestroy(&prob->lower));
  PetscCall(VecDestroy(&prob->upper));
  PetscCall(PetscMemzero(&prob->ops, sizeof(prob->ops)));
  PetscFunctionReturn(PETSC_SUCCESS);
}

/*
  NMProblemSetType - choose the discretization of the problem (NMPROBLEMMONGE, the
  default, or a type added with NMProblemRegister()) and set up its grid and bounds.

  Collective.
*/
PetscErrorCode NMProblemSetType(NMProblem prob, NMProblemType type)
{
  PetscErrorCode (*create)(NMProblem);
  PetscBool same;

  PetscFunctionBeginUser;
  PetscCall(NMProblemRegisterAll());
  PetscCall(PetscStrcmp(prob->type_name, type, &same));
  if (same) PetscFunctionReturn(PETSC_SUCCESS);
  PetscCall(PetscFunctionListFind(NMProblemList, type, &create));
  PetscCheck(create, prob->comm, PETSC_ERR_ARG_UNKNOWN_TYPE, "Unknown NMProblem type %s", type);
  PetscCheck(!prob->tao_space.setup, prob->comm, PETSC_ERR_ORDER, "NMProblemSetType: the TAO space of the problem is already set up");
  PetscCall(reset_type(prob));
  PetscCall((*create)(prob));
  PetscCall(PetscStrncpy(prob->type_name, type, sizeof(prob->type_name)));
  PetscCall((*prob->ops.setup)(prob));
  PetscFunctionReturn(PETSC_SUCCESS);
}

/*
  NMProblemSetQuadrature - the quadrature of the cell integrals (NM_QUADRATURE_GAUSS,
  the default, or NM_QUADRATURE_MIDPOINT), for this problem and its coarser grids.
  NMProblemCreate reads it from -quadrature.

  Collective.
*/
PetscErrorCode NMProblemSetQuadrature(NMProblem prob, NMQuadratureType quadrature)
{
  PetscFunctionBeginUser;
  PetscCheck(quadrature == NM_QUADRATURE_MIDPOINT || quadrature == NM_QUADRATURE_GAUSS, prob->comm, PETSC_ERR_ARG_OUTOFRANGE, "Unknown quadrature %d: -quadrature takes midpoint or gauss", (int)quadrature);
  if (quadrature != prob->quadrature) {
    PetscCheck(prob->ops.set_quadrature, prob->comm, PETSC_ERR_SUP, "Option -quadrature %s: the problem type %s has one quadrature of its own", NMQuadratureTypes[quadrature], prob->type_name);
    PetscCall((*prob->ops.set_quadrature)(prob, quadrature));
    prob->quadrature = quadrature;
  }
  if (prob->coarse) PetscCall(NMProblemSetQuadrature(prob->coarse, quadrature));
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* NMProblemGetQuadrature - the quadrature of the cell integrals. Not collective. */
PetscErrorCode NMProblemGetQuadrature(NMProblem prob, NMQuadratureType *quadrature)
{
  PetscFunctionBeginUser;
  *quadrature = prob->quadrature;
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* NMProblemGetFEOrder - the element order k (elements of k cells). Not collective. */
PetscErrorCode NMProblemGetFEOrder(NMProblem prob, PetscInt *order)
{
  PetscFunctionBeginUser;
  *order = prob->fe_order;
  PetscFunctionReturn(PETSC_SUCCESS);
}

/*
  NMProblemGetConvergenceOrder - the order p of the discrete energy's error, h^p, on a
  smooth state: 2k for elements of order k (k = 1 with either rule). A state on a bound
  over part of the membrane converges more slowly (docs/model.md). Not collective.
*/
PetscErrorCode NMProblemGetConvergenceOrder(NMProblem prob, PetscInt *order)
{
  PetscFunctionBeginUser;
  *order = 2 * prob->fe_order;
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* An element order the scene's n cells can be grouped by. */
static PetscErrorCode check_fe_order(MPI_Comm comm, PetscInt n, PetscInt order)
{
  PetscFunctionBeginUser;
  PetscCheck(order >= 1 && order <= NM_ORDER_MAX, comm, PETSC_ERR_USER_INPUT, "Option -fe_order %" PetscInt_FMT ": the element order must be 1, 2, 3 or %d", order, NM_ORDER_MAX);
  PetscCheck(n % order == 0, comm, PETSC_ERR_USER_INPUT, "Option -n %" PetscInt_FMT " is not a multiple of -fe_order %" PetscInt_FMT ": the n cells are grouped into elements of %" PetscInt_FMT " cells", n, order, order);
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* -quadrature and -fe_order (with -help: listed in "nemamorph discretization"), checked
   against the scene's n (the rule against the order when the element is made, element.c). */
static PetscErrorCode discretization_from_options(MPI_Comm comm, const NMParams *params, char gauge[], size_t len, NMQuadratureType *quadrature, PetscInt *fe_order)
{
  const char *text;
  int         gauge_index = 0; /* monge */

  PetscFunctionBeginUser;
  PetscCall(NMProblemRegisterAll());
  PetscOptionsBegin(comm, NULL, "nemamorph discretization", "");
  PetscCall(NMOptionHelp("-gauge", &text));
  PetscCall(PetscOptionsEnum("-gauge", text, "", NMGaugeTypes, (PetscEnum)gauge_index, (PetscEnum *)&gauge_index, NULL));
  PetscCall(NMOptionHelp("-quadrature", &text));
  PetscCall(PetscOptionsEnum("-quadrature", text, "", NMQuadratureTypes, (PetscEnum)*quadrature, (PetscEnum *)quadrature, NULL));
  PetscCall(NMOptionHelp("-fe_order", &text));
  PetscCall(NMOptionsInt("-fe_order", text, "", *fe_order, fe_order, NULL));
  PetscOptionsEnd();
  PetscCall(PetscStrncpy(gauge, NMGaugeTypes[gauge_index], len));
  PetscCall(check_fe_order(comm, params->n, *fe_order));
  PetscCall(NMElementCheckRule(comm, *fe_order, *quadrature));
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* NMProblemGetType - the discretization type of the problem. Not collective. */
PetscErrorCode NMProblemGetType(NMProblem prob, NMProblemType *type)
{
  PetscFunctionBeginUser;
  *type = prob->type_name;
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* The DMDA `da` (taken over) and what is made from it: the Hessian matrix and the local work vectors. */
static PetscErrorCode attach_da(NMProblem p, DM da)
{
  PetscFunctionBeginUser;
  p->da = da;
  PetscCall(DMDASetFieldName(p->da, 0, "phi"));
  PetscCall(DMDASetFieldName(p->da, 1, "psi"));
  PetscCall(DMCreateMatrix(p->da, &p->hessian));
  PetscCall(DMCreateLocalVector(p->da, &p->local_x));
  PetscCall(VecDuplicate(p->local_x, &p->local_g));
  PetscFunctionReturn(PETSC_SUCCESS);
}

static PetscErrorCode detach_da(NMProblem p)
{
  PetscFunctionBeginUser;
  PetscCall(VecDestroy(&p->local_x));
  PetscCall(VecDestroy(&p->local_g));
  PetscCall(MatDestroy(&p->hessian));
  PetscCall(DMDestroy(&p->da));
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* The problem of a validated scene on the DMDA `da` (n + 1 nodes, dof 2, stencil width
   fe_order; taken over), of the given type, quadrature and element order. */
static PetscErrorCode create_on_da(MPI_Comm comm, const NMParams *params, NMProblemType type, NMQuadratureType quadrature, PetscInt fe_order, DM da, NMProblem *prob)
{
  NMProblem p;
  PetscInt  nodes;

  PetscFunctionBeginUser;
  PetscCall(DMDAGetInfo(da, NULL, &nodes, NULL, NULL, NULL, NULL, NULL, NULL, NULL, NULL, NULL, NULL, NULL));
  PetscCheck(nodes == params->n + 1, comm, PETSC_ERR_USER_INPUT, "Option -da_grid_x (or -da_refine) changed the number of nodes to %" PetscInt_FMT "; set the grid with -n instead", nodes);
  PetscCall(PetscNew(&p));
  p->comm       = comm;
  p->params     = *params;
  p->quadrature = quadrature;
  p->fe_order   = fe_order;
  PetscCall(attach_da(p, da));
  PetscCall(NMProblemSetType(p, type));
  *prob = p;
  PetscFunctionReturn(PETSC_SUCCESS);
}

/*
  NMProblemSetFEOrder - the element order k = 1..4 (elements of k cells; n must be a
  multiple of k), for this problem and the coarser grids it makes later. NMProblemCreate
  reads it from -fe_order. The DMDA (stencil width k), the Hessian matrix, the grid and
  the bounds are made again: vectors of the old DMDA do not fit the new one.

  Collective.
*/
PetscErrorCode NMProblemSetFEOrder(NMProblem prob, PetscInt order)
{
  char type[sizeof(prob->type_name)];
  DM   da;

  PetscFunctionBeginUser;
  PetscCall(check_fe_order(prob->comm, prob->params.n, order));
  if (order == prob->fe_order) PetscFunctionReturn(PETSC_SUCCESS);
  PetscCheck(!prob->tao_space.setup && !prob->coarse, prob->comm, PETSC_ERR_ORDER, "NMProblemSetFEOrder: set the element order before the problem is solved or coarsened");
  PetscCall(DMDACreate1d(prob->comm, DM_BOUNDARY_NONE, prob->params.n + 1, 2, order, NULL, &da));
  PetscCall(DMSetUp(da));
  PetscCall(reset_type(prob)); /* before the DMDA goes: a type may hold its matrix (the arclength gauge's preconditioner) */
  PetscCall(detach_da(prob));
  prob->fe_order = order;
  PetscCall(attach_da(prob, da));
  PetscCall(PetscStrncpy(type, prob->type_name, sizeof(type)));
  prob->type_name[0] = 0; /* NMProblemSetType makes the type again (its reset frees the old grid and bounds) */
  PetscCall(NMProblemSetType(prob, type));
  PetscFunctionReturn(PETSC_SUCCESS);
}

/*
  NMProblemCreate - build the discretized problem of a validated scene, with the
  quadrature of -quadrature (default gauss; NMProblemSetQuadrature changes it) and the
  element order of -fe_order (default 1; n must be a multiple of it).

  Collective.

  Input:
+ comm   - communicator the fields are distributed over
- params - the scene

  Output:
. prob - the problem (free with NMProblemDestroy())
*/
PetscErrorCode NMProblemCreate(MPI_Comm comm, const NMParams *params, NMProblem *prob)
{
  DM               da;
  NMQuadratureType quadrature = NM_QUADRATURE_GAUSS;
  PetscInt         fe_order   = 1;
  char             gauge[64]  = NMPROBLEMMONGE;

  PetscFunctionBeginUser;
  PetscCall(NMInitializePackage());
  PetscCall(NMParamsValidate(comm, params));
  PetscCall(NMParamsCheckMemory(comm, params));
  PetscCall(discretization_from_options(comm, params, gauge, sizeof(gauge), &quadrature, &fe_order));
  PetscCall(DMDACreate1d(comm, DM_BOUNDARY_NONE, params->n + 1, 2, fe_order, NULL, &da));
  PetscCall(DMSetFromOptions(da));
  PetscCall(DMSetUp(da));
  PetscCall(create_on_da(comm, params, gauge, quadrature, fe_order, da, prob));
  PetscFunctionReturn(PETSC_SUCCESS);
}

/*
  NMProblemGetCoarse - the same scene on a grid of n/2 cells (DMCoarsen of the DMDA)
  with the same element order, and the interpolation from it to this grid (the type's:
  the coarse element's polynomial at every fine node, exact for the coarse fields),
  created on first use and kept with the problem.
*/
PetscErrorCode NMProblemGetCoarse(NMProblem prob, NMProblem *coarse)
{
  NMParams params = prob->params;
  DM       cda;

  PetscFunctionBeginUser;
  if (!prob->coarse) {
    const PetscInt k = prob->fe_order;
    PetscCheck(prob->params.n % (2 * k) == 0 && prob->params.n >= 8, prob->comm, PETSC_ERR_USER_INPUT,
               "Grid sequencing halves the grid: n = %" PetscInt_FMT " must be a multiple of 2 fe_order = %" PetscInt_FMT " at every level and at least 8 (-grid_sequence l needs n divisible by 2^l fe_order, n / 2^l >= 4)", prob->params.n, 2 * k);
    params.n = prob->params.n / 2;
    PetscCall(DMCoarsen(prob->da, prob->comm, &cda));
    PetscCall(create_on_da(prob->comm, &params, prob->type_name, prob->quadrature, k, cda, &prob->coarse));
    PetscCall((*prob->ops.interpolation)(prob->coarse, prob, &prob->coarse->interpolation));
  }
  *coarse = prob->coarse;
  PetscFunctionReturn(PETSC_SUCCESS);
}

/*
  NMProblemCreateRefined - the same scene, type, quadrature and element order on a grid
  of 2n cells (DMRefine of the DMDA), for Richardson extrapolation in the grid. Its coarse problem
  is not prob (NMProblemGetCoarse makes its own); NMProblemInterpolateToRefined carries
  a state of prob to it.

  Collective. Free with NMProblemDestroy().
*/
PetscErrorCode NMProblemCreateRefined(NMProblem prob, NMProblem *fine)
{
  NMParams params = prob->params;
  DM       fda;

  PetscFunctionBeginUser;
  params.n = 2 * prob->params.n;
  PetscCall(NMParamsValidate(prob->comm, &params));
  PetscCall(NMParamsCheckMemory(prob->comm, &params));
  PetscCall(DMRefine(prob->da, prob->comm, &fda));
  PetscCall(create_on_da(prob->comm, &params, prob->type_name, prob->quadrature, prob->fe_order, fda, fine));
  PetscFunctionReturn(PETSC_SUCCESS);
}

/*
  NMProblemInterpolateToRefined - interpolate a state Xc of prob to the grid of fine
  (from NMProblemCreateRefined()), into Xf, with the type's interpolation (exact for
  the fields of prob's elements, as in NMProblemGetCoarse).

  Collective.
*/
PetscErrorCode NMProblemInterpolateToRefined(NMProblem prob, NMProblem fine, Vec Xc, Vec Xf)
{
  Mat interpolation;

  PetscFunctionBeginUser;
  PetscCheck(fine->params.n == 2 * prob->params.n, prob->comm, PETSC_ERR_ARG_WRONG, "NMProblemInterpolateToRefined needs a problem of 2n cells from NMProblemCreateRefined()");
  PetscCall((*prob->ops.interpolation)(prob, fine, &interpolation));
  PetscCall(MatInterpolate(interpolation, Xc, Xf));
  PetscCall(MatDestroy(&interpolation));
  PetscFunctionReturn(PETSC_SUCCESS);
}

/*
  NMProblemEnergy - the discrete energy F(X) and, when G is not NULL, its gradient.

  Collective. Returns PETSC_INFINITY when a tangent angle leaves the Monge gauge
  (|phi| >= pi/2), so that line searches back off.
*/
PetscErrorCode NMProblemEnergy(NMProblem prob, Vec X, PetscReal *energy, Vec G)
{
  PetscFunctionBeginUser;
  PetscCall((*prob->ops.energy)(prob, X, energy, G));
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* NMProblemHessian - assemble the Hessian of the discrete energy at X into H. Collective. */
PetscErrorCode NMProblemHessian(NMProblem prob, Vec X, Mat H)
{
  PetscFunctionBeginUser;
  PetscCall((*prob->ops.hessian)(prob, X, H));
  PetscFunctionReturn(PETSC_SUCCESS);
}

/*
  NMProfileCompute - gather X and compute the derived fields on every rank.

  Collective. Free with NMProfileDestroy().
*/
PetscErrorCode NMProfileCompute(NMProblem prob, Vec X, NMProfile *prof)
{
  PetscFunctionBeginUser;
  PetscCall((*prob->ops.profile)(prob, X, prof));
  PetscFunctionReturn(PETSC_SUCCESS);
}

/*
  NMFlatState - the flat state phi = 0 with the uniform phase psi (projected into the
  bounds, which sets any fixed value).

  Collective.
*/
PetscErrorCode NMFlatState(NMProblem prob, PetscReal psi, Vec X)
{
  NMNode  *x;
  PetscInt xs, xm;

  PetscFunctionBeginUser;
  if (prob->ops.flat_state) {
    PetscCall((*prob->ops.flat_state)(prob, psi, X));
    PetscFunctionReturn(PETSC_SUCCESS);
  }
  /* both gauges' nodal fields: phi = 0 and psi at every node */
  PetscCall(DMDAGetCorners(prob->da, &xs, NULL, NULL, &xm, NULL, NULL));
  PetscCall(DMDAVecGetArray(prob->da, X, &x));
  for (PetscInt i = xs; i < xs + xm; i++) {
    x[i].phi = 0.0;
    x[i].psi = psi;
  }
  PetscCall(DMDAVecRestoreArray(prob->da, X, &x));
  PetscCall(NMProblemProject(prob, X));
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* NMProblemGetComm - the communicator of the problem. Not collective. */
PetscErrorCode NMProblemGetComm(NMProblem prob, MPI_Comm *comm)
{
  PetscFunctionBeginUser;
  *comm = prob->comm;
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* NMProblemGetParams - the scene of the problem (owned by it). Not collective. */
PetscErrorCode NMProblemGetParams(NMProblem prob, const NMParams **params)
{
  PetscFunctionBeginUser;
  *params = &prob->params;
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* NMProblemGetDM - the DMDA of the nodal fields (phi, psi), owned by the problem. Not collective. */
PetscErrorCode NMProblemGetDM(NMProblem prob, DM *da)
{
  PetscFunctionBeginUser;
  *da = prob->da;
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* NMProblemGetRadii - the radius of every node (n + 1 entries, on every rank; owned by the problem). Not collective. */
PetscErrorCode NMProblemGetRadii(NMProblem prob, const PetscReal **r)
{
  PetscFunctionBeginUser;
  *r = prob->r;
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* NMProblemGetBounds - the lower and upper bounds of the state (fixed values as equal bounds; owned by the problem). Not collective. */
PetscErrorCode NMProblemGetBounds(NMProblem prob, Vec *lower, Vec *upper)
{
  PetscFunctionBeginUser;
  if (lower) *lower = prob->lower;
  if (upper) *upper = prob->upper;
  PetscFunctionReturn(PETSC_SUCCESS);
}

/*
  NMProblemHessianAssembled - the Hessian at X as an assembled matrix (owned by the
  problem, valid until the next call): the problem's Hessian matrix, or for a MATSHELL
  Hessian (the arclength gauge) the shell applied to every unit vector - exact, but
  dense: O(n^2) products and memory, and what factors it O(n^3). The spectra use it.

  Collective.
*/
PetscErrorCode NMProblemHessianAssembled(NMProblem prob, Vec X, Mat *H)
{
  PetscFunctionBeginUser;
  PetscCall(NMProblemHessian(prob, X, prob->hessian));
  if (prob->hessian_pre) {
    PetscCall(MatDestroy(&prob->hessian_aij));
    PetscCall(MatComputeOperator(prob->hessian, MATAIJ, &prob->hessian_aij));
  }
  PetscCall(NMProblemGetAssembledHessianMatrix(prob, H));
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* NMProblemGetAssembledHessianMatrix - the matrix NMProblemHessianAssembled() last filled. Not collective. */
PetscErrorCode NMProblemGetAssembledHessianMatrix(NMProblem prob, Mat *H)
{
  PetscFunctionBeginUser;
  *H = prob->hessian_pre ? prob->hessian_aij : prob->hessian;
  PetscCheck(*H, prob->comm, PETSC_ERR_ARG_WRONGSTATE, "NMProblemGetAssembledHessianMatrix: call NMProblemHessianAssembled() first");
  PetscFunctionReturn(PETSC_SUCCESS);
}

/*
  NMProblemBuildBounds - the bounds of both gauges: |phi| <= prob->phi_bound (the type's
  setup sets it first), psi in [0, pi/2]; the boundary conditions as equal bounds (a
  prescribed phase everywhere, a clamped slope and a fixed edge phase at node n).
*/
PetscErrorCode NMProblemBuildBounds(NMProblem prob)
{
  const NMParams *p       = &prob->params;
  const PetscReal phi_max = prob->phi_bound;
  NMNode         *lo, *hi;
  PetscInt        xs, xm;

  PetscFunctionBeginUser;
  PetscCall(DMCreateGlobalVector(prob->da, &prob->lower));
  PetscCall(VecDuplicate(prob->lower, &prob->upper));
  PetscCall(DMDAGetCorners(prob->da, &xs, NULL, NULL, &xm, NULL, NULL));
  PetscCall(DMDAVecGetArray(prob->da, prob->lower, &lo));
  PetscCall(DMDAVecGetArray(prob->da, prob->upper, &hi));
  for (PetscInt i = xs; i < xs + xm; i++) {
    lo[i].phi = -phi_max;
    hi[i].phi = phi_max;
    lo[i].psi = 0.0;
    hi[i].psi = PETSC_PI / 2;
    if (p->phase_mode == NM_PHASE_PRESCRIBED) lo[i].psi = hi[i].psi = p->phase;
    if (i == p->n && p->bc_slope == NM_SLOPE_CLAMPED) lo[i].phi = hi[i].phi = PetscAtanReal(p->slope);
    if (i == p->n && p->bc_phase == NM_EDGE_PHASE_FIXED) lo[i].psi = hi[i].psi = p->phase_edge;
  }
  PetscCall(DMDAVecRestoreArray(prob->da, prob->lower, &lo));
  PetscCall(DMDAVecRestoreArray(prob->da, prob->upper, &hi));
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* NMGaugeFromOptions - the gauge -gauge asks for (NMPROBLEMMONGE when it is not given),
   for code that has no problem at hand (a file's /parameters, the refusals of options a
   gauge does not support). Not collective. */
PetscErrorCode NMGaugeFromOptions(NMProblemType *gauge)
{
  PetscEnum index = (PetscEnum)0;
  PetscBool set;

  PetscFunctionBeginUser;
  PetscCall(PetscOptionsGetEnum(NULL, NULL, "-gauge", NMGaugeTypes, &index, &set));
  *gauge = NMGaugeTypes[index];
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* NMProblemGetPhiBound - the gauge's bound on |phi| (pi/2 - gauge_margin in the Monge
   gauge, pi - gauge_margin in the arclength gauge). Not collective. */
PetscReal NMProblemGetPhiBound(NMProblem prob)
{
  return prob->phi_bound;
}

/* NMProblemGetHessianMatrix - the problem's matrix for the Hessian on the full state (owned by the problem). Not collective. */
PetscErrorCode NMProblemGetHessianMatrix(NMProblem prob, Mat *H)
{
  PetscFunctionBeginUser;
  *H = prob->hessian;
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* NMProblemGetHessianAssemblies - how many times NMProblemHessian() assembled into the problem's matrix (tells whether it changed). Not collective. */
PetscErrorCode NMProblemGetHessianAssemblies(NMProblem prob, PetscInt *count)
{
  PetscFunctionBeginUser;
  *count = prob->hessian_assemblies;
  PetscFunctionReturn(PETSC_SUCCESS);
}

/*
  NMProblemLumpedMass - the diagonal norm of the stability eigenproblem at every node
  (the lumped mass of 2 pi dt for both fields, docs/stability.md), into m (a vector of
  the DMDA).

  Collective.
*/
PetscErrorCode NMProblemLumpedMass(NMProblem prob, Vec m)
{
  PetscFunctionBeginUser;
  PetscCall((*prob->ops.lumped_mass)(prob, m));
  PetscFunctionReturn(PETSC_SUCCESS);
}

/*
  NMProblemInterpolate - interpolate a state Xc of a coarse problem (from
  NMProblemGetCoarse()) to the grid of the finer problem it came from, into Xf.

  Collective.
*/
PetscErrorCode NMProblemInterpolate(NMProblem coarse, Vec Xc, Vec Xf)
{
  PetscFunctionBeginUser;
  PetscCheck(coarse->interpolation, coarse->comm, PETSC_ERR_ARG_WRONG, "NMProblemInterpolate needs a coarse problem from NMProblemGetCoarse()");
  PetscCall(MatInterpolate(coarse->interpolation, Xc, Xf));
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* NMProblemProject - clip a state into the bounds, which also sets every fixed value. */
PetscErrorCode NMProblemProject(NMProblem prob, Vec X)
{
  PetscFunctionBeginUser;
  PetscCall(VecMedian(prob->lower, X, prob->upper, X));
  PetscFunctionReturn(PETSC_SUCCESS);
}

/*
  NMProblemDestroy - free a problem, its coarse problems and its TAO space.

  Collective.
*/
PetscErrorCode NMProblemDestroy(NMProblem *prob)
{
  PetscFunctionBeginUser;
  if (!*prob) PetscFunctionReturn(PETSC_SUCCESS);
  PetscCall(reset_type(*prob));
  PetscCall(ISDestroy(&(*prob)->tao_space.is));
  PetscCall(VecDestroy(&(*prob)->tao_space.x));
  PetscCall(VecDestroy(&(*prob)->tao_space.lower));
  PetscCall(VecDestroy(&(*prob)->tao_space.upper));
  PetscCall(VecDestroy(&(*prob)->tao_space.full_x));
  PetscCall(VecDestroy(&(*prob)->tao_space.full_g));
  PetscCall(MatDestroy(&(*prob)->tao_space.hessian));
  PetscCall(MatDestroy(&(*prob)->interpolation));
  PetscCall(NMProblemDestroy(&(*prob)->coarse));
  PetscCall(detach_da(*prob));
  PetscCall(PetscFree(*prob));
  PetscFunctionReturn(PETSC_SUCCESS);
}
