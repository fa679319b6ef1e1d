/* The table of nemamorph's options outside the scene (the scene's are in the
   scene-parameter table of src/problem/params.c). Each is still registered where it
   is read, with its help string; tests/cli/options_doc.py fails when -help and this
   table (or docs/options.md) disagree. */
#include <stdlib.h>
#include <string.h>

#include "nemamorph/private/optionstable.h"

const char *const NMOptionKinds[]        = {"flag", "real", "int", "enum", "string", "NMOptionKind", "NM_OPTION_", NULL};
const char *const NMOptionSources[]      = {"scene", "command", "tao_type", "petsc", "NMOptionSource", "NM_OPTION_", NULL};
const char *const NMOptionCommandNames[] = {"solve", "stability", "threshold", "analytic", "sweep", NULL};

/* The commands that solve (multi-start, TAO, spectra). */
#define NM_CMD_SOLVERS (NM_CMD_SOLVE | NM_CMD_STABILITY | NM_CMD_SWEEP)

static const NMOptionInfo options[] = {
    /* output of the commands */
    {"-summary_format", NM_OPTION_ENUM, NM_OPTION_COMMAND, NM_CMD_ALL, PETSC_FALSE},
    {"-output", NM_OPTION_STRING, NM_OPTION_COMMAND, NM_CMD_SOLVE | NM_CMD_STABILITY, PETSC_FALSE},
    {"-output_xdmf", NM_OPTION_STRING, NM_OPTION_COMMAND, NM_CMD_SOLVE, PETSC_FALSE},
    {"-strict", NM_OPTION_FLAG, NM_OPTION_COMMAND, NM_CMD_SOLVE | NM_CMD_STABILITY | NM_CMD_THRESHOLD, PETSC_FALSE},
    /* multi-start (src/solve) */
    {"-starts", NM_OPTION_STRING, NM_OPTION_COMMAND, NM_CMD_SOLVERS, PETSC_FALSE},
    {"-start_phases", NM_OPTION_STRING, NM_OPTION_COMMAND, NM_CMD_SOLVERS, PETSC_FALSE},
    {"-start_amplitude", NM_OPTION_REAL, NM_OPTION_COMMAND, NM_CMD_SOLVERS, PETSC_FALSE},
    {"-solve_polish", NM_OPTION_FLAG, NM_OPTION_COMMAND, NM_CMD_SOLVERS, PETSC_FALSE},
    {"-solve_stability", NM_OPTION_FLAG, NM_OPTION_COMMAND, NM_CMD_SOLVERS, PETSC_FALSE},
    {"-solve_escape_saddles", NM_OPTION_FLAG, NM_OPTION_COMMAND, NM_CMD_SOLVERS, PETSC_FALSE},
    {"-solve_reduce_phase", NM_OPTION_FLAG, NM_OPTION_COMMAND, NM_CMD_SOLVERS, PETSC_FALSE},
    {"-grid_sequence", NM_OPTION_INT, NM_OPTION_COMMAND, NM_CMD_SOLVERS, PETSC_FALSE},
    {"-solve_reuse_tao", NM_OPTION_FLAG, NM_OPTION_COMMAND, NM_CMD_SOLVERS, PETSC_FALSE},
    /* spectra (src/stability) */
    {"-stability_nev", NM_OPTION_INT, NM_OPTION_COMMAND, NM_CMD_SOLVERS, PETSC_FALSE},
    {"-stability_marginal_tol", NM_OPTION_REAL, NM_OPTION_COMMAND, NM_CMD_SOLVERS, PETSC_FALSE},
    {"-stability_state", NM_OPTION_ENUM, NM_OPTION_COMMAND, NM_CMD_STABILITY, PETSC_FALSE},
    /* threshold */
    {"-threshold_param", NM_OPTION_ENUM, NM_OPTION_COMMAND, NM_CMD_THRESHOLD, PETSC_FALSE},
    {"-threshold_range", NM_OPTION_STRING, NM_OPTION_COMMAND, NM_CMD_THRESHOLD, PETSC_FALSE},
    {"-threshold_tol", NM_OPTION_REAL, NM_OPTION_COMMAND, NM_CMD_THRESHOLD, PETSC_FALSE},
    {"-threshold_core_radii", NM_OPTION_STRING, NM_OPTION_COMMAND, NM_CMD_THRESHOLD, PETSC_FALSE},
    {"-threshold_scan", NM_OPTION_STRING, NM_OPTION_COMMAND, NM_CMD_THRESHOLD, PETSC_FALSE},
    /* analytic */
    {"-analytic_table", NM_OPTION_FLAG, NM_OPTION_COMMAND, NM_CMD_ANALYTIC, PETSC_FALSE},
    {"-bio_kB", NM_OPTION_REAL, NM_OPTION_COMMAND, NM_CMD_ANALYTIC, PETSC_FALSE},
    {"-bio_sigma", NM_OPTION_REAL, NM_OPTION_COMMAND, NM_CMD_ANALYTIC, PETSC_FALSE},
    {"-bio_k", NM_OPTION_REAL, NM_OPTION_COMMAND, NM_CMD_ANALYTIC, PETSC_FALSE},
    {"-bio_h", NM_OPTION_REAL, NM_OPTION_COMMAND, NM_CMD_ANALYTIC, PETSC_FALSE},
    {"-bio_R", NM_OPTION_REAL, NM_OPTION_COMMAND, NM_CMD_ANALYTIC, PETSC_FALSE},
    /* sweep: parameter space (src/sweep/grid.c) */
    {"-sweep_solve", NM_OPTION_ENUM, NM_OPTION_COMMAND, NM_CMD_SWEEP, PETSC_FALSE},
    {"-sweep_space", NM_OPTION_ENUM, NM_OPTION_COMMAND, NM_CMD_SWEEP, PETSC_FALSE},
    {"-sweep_param", NM_OPTION_ENUM, NM_OPTION_COMMAND, NM_CMD_SWEEP, PETSC_FALSE},
    {"-sweep_range", NM_OPTION_STRING, NM_OPTION_COMMAND, NM_CMD_SWEEP, PETSC_FALSE},
    {"-sweep_points", NM_OPTION_INT, NM_OPTION_COMMAND, NM_CMD_SWEEP, PETSC_FALSE},
    {"-sweep_param2", NM_OPTION_ENUM, NM_OPTION_COMMAND, NM_CMD_SWEEP, PETSC_FALSE},
    {"-sweep_range2", NM_OPTION_STRING, NM_OPTION_COMMAND, NM_CMD_SWEEP, PETSC_FALSE},
    {"-sweep_points2", NM_OPTION_INT, NM_OPTION_COMMAND, NM_CMD_SWEEP, PETSC_FALSE},
    {"-sweep_step", NM_OPTION_REAL, NM_OPTION_COMMAND, NM_CMD_SWEEP, PETSC_FALSE},
    {"-sweep_sum", NM_OPTION_REAL, NM_OPTION_COMMAND, NM_CMD_SWEEP, PETSC_FALSE},
    {"-sweep_reverse", NM_OPTION_FLAG, NM_OPTION_COMMAND, NM_CMD_SWEEP, PETSC_FALSE},
    {"-sweep_segment", NM_OPTION_INT, NM_OPTION_COMMAND, NM_CMD_SWEEP, PETSC_FALSE},
    {"-sweep_starts", NM_OPTION_ENUM, NM_OPTION_COMMAND, NM_CMD_SWEEP, PETSC_FALSE},
    {"-sweep_branches", NM_OPTION_INT, NM_OPTION_COMMAND, NM_CMD_SWEEP, PETSC_FALSE},
    {"-sweep_flat_stability", NM_OPTION_FLAG, NM_OPTION_COMMAND, NM_CMD_SWEEP, PETSC_FALSE},
    /* sweep: output, journal and progress (src/cli/sweep.c) */
    {"-sweep_output", NM_OPTION_STRING, NM_OPTION_COMMAND, NM_CMD_SWEEP, PETSC_FALSE},
    {"-sweep_journal", NM_OPTION_STRING, NM_OPTION_COMMAND, NM_CMD_SWEEP, PETSC_FALSE},
    {"-sweep_resume", NM_OPTION_FLAG, NM_OPTION_COMMAND, NM_CMD_SWEEP, PETSC_FALSE},
    {"-sweep_overwrite", NM_OPTION_FLAG, NM_OPTION_COMMAND, NM_CMD_SWEEP, PETSC_FALSE},
    {"-sweep_quiet", NM_OPTION_FLAG, NM_OPTION_COMMAND, NM_CMD_SWEEP, PETSC_FALSE},
    /* the TAO type nmanneal (src/solve/anneal.c) */
    {"-tao_nmanneal_t0", NM_OPTION_REAL, NM_OPTION_TAO_TYPE, NM_CMD_SOLVERS, PETSC_FALSE},
    {"-tao_nmanneal_tmin", NM_OPTION_REAL, NM_OPTION_TAO_TYPE, NM_CMD_SOLVERS, PETSC_FALSE},
    {"-tao_nmanneal_cooling", NM_OPTION_REAL, NM_OPTION_TAO_TYPE, NM_CMD_SOLVERS, PETSC_FALSE},
    {"-tao_nmanneal_steps", NM_OPTION_INT, NM_OPTION_TAO_TYPE, NM_CMD_SOLVERS, PETSC_FALSE},
    {"-tao_nmanneal_amplitude", NM_OPTION_REAL, NM_OPTION_TAO_TYPE, NM_CMD_SOLVERS, PETSC_FALSE},
    {"-tao_nmanneal_seed", NM_OPTION_INT, NM_OPTION_TAO_TYPE, NM_CMD_SOLVERS, PETSC_FALSE},
    /* PETSc's, checked by nemamorph: the TAO types (an unknown one fails at once), and
       TAO's tolerances and limits, which PETSc takes silently when negative, nan or inf */
    {"-tao_type", NM_OPTION_STRING, NM_OPTION_PETSC, NM_CMD_SOLVERS, PETSC_FALSE},
    {"-polish_tao_type", NM_OPTION_STRING, NM_OPTION_PETSC, NM_CMD_SOLVERS, PETSC_FALSE},
    {"-tao_gatol", NM_OPTION_REAL, NM_OPTION_PETSC, NM_CMD_SOLVERS, PETSC_TRUE},
    {"-tao_grtol", NM_OPTION_REAL, NM_OPTION_PETSC, NM_CMD_SOLVERS, PETSC_TRUE},
    {"-tao_gttol", NM_OPTION_REAL, NM_OPTION_PETSC, NM_CMD_SOLVERS, PETSC_TRUE},
    {"-polish_tao_gatol", NM_OPTION_REAL, NM_OPTION_PETSC, NM_CMD_SOLVERS, PETSC_TRUE},
    {"-polish_tao_grtol", NM_OPTION_REAL, NM_OPTION_PETSC, NM_CMD_SOLVERS, PETSC_TRUE},
    {"-polish_tao_gttol", NM_OPTION_REAL, NM_OPTION_PETSC, NM_CMD_SOLVERS, PETSC_TRUE},
    {"-tao_max_it", NM_OPTION_INT, NM_OPTION_PETSC, NM_CMD_SOLVERS, PETSC_TRUE},
    {"-tao_max_funcs", NM_OPTION_INT, NM_OPTION_PETSC, NM_CMD_SOLVERS, PETSC_TRUE},
    {"-polish_tao_max_it", NM_OPTION_INT, NM_OPTION_PETSC, NM_CMD_SOLVERS, PETSC_TRUE},
    {"-polish_tao_max_funcs", NM_OPTION_INT, NM_OPTION_PETSC, NM_CMD_SOLVERS, PETSC_TRUE},
};

/*
  NMOptionsTableGet - the options of nemamorph outside the scene, and the PETSc
  options it checks. Not collective.

  Output:
+ n     - the number of entries
- table - the entries
*/
PetscErrorCode NMOptionsTableGet(PetscInt *n, const NMOptionInfo **table)
{
  PetscFunctionBeginUser;
  *n     = (PetscInt)(sizeof(options) / sizeof(options[0]));
  *table = options;
  PetscFunctionReturn(PETSC_SUCCESS);
}

/*
  NMOptionsCheckNumbers - every option of `names` that is given must carry a number
  (an integer when `integer`): PETSc's own message for "-n abc" does not name the
  option, and a missing value ("-kB -sigma 1") would silently keep the default.
*/
PetscErrorCode NMOptionsCheckNumbers(MPI_Comm comm, const char *const names[], PetscBool integer)
{
  PetscFunctionBeginUser;
  for (const char *const *name = names; *name; name++) {
    char      value[256] = "", *end;
    PetscBool set;
    PetscCall(PetscOptionsGetString(NULL, NULL, *name, value, sizeof(value), &set));
    if (!set) continue;
    PetscCheck(value[0], comm, PETSC_ERR_USER_INPUT, "Option %s needs a value", *name);
    if (integer) (void)strtol(value, &end, 10);
    else (void)strtod(value, &end);
    PetscCheck(end != value && *end == '\0', comm, PETSC_ERR_USER_INPUT, "Option %s needs %s (got \"%s\")", *name, integer ? "an integer" : "a number", value);
  }
  PetscFunctionReturn(PETSC_SUCCESS);
}

/*
  NMOptionsTableCheckNumbers - every number of the table (outside the scene) whose name
  starts with prefix, nemamorph's (petsc false) or the PETSc ones nemamorph checks
  (true), must parse when given: the reals first, then the integers. Collective.
*/
PetscErrorCode NMOptionsTableCheckNumbers(MPI_Comm comm, const char *prefix, PetscBool petsc)
{
  const PetscInt n = (PetscInt)(sizeof(options) / sizeof(options[0]));
  const char    *names[sizeof(options) / sizeof(options[0]) + 1];
  const size_t   len = strlen(prefix);

  PetscFunctionBeginUser;
  for (int integer = 0; integer < 2; integer++) {
    PetscInt m = 0;
    for (PetscInt k = 0; k < n; k++)
      if (options[k].kind == (integer ? NM_OPTION_INT : NM_OPTION_REAL) && (options[k].source == NM_OPTION_PETSC) == petsc && !strncmp(options[k].name, prefix, len)) names[m++] = options[k].name;
    names[m] = NULL;
    PetscCall(NMOptionsCheckNumbers(comm, names, (PetscBool)integer));
  }
  PetscFunctionReturn(PETSC_SUCCESS);
}
