static const char help[] = "Scans one parameter of a scene, solving at every value, and writes the answers to HDF5.\n"
                           "  -scan_param k1|k2|k3|kB|sigma|phase|phase_edge|core_radius|slope  -scan_range a,b  -scan_points N\n"
                           "  -scan_output FILE (default scan.h5); every scene, start and -tao_* option applies.\n\n";

/*
  Example 3: a one-parameter scan. At each of N equally spaced values of one parameter the
  scene is solved from every start; the parameter values, the lowest energy and its apex
  height are written as the datasets /value, /energy, /apex_height of an HDF5 file with
  PETSc's HDF5 viewer (h5dump FILE or h5py read them back).

  Shows: changing a scene parameter (NMParamsSetValue, NMParamsValidate), one problem per
  scene and one solver for all of them, collecting results in PETSc vectors and writing
  them with VecView.

  Run:
    ./ex3 -options_file options/fig2c.opts -n 50 -scan_param k1 -scan_range 0.3,0.6 -scan_points 4
*/
#include <petscviewerhdf5.h>
#include <slepcsys.h>

#include <nemamorph.h>

int main(int argc, char **argv)
{
  static const char *const names[3] = {"value", "energy", "apex_height"};
  NMParams                 params;
  NMParamName              which    = NM_PARAM_K1;
  PetscReal                range[2] = {0.3, 0.6};
  PetscInt                 npoints = 4, nrange = 2;
  char                     output[PETSC_MAX_PATH_LEN] = "scan.h5";
  Vec                      out[3]; /* per scan point: the value, the lowest energy, its apex height */
  PetscViewer              viewer;
  PetscBool                set_range;
  NMSolver                 solver;

  PetscCall(SlepcInitialize(&argc, &argv, NULL, help));
  PetscCall(NMParamsSetDefaults(&params));
  PetscCall(NMParamsSetFromOptions(PETSC_COMM_WORLD, &params));
  PetscCall(NMSolverCreate(PETSC_COMM_WORLD, &solver));
  PetscCall(NMSolverSetFromOptions(solver));
  PetscOptionsBegin(PETSC_COMM_WORLD, NULL, "Example 3: the scan", "");
  PetscCall(PetscOptionsEnum("-scan_param", "Parameter to scan", "", NMParamNames, (PetscEnum)which, (PetscEnum *)&which, NULL));
  PetscCall(PetscOptionsRealArray("-scan_range", "First and last value", "", range, &nrange, &set_range));
  PetscCall(PetscOptionsInt("-scan_points", "Number of values (ends included)", "", npoints, &npoints, NULL));
  PetscCall(PetscOptionsString("-scan_output", "HDF5 file written", "", output, output, sizeof(output), NULL));
  PetscOptionsEnd();
  PetscCheck((!set_range || nrange == 2) && npoints >= 2, PETSC_COMM_WORLD, PETSC_ERR_USER_INPUT, "Option -scan_range needs two values a,b and -scan_points at least 2");
  for (PetscInt j = 0; j < 3; j++) {
    PetscCall(VecCreateMPI(PETSC_COMM_WORLD, PETSC_DECIDE, npoints, &out[j]));
    PetscCall(PetscObjectSetName((PetscObject)out[j], names[j])); /* the dataset's name */
  }

  for (PetscInt k = 0; k < npoints; k++) {
    const PetscReal v = range[0] + (range[1] - range[0]) * k / (npoints - 1);
    NMProblem       prob;
    NMSolveResult   res;

    PetscCall(NMParamsSetValue(&params, which, v));
    PetscCall(NMParamsValidate(PETSC_COMM_WORLD, &params));
    PetscCall(NMProblemCreate(PETSC_COMM_WORLD, &params, &prob));
    PetscCall(NMSolverSolve(solver, prob, &res));
    PetscCheck(res.nminima > 0, PETSC_COMM_WORLD, PETSC_ERR_NOT_CONVERGED, "No start converged to a minimum at %s = %g", NMParamNames[which], (double)v);
    PetscCall(PetscPrintf(PETSC_COMM_WORLD, "%s = %.6f: energy %.12e, %s\n", NMParamNames[which], (double)v, (double)res.minima[0].energy, res.minima[0].state));
    /* every rank sets the same entries (the result is the same on every rank) */
    PetscCall(VecSetValue(out[0], k, v, INSERT_VALUES));
    PetscCall(VecSetValue(out[1], k, res.minima[0].energy, INSERT_VALUES));
    PetscCall(VecSetValue(out[2], k, res.minima[0].apex_height, INSERT_VALUES));
    PetscCall(NMSolveResultDestroy(&res));
    PetscCall(NMProblemDestroy(&prob));
  }

  PetscCall(PetscViewerHDF5Open(PETSC_COMM_WORLD, output, FILE_MODE_WRITE, &viewer));
  for (PetscInt j = 0; j < 3; j++) {
    PetscCall(VecAssemblyBegin(out[j]));
    PetscCall(VecAssemblyEnd(out[j]));
    PetscCall(VecView(out[j], viewer));
    PetscCall(VecDestroy(&out[j]));
  }
  PetscCall(PetscViewerDestroy(&viewer));
  PetscCall(NMSolverDestroy(&solver));
  PetscCall(SlepcFinalize());
  return 0;
}
