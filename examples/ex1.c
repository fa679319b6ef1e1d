static const char help[] = "Solves one scene from every start and prints its distinct minima.\n"
                           "Every scene option of nemamorph (-k1 -k2 -k3 -kB -sigma -core_radius -n ...), the starts\n"
                           "(-starts -start_phases) and every -tao_* option apply.\n\n";

/*
  Example 1: minimize the energy of one scene with nemamorph's multi-start solver.

  Shows: initializing SLEPc (which initializes PETSc; nemamorph initializes itself on first
  use), reading a scene from the options database, building the discretized problem
  (NMProblem), a solver (NMSolver) that reads its options once, solving from every start
  (NMSolverSolve) and reading the minima found, lowest energy first; the same summary and
  HDF5 file as `nemamorph solve` with -ex1_output FILE.

  Run (the paper's Fig. 2c on 200 cells, a conical aster of energy about 7.781):
    ./ex1 -options_file options/fig2c.opts -n 200
    mpiexec -n 2 ./ex1 -options_file options/fig2c.opts -tao_type bnls
*/
#include <slepcsys.h>

#include <nemamorph.h>

int main(int argc, char **argv)
{
  NMParams      params;
  NMProblem     prob;
  NMSolver      solver;
  NMSolveResult res;
  char          output[PETSC_MAX_PATH_LEN] = "";

  PetscCall(SlepcInitialize(&argc, &argv, NULL, help));
  PetscCall(PetscOptionsGetString(NULL, NULL, "-ex1_output", output, sizeof(output), NULL));

  /* The scene: the defaults, then the command line (validated) */
  PetscCall(NMParamsSetDefaults(&params));
  PetscCall(NMParamsSetFromOptions(PETSC_COMM_WORLD, &params));
  PetscCall(NMProblemCreate(PETSC_COMM_WORLD, &params, &prob));

  /* The solver: starts, TAO and saddle-check options, read once */
  PetscCall(NMSolverCreate(PETSC_COMM_WORLD, &solver));
  PetscCall(NMSolverSetFromOptions(solver));

  /* Minimize from every start; res.minima holds the distinct stable minima, lowest first */
  PetscCall(NMSolverSolve(solver, prob, &res));
  PetscCall(PetscPrintf(PETSC_COMM_WORLD, "%" PetscInt_FMT " starts: %" PetscInt_FMT " minima, %" PetscInt_FMT " saddles, %" PetscInt_FMT " failed\n", res.nstarts, res.nminima, res.nsaddles, res.nfailed));
  for (PetscInt k = 0; k < res.nminima; k++) {
    const NMMinimum *m = &res.minima[k];
    PetscCall(PetscPrintf(PETSC_COMM_WORLD, "minimum %" PetscInt_FMT ": energy %.12e apex_height %.8f psi_center %.8f state \"%s\" (from %s)\n", k, (double)m->energy, (double)m->apex_height, (double)m->psi_center, m->state, m->start));
  }

  if (output[0]) PetscCall(NMSolveWriteHDF5(prob, &res, output)); /* docs/output.md */

  PetscCall(NMSolveResultDestroy(&res));
  PetscCall(NMSolverDestroy(&solver));
  PetscCall(NMProblemDestroy(&prob));
  PetscCall(SlepcFinalize());
  return 0;
}
