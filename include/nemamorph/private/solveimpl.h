/* Private declarations of the solve layer: the solver's struct, its TAO solvers with
   nemamorph's stopping tests (tao_setup.c), the starts (starts.c), the multi-start
   (multistart.c), the saddles (saddle.c) and the feedback while it runs (feedback.c). */
#ifndef NEMAMORPH_PRIVATE_SOLVEIMPL_H
#define NEMAMORPH_PRIVATE_SOLVEIMPL_H

#include "nemamorph/solve.h"

typedef enum { NM_START_FLAT, NM_START_CONE, NM_START_DOME, NM_START_POINTY, NM_START_INVERTED } NMStartShape;
PETSC_EXTERN const char *const NMStartShapes[];

/* One start: a tangent-angle profile with its sign and amplitude, and a uniform phase;
   or (stored not NULL) a stored state (-initial_state). */
typedef struct {
  NMStartShape         shape;
  PetscReal            sign, amplitude, phase;
  const NMStoredState *stored;
} NMStart;

/* The start options (-starts, -start_phases, -start_amplitude); the list of a scene
   follows from them and the scene (NMStartListCreate). A longer list of profiles or
   phases than NM_MAX_START_LIST is refused (NMStartOptionsFromOptions). */
#define NM_MAX_START_LIST 16
typedef struct {
  NMStartShape  shapes[NM_MAX_START_LIST];
  PetscReal     phases[NM_MAX_START_LIST], amplitude;
  PetscInt      nshapes, nphases;
  PetscBool     shapes_set; /* -starts was given */
  NMStoredState stored;     /* the initial state (count 0: none; NMSolverSetInitialState) */
} NMStartOptions;

PETSC_INTERN PetscErrorCode NMStartOptionsSetDefaults(NMStartOptions *);
PETSC_INTERN PetscErrorCode NMStartOptionsFromOptions(MPI_Comm, NMStartOptions *);
PETSC_INTERN PetscErrorCode NMStartListCreate(const NMStartOptions *, const NMParams *, NMStart **, PetscInt *);
PETSC_INTERN PetscErrorCode NMStartFill(NMProblem, const NMStart *, Vec);
PETSC_INTERN PetscErrorCode NMStartName(const NMStart *, char *, size_t);

/* The initial Hessian of BLMVM and LMVM (-solve_lmvm_h0, lmvm_h0.c). */
typedef enum { NM_LMVM_H0_HESSIAN, NM_LMVM_H0_SCALAR } NMLMVMH0Type;
PETSC_INTERN const char *const NMLMVMH0Types[];

/* The options of a solve (-solve_*, -grid_sequence). */
typedef struct {
  PetscBool    polish, check, escape; /* Newton polish, saddle check, saddle escapes */
  PetscBool    reduce, reuse;         /* phi-only TAO space, one TAO per role for every start */
  PetscInt     levels;                /* -grid_sequence */
  NMLMVMH0Type lmvm_h0;               /* -solve_lmvm_h0 */
  PetscBool    print_reason;          /* TAO\'s -tao_converged_reason, printed per start by NMMinimize */
} NMSolveOptions;

/* The two roles of a TAO solver in a solve. */
typedef enum { NM_ROLE_PRIMARY, NM_ROLE_POLISH } NMTaoRole;

/* A TAO solver of one problem and one role, and the state of nemamorph's stopping tests. */
typedef struct _n_NMTaoSolver {
  NMProblem prob;
  PetscInt  prob_id; /* the object id of the problem's DM: which problem it serves */
  NMTaoRole role;
  Tao       tao;
  PetscReal best_energy; /* stagnation: lowest energy so far, and its iteration */
  PetscInt  best_it;
  PetscReal floor, floor_gnorm;               /* rounding floor of the gradient, and TAO's gnorm when it was computed */
  PetscInt  run_assemblies, floor_assemblies; /* the problem's Hessian assemblies at the run's start, after the last floor */
  Mat       h0;                               /* BLMVM's initial Hessian (lmvm_h0.c; NULL: PETSc's scaling); TAO owns it */
} NMTaoSolver;

/* The most TAO solvers a solver keeps: both roles on every grid of a -grid_sequence. */
#define NM_MAX_TAO_SOLVERS 64

struct _n_NMSolver {
  MPI_Comm           comm;
  NMSolveOptions     opt;
  NMStartOptions     starts;
  NMStabilityOptions stability; /* of the saddle check (nev 1) */
  NMStabilityCheck   check;     /* how the saddle check decides (NMSolverSetStabilityCheck) */
  PetscInt           bound_id;  /* the DM id of the problem the TAO solvers serve (-1: none) */
  PetscInt           ntao;
  NMTaoSolver       *tao[NM_MAX_TAO_SOLVERS]; /* of the bound problem and its coarse problems */
  PetscBool          progress;                /* a progress line per start on stderr (NMSolverSetProgress) */
  PetscInt           nmodes;                  /* -stability_modes of every distinct minimum (NMSolverSetModes; 0: none) */
  PetscInt          *modes;
  NMCoreModel        core;
};

/* The feedback of one multi-start (feedback.c): the monitor headers and the progress
   lines, held until the solve has run long enough to print them. */
#define NM_PROGRESS_LINE 256
typedef struct {
  PetscBool enabled; /* progress lines at all */
  PetscInt  nstarts, nheld, nprinted;
  PetscReal t0;
  char (*held)[NM_PROGRESS_LINE];
} NMFeedback;

PETSC_INTERN PetscErrorCode NMFeedbackBegin(NMSolver, PetscInt, NMFeedback *);
PETSC_INTERN PetscErrorCode NMFeedbackStartBegin(NMSolver, NMProblem, NMFeedback *, PetscInt, const char *);
PETSC_INTERN PetscErrorCode NMFeedbackStartEnd(NMSolver, NMFeedback *, PetscInt, const NMMinimum *);
PETSC_INTERN PetscErrorCode NMFeedbackEnd(NMFeedback *);

PETSC_INTERN PetscErrorCode NMSolverBind(NMSolver, NMProblem);
PETSC_INTERN PetscErrorCode NMSolverResetTao(NMSolver);
PETSC_INTERN PetscErrorCode NMSolverCheckGridSequence(NMSolver, NMProblem);
PETSC_INTERN PetscErrorCode NMTaoSolverGet(NMSolver, NMProblem, NMTaoRole, NMTaoSolver **);
PETSC_INTERN PetscErrorCode NMTaoSolverRun(NMSolver, NMProblem, NMTaoRole, NMMinimum *);
PETSC_INTERN PetscErrorCode NMTaoSolverDestroy(NMTaoSolver **);
PETSC_INTERN PetscErrorCode NMTaoSolverSetUpH0(NMSolver, NMTaoSolver *);
PETSC_INTERN PetscErrorCode NMTaoSolverRefreshH0(NMTaoSolver *, Vec);

PETSC_INTERN PetscErrorCode NMMinimize(NMSolver, NMProblem, NMMinimum *);
PETSC_INTERN PetscErrorCode NMReflectIntoBounds(NMProblem, Vec);
PETSC_INTERN PetscErrorCode NMKeepDistinct(NMMinimum *, PetscInt *, NMMinimum *, PetscBool *);
PETSC_INTERN PetscErrorCode NMClassify(NMSolver, NMProblem, NMMinimum *, Vec *);
PETSC_INTERN PetscErrorCode NMSeparateSaddles(NMSolver, NMProblem, NMSolveResult *);
PETSC_INTERN PetscErrorCode NMCheckMinimaModes(NMSolver, NMProblem, NMSolveResult *);

#endif
