/* The scene (NMParams) and its discretized problem (NMProblem): grid, DMDA, bounds,
   energy, Hessian, profile, and the unknowns TAO iterates on. */
#ifndef NEMAMORPH_PROBLEM_H
#define NEMAMORPH_PROBLEM_H

#include <petscdmda.h>
#include <petsctao.h>

#include "nemamorph/model.h"
#include "nemamorph/sys.h"

/* Grid of the radial nodes: uniform in t = ln r (default) or uniform in r. */
typedef enum { NM_GRID_LOG, NM_GRID_UNIFORM } NMGridType;
PETSC_EXTERN const char *const NMGridTypes[];

/* Slope at r = 1: natural (free) or clamped to zeta_r(1) = slope. */
typedef enum { NM_SLOPE_FREE, NM_SLOPE_CLAMPED } NMSlopeBC;
PETSC_EXTERN const char *const NMSlopeBCs[];

/* Director phase at r = 1: natural (free) or fixed to phase_edge. */
typedef enum { NM_EDGE_PHASE_FREE, NM_EDGE_PHASE_FIXED } NMPhaseBC;
PETSC_EXTERN const char *const NMPhaseBCs[];

/* psi(r) an unknown field, or prescribed uniform. */
typedef enum { NM_PHASE_FIELD, NM_PHASE_PRESCRIBED } NMPhaseMode;
PETSC_EXTERN const char *const NMPhaseModes[];

/* Field layout of a node in the DMDA (dof 2). */
typedef struct {
  PetscScalar phi, psi;
} NMNode;

/* Everything that defines a scene: moduli, core, grid, boundary conditions, gauge. */
typedef struct {
  NMModuli    moduli;
  PetscReal   core_radius;
  NMGridType  grid;
  PetscInt    n; /* cells; the DMDA has n + 1 nodes */
  NMSlopeBC   bc_slope;
  PetscReal   slope;
  NMPhaseBC   bc_phase;
  PetscReal   phase_edge;
  NMPhaseMode phase_mode;
  PetscReal   phase;
  PetscReal   gauge_margin;
} NMParams;

/* The real parameters of a scene that a sweep or a threshold search can set, in the
   order of the sweep's stored value columns (k last: it sets k1 = k2 = k3 = k/3 and is
   not stored); src/problem/params.c holds their table (option, field, range, help). */
typedef enum { NM_PARAM_K1, NM_PARAM_K2, NM_PARAM_K3, NM_PARAM_KB, NM_PARAM_SIGMA, NM_PARAM_PHASE, NM_PARAM_PHASE_EDGE, NM_PARAM_CORE_RADIUS, NM_PARAM_SLOPE, NM_PARAM_K } NMParamName;
PETSC_EXTERN const char *const NMParamNames[];
/* The parameters a scene stores (every NMParamName before NM_PARAM_K). */
#define NM_PARAM_NSTORED ((int)NM_PARAM_K)

PETSC_EXTERN PetscErrorCode NMParamsSetDefaults(NMParams *);
PETSC_EXTERN PetscErrorCode NMParamsSetFromOptions(MPI_Comm, NMParams *);
PETSC_EXTERN PetscErrorCode NMParamsSetFromOptionsFor(MPI_Comm, PetscBool, NMParams *);
PETSC_EXTERN PetscErrorCode NMParamsValidate(MPI_Comm, const NMParams *);
PETSC_EXTERN PetscErrorCode NMParamsSetValue(NMParams *, NMParamName, PetscReal);
PETSC_EXTERN PetscReal      NMParamsGetValue(const NMParams *, NMParamName);
PETSC_EXTERN PetscBool      NMParamsReflectionSymmetric(const NMParams *);
PETSC_EXTERN PetscErrorCode NMOptionsCheckNumbers(MPI_Comm, const char *const[], PetscBool);
PETSC_EXTERN PetscReal      NMParamsPhiBound(const NMParams *);

/* The discretized problem: grid, DMDA, bounds, Hessian matrix. */
typedef struct _n_NMProblem *NMProblem;

/* The discretizations behind NMProblem (NMProblemRegister), chosen by -gauge: the Monge
   gauge with Lagrange elements of order -fe_order (src/problem/monge.c), and the
   arclength gauge, the meridian parametrized by the conformal coordinate with the same
   elements (src/problem/arclength.c; docs/model.md "The arclength gauge"). */
typedef const char *NMProblemType;
#define NMPROBLEMMONGE "monge"
#define NMPROBLEMARCLENGTH "arclength"
PETSC_EXTERN const char *const NMGaugeTypes[]; /* the names -gauge takes: NMPROBLEMMONGE, NMPROBLEMARCLENGTH */
PETSC_EXTERN PetscErrorCode    NMGaugeFromOptions(NMProblemType *);
/* The radius the arclength gauge gives node i of n cells in elements of `order` cells
   (1 to 4, n a multiple of it) for the starts (the flat disc's: Delta^(1 - x_i), x_i = i/n
   for order 1); a stored arclength state is read back at the same radii. */
PETSC_EXTERN PetscReal NMArclengthNodeRadius(PetscReal core_radius, PetscInt order, PetscInt i, PetscInt n);

/* The quadrature of the element integrals (-quadrature): the one-point midpoint rule
   (P1 only), or (k + 1)-point Gauss-Legendre for elements of order k (the default;
   exact for polynomials of degree 2k + 1, so for every product of the element's
   polynomials). docs/model.md. */
typedef enum { NM_QUADRATURE_MIDPOINT, NM_QUADRATURE_GAUSS } NMQuadratureType;
PETSC_EXTERN const char *const NMQuadratureTypes[];

PETSC_EXTERN PetscErrorCode NMProblemCreate(MPI_Comm, const NMParams *, NMProblem *);
PETSC_EXTERN PetscErrorCode NMProblemRegister(const char[], PetscErrorCode (*)(NMProblem));
PETSC_EXTERN PetscErrorCode NMProblemSetType(NMProblem, NMProblemType);
PETSC_EXTERN PetscErrorCode NMProblemGetType(NMProblem, NMProblemType *);
PETSC_EXTERN PetscErrorCode NMProblemSetQuadrature(NMProblem, NMQuadratureType);
PETSC_EXTERN PetscErrorCode NMProblemGetQuadrature(NMProblem, NMQuadratureType *);
PETSC_EXTERN PetscErrorCode NMProblemGetComm(NMProblem, MPI_Comm *);
PETSC_EXTERN PetscErrorCode NMProblemGetParams(NMProblem, const NMParams **);
PETSC_EXTERN PetscErrorCode NMProblemGetDM(NMProblem, DM *);
PETSC_EXTERN PetscErrorCode NMProblemGetRadii(NMProblem, const PetscReal **);
PETSC_EXTERN PetscReal      NMProblemGetPhiBound(NMProblem);
PETSC_EXTERN PetscErrorCode NMProblemGetBounds(NMProblem, Vec *, Vec *);
PETSC_EXTERN PetscErrorCode NMProblemGetHessianMatrix(NMProblem, Mat *);
PETSC_EXTERN PetscErrorCode NMProblemHessianAssembled(NMProblem, Vec, Mat *);
PETSC_EXTERN PetscErrorCode NMProblemGetAssembledHessianMatrix(NMProblem, Mat *);
PETSC_EXTERN PetscErrorCode NMProblemGetHessianAssemblies(NMProblem, PetscInt *);
PETSC_EXTERN PetscErrorCode NMProblemInterpolate(NMProblem, Vec, Vec);
PETSC_EXTERN PetscErrorCode NMFlatState(NMProblem, PetscReal, Vec);
PETSC_EXTERN PetscErrorCode NMProblemDestroy(NMProblem *);
PETSC_EXTERN PetscErrorCode NMProblemGetCoarse(NMProblem, NMProblem *);
PETSC_EXTERN PetscErrorCode NMProblemCreateRefined(NMProblem, NMProblem *);
PETSC_EXTERN PetscErrorCode NMProblemInterpolateToRefined(NMProblem, NMProblem, Vec, Vec);
PETSC_EXTERN PetscErrorCode NMProblemGetConvergenceOrder(NMProblem, PetscInt *);
PETSC_EXTERN PetscErrorCode NMProblemEnergy(NMProblem, Vec, PetscReal *, Vec);
PETSC_EXTERN PetscErrorCode NMProblemHessian(NMProblem, Vec, Mat);
PETSC_EXTERN PetscErrorCode NMProblemProject(NMProblem, Vec);
PETSC_EXTERN NMMetric       NMProblemCellMetric(NMProblem, PetscInt, PetscReal *);
PETSC_EXTERN PetscErrorCode NMProblemSetFEOrder(NMProblem, PetscInt);
PETSC_EXTERN PetscErrorCode NMProblemGetFEOrder(NMProblem, PetscInt *);
PETSC_EXTERN PetscErrorCode NMProblemLumpedMass(NMProblem, Vec);
PETSC_EXTERN PetscErrorCode NMProblemSetTaoCallbacks(NMProblem, Tao);
PETSC_EXTERN PetscErrorCode NMProblemTaoSpaceSetUp(NMProblem, PetscBool);
PETSC_EXTERN PetscErrorCode NMProblemToTao(NMProblem, Vec, Vec);
PETSC_EXTERN PetscErrorCode NMProblemFromTao(NMProblem, Vec, Vec);
PETSC_EXTERN PetscErrorCode NMProblemSetTaoSpaceCallbacks(NMProblem, Tao);
PETSC_EXTERN PetscErrorCode NMProblemGradientFloor(NMProblem, Vec, PetscBool, PetscReal *);
PETSC_EXTERN PetscErrorCode NMProblemGetTaoSolution(NMProblem, Vec *);
PETSC_EXTERN PetscErrorCode NMProblemTaoGradientFloor(NMProblem, Vec, PetscBool, PetscReal *);

/* A gathered copy of a state on every rank, with the derived fields. Node arrays have
   n + 1 entries; cell arrays (the density's terms at the cell midpoint, with either
   quadrature) have n. */
typedef struct {
  PetscInt        n;
  PetscReal      *r, *phi, *psi, *zeta; /* nodes */
  PetscReal      *r_mid;                /* cells */
  NMDensityTerms *terms;                /* cells */
  PetscReal       apex_height, psi_center, psi_edge, phi_core, max_abs_phi;
  PetscReal       core_energy;
  /* the meridian's geometry: it turns back (|phi| > pi/2 somewhere), its narrowest neck
     (the smallest interior local minimum of r; the core radius when r has none), and
     whether it meets itself (a crossing of its polyline) */
  PetscBool overhang, self_contact;
  PetscReal min_radius;
} NMProfile;

PETSC_EXTERN PetscErrorCode NMProfileCompute(NMProblem, Vec, NMProfile *);
PETSC_EXTERN PetscErrorCode NMProfileDestroy(NMProfile *);

#endif
