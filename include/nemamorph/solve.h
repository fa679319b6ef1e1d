/* Solving a scene: NMSolver (TAO objects, options, starts, multi-start,
   deduplication, saddle escapes) and what it finds (NMMinimum, NMSolveResult). */
#ifndef NEMAMORPH_SOLVE_H
#define NEMAMORPH_SOLVE_H

#include "nemamorph/problem.h"
#include "nemamorph/stability.h"

/* An answer within this many degrees of its gauge's bound on |phi| (pi/2 in the Monge
   gauge, pi in the arclength gauge) but not on it is near_gauge_bound: on the reference
   scenes an interior Monge minimum stays below 77 deg, while the domed states of Fig.
   3d, 4c and 4e reach 87 - 89 deg, climbing with n toward a wall the Monge gauge cannot
   hold; the arclength gauge finds them overhanging, about 6 % lower in energy
   (docs/validation.md). */
#define NM_NEAR_GAUGE_DEG 5.0

/* One converged (or failed) minimization from one start. */
typedef struct {
  char               start[64];
  char               state[64];
  PetscReal          energy, apex_height, psi_center, psi_edge, phi_core, max_abs_phi;
  PetscBool          converged, gauge_limited;
  PetscBool          near_gauge_bound;       /* not gauge_limited, but within NM_NEAR_GAUGE_DEG of the gauge's bound */
  PetscBool          overhang, self_contact; /* the meridian turns back; it meets itself (never a minimum) */
  PetscReal          min_radius;             /* its narrowest neck (NMProfile) */
  TaoConvergedReason reason, primary_reason; /* final, and of the first TAO before any polish */
  PetscBool          polished;
  PetscReal          gnorm;
  PetscReal          gradient_floor; /* rounding floor of the projected gradient at X (NMProblemGradientFloor) */
  PetscInt           unknowns;       /* TAO's unknowns (n + 1 with a prescribed phase, else 2 (n + 1)) */
  PetscInt           iterations;
  PetscReal          solve_time;
  PetscReal          lambda_min;       /* lowest Hessian eigenvalue on the free unknowns (NaN: not computed) */
  PetscBool          stable;           /* lambda_min >= -marginal tolerance: a minimum, not a saddle (with -stability_modes: and no requested m unstable) */
  PetscBool          modes_checked;    /* -stability_modes was asked for this state (NMMinimumCheckModes) */
  NMVerdict          modes_verdict;    /* over every block of every requested m; unknown when not computed (modes_remark says why) */
  PetscReal          modes_lambda_min; /* lowest eigenvalue over those blocks (NaN: not computed) */
  PetscInt           modes_m_min;      /* its m (-1: not computed) */
  char               modes_remark[64]; /* why the modes were not computed or did not converge ("" otherwise) */
  Vec                X;
} NMMinimum;

/* Richardson extrapolation in the grid of the answer (-solve_richardson,
   NMSolverSolveRichardson, src/solve/richardson.c; docs/output.md). */
typedef struct {
  PetscBool computed;                      /* whether NMSolverSolveRichardson ran */
  PetscInt  levels;                        /* grids: 2 (n, 2n) or 3 (and 4n: the observed order) */
  PetscInt  order;                         /* p, the scheme's order (NMProblemGetConvergenceOrder) */
  PetscInt  n, n_fine;                     /* n and 2n */
  PetscReal energy, energy_fine;           /* E_n (the answer's) and E_2n */
  PetscReal extrapolated, error_estimate;  /* E_2n + (E_2n - E_n)/(2^p - 1), and E_2n minus it */
  PetscReal field_change;                  /* max nodal |X_2n - X_n interpolated| (radians) */
  PetscBool same_state, on_bound, trusted; /* trusted = same_state and not on_bound */
  char      remark[256];                   /* why not trusted ("" when trusted) */
  NMMinimum fine;                          /* the minimization on 2n cells */
  PetscReal energy_4n, observed_order;     /* levels 3: E_4n, log2((E_n - E_2n)/(E_2n - E_4n)) (NaN otherwise) */
  PetscReal field_change_4n;               /* levels 3: max nodal |X_4n - X_2n interpolated| */
  NMMinimum fine4;                         /* levels 3: the minimization on 4n cells (its X is freed) */
} NMRichardson;

/* The same state on 2n cells: converged, stable, the same label and every nodal value
   within this (radians) of the interpolated answer. */
#define NM_RICHARDSON_FIELD_ATOL 0.05
/* A free nodal value this close to a bound (radians) lies on it. */
#define NM_RICHARDSON_BOUND_ATOL 1e-6
/* Levels 3: the observed order must lie within this of the scheme's order (the window
   tests/test_reference.py holds the scheme to). */
#define NM_RICHARDSON_ORDER_TOL 0.2

/* What `solve` found: distinct converged minima sorted by energy (with -stability_modes
   the modes-stable ones first, NMSolverSetModes), saddles, and failed starts. */
typedef struct {
  PetscInt     nstarts, nminima, nfailed, nsaddles;
  PetscInt     nself_contact;             /* converged states whose meridian meets itself: with the failed ones */
  NMMinimum   *minima, *failed, *saddles; /* saddles: converged stationary states with a negative Hessian eigenvalue */
  char         tao_type[64];
  PetscBool    polish;
  PetscReal    solve_time;
  NMRichardson richardson; /* computed only by NMSolverSolveRichardson */
} NMSolveResult;

/* A state read back from a file (NMStoredStateLoad, nemamorph/io.h): the nodal phi
   and psi at the stored node radii r, on every rank. NMStoredStateFill() puts it on a
   problem's nodes (copied when the nodes are the same, else interpolated linearly) with
   the problem's boundary conditions imposed; as the solver's initial state
   (NMSolverSetInitialState, -initial_state) it is a start of its own. */
typedef struct {
  char       name[64]; /* the start's name: "file:/minima/0" */
  PetscInt   count;    /* nodes (0: none) */
  PetscReal *r, *phi, *psi;
} NMStoredState;

PETSC_EXTERN PetscErrorCode NMStoredStateFill(NMProblem, const NMStoredState *, Vec);
PETSC_EXTERN PetscErrorCode NMStoredStateCopy(const NMStoredState *, NMStoredState *);
PETSC_EXTERN PetscErrorCode NMStoredStateDestroy(NMStoredState *);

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
PETSC_EXTERN PetscErrorCode NMSolverSetProgress(NMSolver, PetscBool);
PETSC_EXTERN PetscErrorCode NMSolverSetInitialState(NMSolver, const NMStoredState *);
PETSC_EXTERN PetscErrorCode NMSolverSetModes(NMSolver, PetscInt, const PetscInt[], NMCoreModel);
PETSC_EXTERN PetscErrorCode NMModesCheckProblem(NMProblem, PetscInt, const PetscInt[]);
PETSC_EXTERN PetscErrorCode NMMinimumCheckModes(NMProblem, const NMStabilityOptions *, PetscInt, const PetscInt[], NMCoreModel, NMMinimum *);
PETSC_EXTERN PetscErrorCode NMSolverDestroy(NMSolver *);
PETSC_EXTERN PetscErrorCode NMSolveResultDestroy(NMSolveResult *);
PETSC_EXTERN PetscErrorCode NMSolverSolveRichardson(NMSolver, NMProblem, PetscInt, NMSolveResult *);
PETSC_EXTERN PetscErrorCode NMRichardsonExtrapolate(PetscReal, PetscReal, PetscInt, PetscReal *, PetscReal *);
PETSC_EXTERN PetscErrorCode NMRichardsonCheckParams(MPI_Comm, const NMParams *, PetscInt);

/* The same-state rule (NMSameState): energies to this relative tolerance, nodal
   fields to this absolute one (radians, max norm). */
#define NM_SAME_ENERGY_RTOL 1e-7
#define NM_SAME_FIELD_ATOL 1e-3
PETSC_EXTERN PetscErrorCode NMSameState(MPI_Comm, PetscReal, const PetscScalar *, PetscReal, const PetscScalar *, PetscInt, PetscBool *);
PETSC_EXTERN PetscErrorCode NMSaddleEscapeStart(Vec, Vec, PetscInt, Vec, PetscBool *);
PETSC_EXTERN PetscErrorCode NMLabelState(const NMProfile *, char *, size_t);

#endif
