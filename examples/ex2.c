static const char help[] = "Prints the lowest Hessian eigenvalues of the flat state (its stability spectrum).\n"
                           "Scene options as for nemamorph stability (-phase: the flat state's uniform phase),\n"
                           "-stability_nev and the other -stability_* options, SLEPc's under -stability_ (-stability_eps_type).\n\n";

/*
  Example 2: is the flat membrane stable? The lowest eigenvalues of the Hessian of the
  discrete energy at the flat state phi = 0, psi = phase, on the free unknowns, as the
  generalized problem H v = lambda M v with the lumped area mass matrix M (SLEPc).

  Shows: the flat state (NMFlatState), the spectrum computation (NMSpectrumCompute) and its
  result: eigenvalues with their block (shape or director) and the verdict.

  Run:
    ./ex2 -options_file options/fig2c.opts -n 200
    ./ex2 -k1 0.5 -k2 0.1 -k3 0.4 -phase 0 -stability_nev 6
*/
#include <slepcsys.h>

#include <nemamorph.h>

int main(int argc, char **argv)
{
  NMParams           params;
  NMStabilityOptions sopt;
  NMProblem          prob;
  NMSpectrum         spec;
  DM                 da;
  Vec                X;

  PetscCall(SlepcInitialize(&argc, &argv, NULL, help));

  /* The scene; PETSC_TRUE: -phase names the flat state's phase even when psi is a field */
  PetscCall(NMParamsSetDefaults(&params));
  PetscCall(NMParamsSetFromOptionsFor(PETSC_COMM_WORLD, PETSC_TRUE, &params));
  PetscCall(NMStabilityOptionsFromOptions(PETSC_COMM_WORLD, &sopt));
  PetscCall(NMProblemCreate(PETSC_COMM_WORLD, &params, &prob));

  /* The flat state and its spectrum */
  PetscCall(NMProblemGetDM(prob, &da)); /* the DMDA of the nodal fields (phi, psi) */
  PetscCall(DMCreateGlobalVector(da, &X));
  PetscCall(NMFlatState(prob, params.phase, X));
  PetscCall(NMSpectrumCompute(prob, X, &sopt, &spec));
  for (PetscInt k = 0; k < spec.nconv; k++) PetscCall(PetscPrintf(PETSC_COMM_WORLD, "eigenvalue %" PetscInt_FMT ": %.12e (%s)\n", k, (double)spec.eigenvalues[k], NMBlocks[spec.blocks[k]]));
  PetscCall(PetscPrintf(PETSC_COMM_WORLD, "lambda_min %.12e verdict %s\n", (double)spec.lambda_min, NMVerdicts[spec.verdict]));

  PetscCall(NMSpectrumDestroy(&spec));
  PetscCall(VecDestroy(&X));
  PetscCall(NMProblemDestroy(&prob));
  PetscCall(SlepcFinalize());
  return 0;
}
