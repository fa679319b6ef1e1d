/* Solving a scene: NMSolver (TAO objects, options, starts, multi-start,
   deduplication, saddle escapes) and what it finds (NMMinimum, NMSolveResult). */
#ifndef NEMAMORPH_SOLVE_H
#define NEMAMORPH_SOLVE_H

#include "nemamorph/problem.h"
#include "nemamorph/stability.h"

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

/* The solver: the TAO objects of its two roles (primary, polish), the solve and
   stability options and the starts, read once (NMSolverSetFromOptions), and the
   multi-start (docs/architecture.md). */
typedef struct _n_NMSolver *NMSolver;

PETSC_EXTERN PetscErrorCode NMSolverCreate(MPI_Comm, NMSolver *);
PETSC_EXTERN PetscErrorCode NMSolverSetFromOptions(NMSolver);
PETSC_EXTERN PetscErrorCode NMSolverSetUp(NMSolver, NMProblem);
PETSC_EXTERN PetscErrorCode NMSolverSolve(NMSolver, NMProblem, NMSolveResult *);
PETSC_EXTERN PetscErrorCode NMSolverSolveFromState(NMSolver, NMProblem, Vec, const char *, NMMinimum *);
PETSC_EXTERN PetscErrorCode NMSolverView(NMSolver, PetscViewer);
PETSC_EXTERN PetscErrorCode NMSolverGetStabilityOptions(NMSolver, NMStabilityOptions *);
PETSC_EXTERN PetscErrorCode NMSolverSetStabilityCheck(NMSolver, NMStabilityCheck);
PETSC_EXTERN PetscErrorCode NMSolverDestroy(NMSolver *);
PETSC_EXTERN PetscErrorCode NMSolveResultDestroy(NMSolveResult *);

/* The same-state rule (NMSameState): energies to this relative tolerance, nodal
   fields to this absolute one (radians, max norm). */
#define NM_SAME_ENERGY_RTOL 1e-7
#define NM_SAME_FIELD_ATOL 1e-3
PETSC_EXTERN PetscErrorCode NMSameState(MPI_Comm, PetscReal, const PetscScalar *, PetscReal, const PetscScalar *, PetscInt, PetscBool *);
PETSC_EXTERN PetscErrorCode NMSaddleEscapeStart(Vec, Vec, PetscInt, Vec, PetscBool *);
PETSC_EXTERN PetscErrorCode NMLabelState(const NMProfile *, char *, size_t);

#endif
