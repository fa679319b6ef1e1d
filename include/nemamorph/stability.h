/* Linear stability: the spectrum of the Hessian of the discrete energy, restricted
   to the free unknowns, as a generalized problem H v = lambda M v with the lumped
   area mass matrix M (docs/stability.md). */
#ifndef NEMAMORPH_STABILITY_H
#define NEMAMORPH_STABILITY_H

#include "nemamorph/problem.h"

typedef enum { NM_BLOCK_SHAPE, NM_BLOCK_DIRECTOR, NM_BLOCK_MIXED } NMBlock;
PETSC_EXTERN const char *const NMBlocks[];

/* unknown: the spectrum did not converge and what it found does not decide (docs/stability.md) */
typedef enum { NM_STABLE, NM_MARGINAL, NM_UNSTABLE, NM_UNKNOWN } NMVerdict;
PETSC_EXTERN const char *const NMVerdicts[];

/* The lowest eigenpairs of a state. Eigenvalues ascending; modes live on the full
   DMDA layout (zero at fixed unknowns). */
typedef struct {
  PetscInt   nconv;
  PetscReal *eigenvalues, *residuals;
  NMBlock   *blocks;
  Vec       *modes;
  PetscReal  lambda_min, lambda_min_shape, lambda_min_director; /* NaN when the block is absent */
  PetscReal  coupling_norm;                                     /* Frobenius norm of the shape-director block of H */
  PetscBool  decoupled;                                         /* the two blocks were solved separately */
  PetscInt   below_count;                                       /* eigenvalues below the lowest one found (Sylvester count): 0 when none was missed */
  PetscInt   failed_blocks;                                     /* blocks for which SLEPc converged no eigenpair */
  PetscBool  converged;                                         /* every block found its lowest eigenpairs: no failed block, nothing missed below */
  PetscReal  marginal_tol;
  NMVerdict  verdict;
  PetscReal  hessian_time, eigen_time; /* seconds: assembly; restriction, SLEPc solves and Sylvester checks */
} NMSpectrum;

/* Settings of a spectrum computation, from -stability_* options. */
typedef struct {
  PetscInt    nev;
  PetscReal   marginal_tol;
  PetscReal   decouple_tol;
  PetscBool   shape_only; /* when decoupled, solve only the shape block */
  const char *eps_prefix; /* the eigen-solver's options prefix: "stability_" reads -stability_eps_type, -stability_st_type (NULL: none) */
} NMStabilityOptions;

PETSC_EXTERN PetscErrorCode NMFlatShapeEigenvalue(MPI_Comm, const NMParams *, PetscReal *);
/* How a threshold search ended (NMThresholdStatuses: converged, no_crossing, eigen_not_converged, max_iterations). */
typedef enum { NM_THRESHOLD_CONVERGED, NM_THRESHOLD_NO_CROSSING, NM_THRESHOLD_EIGEN_NOT_CONVERGED, NM_THRESHOLD_MAX_ITERATIONS } NMThresholdStatus;
PETSC_EXTERN const char *const NMThresholdStatuses[];

PETSC_EXTERN PetscErrorCode NMThresholdFind(MPI_Comm, const NMParams *, NMParamName, const PetscReal range[2], PetscReal tol, PetscReal *critical, NMThresholdStatus *status);
PETSC_EXTERN PetscReal      NMThresholdAnalytic(const NMParams *, NMParamName, const PetscReal range[2]);

/* The core r < Delta of the modes m >= 1 (-core_model, docs/stability.md): projected, a
   disc of radius Delta in projection whose cap is the linearized-bending minimizer matched
   in height and slope at Delta (at m = 0 the cap of model.md); intrinsic, a core of fixed
   in-surface radius (nm_mode_core_intrinsic_hessian adds the ring the annulus gains). */
typedef enum { NM_CORE_PROJECTED, NM_CORE_INTRINSIC } NMCoreModel;
PETSC_EXTERN const char *const NMCoreModels[];

/* One block (shape, director, or mixed when they couple on a solved state) of one
   angular mode m of the flat or a solved axisymmetric state (modes.c):
   its lowest eigenvalues, ascending, with the zero modes (rigid motions the boundary
   conditions allow) removed and counted. For m >= 1 every eigenvalue has the cos and
   the sin copy: multiplicity 2, each reported once. */
typedef struct {
  PetscInt   m;
  NMBlock    block;
  PetscInt   nconv, multiplicity, zero_modes, below_count;
  PetscReal *eigenvalues;
  PetscBool  cos_sin_coupled; /* a spiral: the cos and sin parts were solved together */
  PetscReal  coupling;        /* Frobenius norm of the mode's shape-director block over that of its Hessian (0 on the flat state) */
  PetscBool  converged;
  NMVerdict  verdict;
} NMModeBlock;

typedef struct {
  PetscInt     nblocks;
  NMModeBlock *blocks;
  NMCoreModel  core;
  PetscBool    solved;    /* the modes of a solved axisymmetric state (else of the flat state) */
  PetscBool    converged; /* every block converged */
  NMVerdict    verdict;   /* stable only if every block of every requested m is */
  PetscReal    time;      /* seconds: assembly and solves of every mode */
} NMModeSpectrum;

/* The flat state's lowest shape eigenvalue of angular mode m, and where it crosses zero
   over a parameter range (threshold -stability_modes; src/stability/threshold.c). */
PETSC_EXTERN PetscErrorCode NMFlatModeShapeEigenvalue(MPI_Comm, const NMParams *, PetscInt, NMCoreModel, PetscReal *);
PETSC_EXTERN PetscErrorCode NMThresholdFindMode(MPI_Comm, const NMParams *, NMParamName, const PetscReal range[2], PetscReal tol, PetscInt m, NMCoreModel, PetscReal *critical, NMThresholdStatus *status);

PETSC_EXTERN PetscErrorCode NMModesFromOptions(MPI_Comm, PetscBool *, PetscInt *, PetscInt **, NMCoreModel *);
PETSC_EXTERN PetscErrorCode NMModeSpectrumCompute(NMProblem, Vec, const NMStabilityOptions *, PetscInt, const PetscInt[], NMCoreModel, NMModeSpectrum *);
PETSC_EXTERN PetscErrorCode NMModeSpectrumDestroy(NMModeSpectrum *);
PETSC_EXTERN PetscErrorCode NMModeHessian(NMProblem, Vec, PetscInt, NMCoreModel, DM *, Mat *, Vec *);

PETSC_EXTERN PetscErrorCode NMStabilityOptionsSetDefaults(NMStabilityOptions *);
PETSC_EXTERN PetscErrorCode NMStabilityOptionsFromOptions(MPI_Comm, NMStabilityOptions *);
PETSC_EXTERN PetscErrorCode NMStabilityOptionsFromOptionsWithPrefix(MPI_Comm, const char *, NMStabilityOptions *);
PETSC_EXTERN PetscErrorCode NMSpectrumCheckEPSOptions(MPI_Comm, const char *);
PETSC_EXTERN PetscErrorCode NMSpectrumCompute(NMProblem, Vec, const NMStabilityOptions *, NMSpectrum *);
PETSC_EXTERN PetscErrorCode NMSpectrumDestroy(NMSpectrum *);
PETSC_EXTERN PetscErrorCode NMSpectrumCountBelow(NMProblem, Vec, const NMStabilityOptions *, PetscReal, PetscInt *);

/* How the stability of a converged state is decided (-sweep_check): by its lowest
   eigenvalue (NMSpectrumCompute, SLEPc), or by Sylvester's count of the eigenvalues
   below -marginal_tol (NMSpectrumCountBelow), the spectrum then computed only for the
   states the count finds unstable (docs/stability.md). */
typedef enum { NM_CHECK_SPECTRUM, NM_CHECK_INERTIA } NMStabilityCheck;
PETSC_EXTERN const char *const NMStabilityChecks[];

#endif
