/* Parameter sweeps (phase diagrams): a grid of scenes over one or two parameters,
   each point solved with multi-start plus continuation along its row, distributed
   over MPI ranks by rows, with a crash-safe journal and one HDF5 file (docs/sweep.md). */
#ifndef NEMAMORPH_SWEEP_H
#define NEMAMORPH_SWEEP_H

#include "nemamorph/solve.h"

/* The parameter spaces of -sweep_space. */
typedef enum { NM_SWEEP_LINE, NM_SWEEP_RATIO, NM_SWEEP_SIMPLEX, NM_SWEEP_TRIANGLE } NMSweepSpace;
PETSC_EXTERN const char *const NMSweepSpaces[];

/* A line or a ratio sweep varies any NMParamName (k: one constant, k1 = k2 = k3 = k/3);
   NMSweepParams is NMParamNames. */
PETSC_EXTERN const char *const *const NMSweepParams;

/* Where the multi-start runs: at every point; or at each row's first point only (and
   wherever continuation does not end on a stable minimum), continuing the answer
   (first) or every branch found (track). */
typedef enum { NM_SWEEP_STARTS_FULL, NM_SWEEP_STARTS_FIRST, NM_SWEEP_STARTS_TRACK } NMSweepStarts;
PETSC_EXTERN const char *const NMSweepStartModes[];

/* How every point is evaluated (-sweep_solve): solved numerically (multi-start and
   continuation), or only the paper's closed forms (src/analytic) at the scene's core
   radius, or in the limit Delta -> 0 (SI Section 2.4: the tension drops out). */
typedef enum { NM_SWEEP_SOLVE_NUMERIC, NM_SWEEP_SOLVE_ANALYTIC, NM_SWEEP_SOLVE_ANALYTIC_DELTA0 } NMSweepSolve;
PETSC_EXTERN const char *const NMSweepSolveModes[];

/* The most angular modes a sweep takes (-stability_modes). */
#define NM_SWEEP_MAX_MODES 64

/* What a sweep covers and how each point is solved (-sweep_* options). */
typedef struct {
  NMSweepSolve     solve;
  NMSweepSpace     space;
  NMParamName      param, param2;
  PetscReal        range[2], range2[2];
  PetscInt         points, points2;
  PetscReal        step, sum;
  PetscInt         segment; /* split rows into segments of at most this many points (0: whole rows) */
  PetscBool        reverse; /* run every row from its last point to its first */
  NMSweepStarts    starts;
  PetscInt         branches; /* track: continue at most this many lowest minima of a neighbour (0: all) */
  PetscBool        flat_stability;
  NMStabilityCheck check;                             /* -sweep_check: how every solved state's stability is decided */
  PetscBool        store_fields;                      /* -sweep_store_fields: keep every answer's state, /fields/K of the file */
  char             initial_state[PETSC_MAX_PATH_LEN]; /* -sweep_initial_state FILE.h5[:GROUP] ("": none) */
  PetscInt         nmodes;                            /* -stability_modes: the angular modes of every answer (0: none) */
  PetscInt         modes[NM_SWEEP_MAX_MODES];
  NMCoreModel      core; /* -core_model */
} NMSweepSpec;

/* The values stored per point: the scene's stored parameters, value v being
   NMParamsGetValue(p, v), named NMSweepValueNames[v] (that is NMParamNames[v]). */
enum { NM_SWEEP_NVALUES = NM_PARAM_NSTORED };
PETSC_EXTERN const char *const *const NMSweepValueNames;

/* The closed forms recorded per point in every sweep file (NMSweepAnalyticValues),
   in this order (NMSweepAnalyticNames; docs/sweep.md). */
enum { NM_SWEEP_A_PHASE, NM_SWEEP_A_CONE_SLOPE2, NM_SWEEP_A_CONE_HEIGHT, NM_SWEEP_A_EQ5_MARGIN, NM_SWEEP_A_EQ6_MARGIN, NM_SWEEP_A_STABILITY_MARGIN, NM_SWEEP_NANALYTIC };
PETSC_EXTERN const char *const NMSweepAnalyticNames[];

/* The points of a sweep, stored row after row: point p of row r is row_start[r] + p.
   Every rank builds the same grid from the same options. */
typedef struct {
  PetscInt   npoints, nrows;
  PetscInt  *row_start; /* nrows + 1 */
  NMParams  *params;    /* npoints scenes */
  PetscReal *values;    /* npoints x NM_SWEEP_NVALUES */
  PetscReal *axes;      /* npoints x 2: the plot coordinates (axis_names) */
  char       axis_names[2][32];
  char       description[512]; /* one line, e.g. "simplex k1 + k2 + k3 = 1, step 0.1" */
} NMSweepGrid;

/* One state found at a point: the summary numbers of an NMMinimum. */
typedef struct {
  PetscReal energy, apex_height, psi_center, psi_edge, lambda_min;
  PetscBool converged, stable;
  char      state[64];
  char      start[64]; /* the start, "forward" or "backward" (continuation) */
} NMSweepState;

/* The kept state of a point's answer (-sweep_store_fields, NMSweepRecord.fields): a
   head of NM_SWEEP_FIELD_HEAD reals, the summary numbers of its NMMinimum that a
   NMSweepState lacks, then its 2 (n + 1) nodal values (phi, psi per node, the DMDA
   layout). */
enum { NM_SWEEP_FIELD_REASON, NM_SWEEP_FIELD_ITERATIONS, NM_SWEEP_FIELD_GAUGE_LIMITED, NM_SWEEP_FIELD_PHI_CORE, NM_SWEEP_FIELD_MAX_ABS_PHI, NM_SWEEP_FIELD_HEAD };

/* The result of one point: the answer (lowest stable converged state; else the
   lowest saddle; else the lowest failed solve), every distinct stable minimum found
   (lowest energy first), the flat state's lowest shape eigenvalue (NaN when not
   computed) and the solve time (seconds, forward and backward passes). */
typedef struct {
  PetscInt      index, row, pos;
  PetscReal     values[NM_SWEEP_NVALUES];
  NMSweepState  best;
  PetscReal     lambda_min_shape, solve_time;
  PetscInt      nminima;
  NMSweepState *minima;
  PetscReal    *fields;           /* -sweep_store_fields: the answer's state (NM_SWEEP_FIELD_HEAD + 2 (n + 1) reals); NULL when not kept */
  PetscBool     modes;            /* -stability_modes: the answer's angular modes were asked for (best.stable then accounts for them) */
  PetscReal     modes_lambda_min; /* lowest eigenvalue over every block of every requested m (NaN: not computed) */
  PetscInt      modes_m_min;      /* its m (-1: not computed) */
} NMSweepRecord;

/* How a sweep runs and where it writes (-sweep_output and the journal options). */
typedef struct {
  char      output[PETSC_MAX_PATH_LEN];
  char      journal[PETSC_MAX_PATH_LEN];
  PetscBool resume, overwrite, quiet;
} NMSweepRunOptions;

/* What a finished sweep reports. */
typedef struct {
  PetscInt    npoints, nrows, resumed_points, solved_points;
  PetscInt    converged, stable, failed, errors; /* answers: converged, stable minima, not converged, solver errors */
  PetscInt    modes_unstable;                    /* -stability_modes: answers that are axisymmetric minima but unstable at a requested m */
  PetscReal   wall_time;
  PetscMPIInt nranks;
} NMSweepSummary;

PETSC_EXTERN PetscErrorCode NMSweepSpecSetFromOptions(MPI_Comm, const NMParams *, NMSweepSpec *);
PETSC_EXTERN PetscErrorCode NMSweepGridCreate(MPI_Comm, const NMSweepSpec *, const NMParams *, NMSweepGrid *);
PETSC_EXTERN PetscErrorCode NMSweepGridDestroy(NMSweepGrid *);
PETSC_EXTERN PetscErrorCode NMSweepFlatPhase(const NMParams *, PetscReal *);
PETSC_EXTERN PetscErrorCode NMSweepAnalyticValues(const NMParams *, PetscBool delta0, PetscReal values[]);

/* Solve the points [first, first + count) of the grid (one segment of a row) in order
   with continuation, on PETSC_COMM_SELF; `poll` (may be NULL) is called after every
   solve so that a caller can serve messages. records[] get count entries. `seed`
   (NULL: none; -sweep_initial_state) is a state of 2 (n + 1) nodal values that the
   first point is continued from, as the others from their neighbour. */
#define NM_SWEEP_SEED_START "initial state" /* the start label of a solve from the seed */
typedef PetscErrorCode (*NMSweepPoll)(void *ctx, PetscBool point_done);
PETSC_EXTERN PetscErrorCode NMSweepSolveSegment(NMSolver, const NMSweepSpec *, const NMSweepGrid *, PetscInt first, PetscInt count, const PetscScalar *seed, NMSweepRecord *records, NMSweepPoll poll, void *ctx);
PETSC_EXTERN PetscErrorCode NMSweepRecordReset(NMSweepRecord *);

/* The journal: one JSON line per finished point (docs/sweep.md). */
PETSC_EXTERN PetscErrorCode NMSweepRecordFormat(const NMSweepRecord *, char **line);
PETSC_EXTERN PetscErrorCode NMSweepRecordParse(const char *line, NMSweepRecord *, PetscBool *ok);

/* The whole sweep over the ranks of comm; rank 0 gathers, journals and writes. */
PETSC_EXTERN PetscErrorCode NMSweepRun(MPI_Comm, const NMSweepSpec *, const NMSweepGrid *, const NMParams *, const NMSweepRunOptions *, NMSweepRecord **records, NMSweepSummary *);
PETSC_EXTERN PetscErrorCode NMSweepRecordsDestroy(PetscInt, NMSweepRecord **);
/* records may be NULL (an analytic sweep): the file then holds the points and the closed forms only. */
PETSC_EXTERN PetscErrorCode NMSweepWriteHDF5(const NMSweepSpec *, const NMSweepGrid *, const NMParams *, const NMSweepRecord *, const char *path);

#endif
