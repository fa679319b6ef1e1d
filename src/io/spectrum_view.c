/* Reports of a Hessian spectrum: a human table or JSON members. */
#include "nemamorph/private/io.h"
#include "nemamorph/stability.h"

/*
  NMSpectrumJson - the spectrum's members of a JSON summary object.
*/
PetscErrorCode NMSpectrumJson(const NMSpectrum *spec, NMJson *js)
{
  PetscFunctionBeginUser;
  nm_json_real(js, "lambda_min", spec->lambda_min);
  nm_json_real(js, "lambda_min_shape", spec->lambda_min_shape);
  nm_json_real(js, "lambda_min_director", spec->lambda_min_director);
  nm_json_bool(js, "stable", spec->verdict == NM_STABLE);
  nm_json_string(js, "verdict", NMVerdicts[spec->verdict]);
  nm_json_real(js, "marginal_tol", spec->marginal_tol);
  nm_json_real(js, "coupling_norm", spec->coupling_norm);
  nm_json_bool(js, "decoupled", spec->decoupled);
  nm_json_int(js, "missed_below", (long)spec->below_count);
  nm_json_int(js, "failed_blocks", (long)spec->failed_blocks);
  nm_json_bool(js, "spectrum_converged", spec->converged);
  nm_json_real(js, "hessian_time", spec->hessian_time);
  nm_json_real(js, "eigen_time", spec->eigen_time);
  nm_json_open(js, "eigenvalues", '[');
  for (PetscInt k = 0; k < spec->nconv; k++) nm_json_real(js, NULL, spec->eigenvalues[k]);
  nm_json_close(js, ']');
  nm_json_open(js, "eigenpairs", '[');
  for (PetscInt k = 0; k < spec->nconv; k++) {
    nm_json_open(js, NULL, '{');
    nm_json_real(js, "lambda", spec->eigenvalues[k]);
    nm_json_string(js, "block", NMBlocks[spec->blocks[k]]);
    nm_json_real(js, "residual", spec->residuals[k]);
    nm_json_close(js, '}');
  }
  nm_json_close(js, ']');
  PetscFunctionReturn(PETSC_SUCCESS);
}

/*
  NMSpectrumView - the human table of a spectrum, on rank 0 of comm.
*/
PetscErrorCode NMSpectrumView(MPI_Comm comm, const NMSpectrum *spec)
{
  PetscFunctionBeginUser;
  PetscCall(PetscPrintf(comm, "   #            lambda  block      rel. residual\n"));
  for (PetscInt k = 0; k < spec->nconv; k++) PetscCall(PetscPrintf(comm, "  %2" PetscInt_FMT "  %+16.9e  %-9s  %.1e\n", k, (double)spec->eigenvalues[k], NMBlocks[spec->blocks[k]], (double)spec->residuals[k]));
  PetscCall(PetscPrintf(comm, "  shape-director coupling ||H_phi,psi||_F = %.3e (%s)\n", (double)spec->coupling_norm, spec->decoupled ? "decoupled: blocks solved separately" : "coupled"));
  if (spec->failed_blocks) PetscCall(PetscPrintf(comm, "  NOT CONVERGED: SLEPc converged no eigenpair in %" PetscInt_FMT " block(s); raise -eps_max_it or -eps_ncv\n", spec->failed_blocks));
  if (spec->below_count) PetscCall(PetscPrintf(comm, "  NOT CONVERGED: %" PetscInt_FMT " eigenvalues lie below the lowest one found (Sylvester count); raise -stability_nev or lower -eps_target\n", spec->below_count));
  else if (spec->nconv) PetscCall(PetscPrintf(comm, "  Sylvester count: no eigenvalue below the lowest one found\n"));
  if (spec->nconv) PetscCall(PetscPrintf(comm, "verdict: %s (lambda_min %+.9e, marginal below %.1e in magnitude)\n", NMVerdicts[spec->verdict], (double)spec->lambda_min, (double)spec->marginal_tol));
  else PetscCall(PetscPrintf(comm, "verdict: %s (no eigenvalue converged)\n", NMVerdicts[spec->verdict]));
  PetscFunctionReturn(PETSC_SUCCESS);
}
