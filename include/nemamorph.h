/* nemamorph: equilibrium shapes of a fluid membrane carrying nematic order with a
   +1 defect (Pearce, Thibault, Chaboche, Blanch-Mercader). Public API. */
#ifndef NEMAMORPH_H
#define NEMAMORPH_H

#include <petscdmda.h>
#include <petsctao.h>

#include "nemamorph/model.h"
#include "nemamorph/sys.h"
#include "nemamorph/tao.h"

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

PETSC_EXTERN PetscErrorCode NMParamsSetDefaults(NMParams *);
PETSC_EXTERN PetscErrorCode NMParamsSetFromOptions(MPI_Comm, NMParams *);
PETSC_EXTERN PetscErrorCode NMParamsSetFromOptionsFor(MPI_Comm, PetscBool, NMParams *);
PETSC_EXTERN PetscErrorCode NMParamsValidate(const NMParams *);
PETSC_EXTERN PetscBool      NMParamsReflectionSymmetric(const NMParams *);
PETSC_EXTERN PetscErrorCode NMOptionsCheckNumbers(MPI_Comm, const char *const[], PetscBool);
PETSC_EXTERN PetscReal      NMParamsPhiBound(const NMParams *);

/* The discretized problem: grid, DMDA, bounds, Hessian matrix. */
typedef struct _n_NMProblem *NMProblem;
struct _n_NMProblem {
  MPI_Comm   comm;
  NMParams   params;
  DM         da;
  PetscReal *x; /* grid coordinate of every node (t = ln r or r), length n + 1 */
  PetscReal *r; /* radius of every node, length n + 1 */
  Vec        lower, upper;
  Mat        hessian;
  PetscInt   hessian_assemblies; /* NMProblemHessian calls into `hessian`: tells whether it changed */
  Vec        local_x, local_g;
  /* The unknowns TAO iterates on (src/problem/tao_space.c): all nodal fields, or with a
     prescribed phase only phi. Set up on first use by NMProblemTaoSpaceSetUp. */
  struct {
    PetscBool setup, reduced;
    IS        is;              /* reduced: the entries of phi in the full vector */
    Vec       x, lower, upper; /* TAO's solution and bounds */
    Vec       full_x, full_g;  /* reduced: full-size work vectors of the callbacks */
    Mat       hessian;         /* TAO's Hessian (reduced: the phi-phi block) */
  } tao_space;
  /* The problem's TAO solvers (primary, polish), created on first use and reused by
     every start (src/solve/multistart.c). */
  struct _n_NMTaoSolver *solver[2];
  /* Grid sequencing: the scene on n/2 cells (NMProblemGetCoarse), and on a coarse
     problem the interpolation to the finer one's grid. */
  struct _n_NMProblem *coarse;
  Mat                  interpolation;
};

PETSC_EXTERN PetscErrorCode NMProblemCreate(MPI_Comm, const NMParams *, NMProblem *);
PETSC_EXTERN PetscErrorCode NMProblemDestroy(NMProblem *);
PETSC_EXTERN PetscErrorCode NMProblemGetCoarse(NMProblem, NMProblem *);
PETSC_EXTERN PetscErrorCode NMProblemEnergy(NMProblem, Vec, PetscReal *, Vec);
PETSC_EXTERN PetscErrorCode NMProblemHessian(NMProblem, Vec, Mat);
PETSC_EXTERN PetscErrorCode NMProblemProject(NMProblem, Vec);
PETSC_EXTERN NMMetric       NMProblemCellMetric(NMProblem, PetscInt, PetscReal *);
PETSC_EXTERN PetscErrorCode NMProblemSetTaoCallbacks(NMProblem, Tao);
PETSC_EXTERN PetscErrorCode NMProblemTaoSpaceSetUp(NMProblem, PetscBool);
PETSC_EXTERN PetscErrorCode NMProblemToTao(NMProblem, Vec, Vec);
PETSC_EXTERN PetscErrorCode NMProblemFromTao(NMProblem, Vec, Vec);
PETSC_EXTERN PetscErrorCode NMProblemSetTaoSpaceCallbacks(NMProblem, Tao);
PETSC_EXTERN PetscErrorCode NMProblemGradientFloor(NMProblem, Vec, PetscBool, PetscReal *);

/* A gathered copy of a state on every rank, with the derived fields. Node arrays have
   n + 1 entries; cell arrays (midpoint quantities, as the energy uses them) have n. */
typedef struct {
  PetscInt        n;
  PetscReal      *r, *phi, *psi, *zeta; /* nodes */
  PetscReal      *r_mid;                /* cells */
  NMDensityTerms *terms;                /* cells */
  PetscReal       apex_height, psi_center, psi_edge, phi_core, max_abs_phi;
  PetscReal       core_energy;
} NMProfile;

PETSC_EXTERN PetscErrorCode NMProfileCompute(NMProblem, Vec, NMProfile *);
PETSC_EXTERN PetscErrorCode NMProfileDestroy(NMProfile *);

/* One converged (or failed) minimization from one start. */
typedef struct {
  char               start[64];
  char               state[64];
  PetscReal          energy, apex_height, psi_center, psi_edge, phi_core, max_abs_phi;
  PetscBool          converged, gauge_limited;
  TaoConvergedReason reason, primary_reason; /* final, and of the first TAO before any polish */
  PetscBool          polished;
  PetscReal          gnorm;
  PetscReal          gradient_floor; /* rounding floor of the projected gradient at X (NMProblemGradientFloor) */
  PetscInt           unknowns;       /* TAO's unknowns (n + 1 with a prescribed phase, else 2 (n + 1)) */
  PetscInt           iterations;
  PetscReal          solve_time;
  PetscReal          lambda_min; /* lowest Hessian eigenvalue on the free unknowns (NaN: not computed) */
  PetscBool          stable;     /* lambda_min >= -marginal tolerance: a minimum, not a saddle */
  Vec                X;
} NMMinimum;

/* What `solve` found: distinct converged minima sorted by energy, and failed starts. */
typedef struct {
  PetscInt   nstarts, nminima, nfailed, nsaddles;
  NMMinimum *minima, *failed, *saddles; /* saddles: converged stationary states with a negative Hessian eigenvalue */
  char       tao_type[64];
  PetscBool  polish;
  PetscReal  solve_time;
} NMSolveResult;

PETSC_EXTERN PetscErrorCode NMSolveMultiStart(NMProblem, NMSolveResult *);
PETSC_EXTERN PetscErrorCode NMSolveOptionsView(NMProblem);
PETSC_EXTERN PetscErrorCode NMSolveFromState(NMProblem, Vec, const char *, NMMinimum *);
PETSC_EXTERN PetscErrorCode NMSolveResultDestroy(NMSolveResult *);
PETSC_EXTERN PetscErrorCode NMTaoSolverDestroy(struct _n_NMTaoSolver **);
PETSC_EXTERN PetscErrorCode NMSaddleEscapeStart(Vec, Vec, PetscInt, Vec, PetscBool *);
PETSC_EXTERN PetscErrorCode NMLabelState(const NMProfile *, char *, size_t);

#endif
