/* -sweep_initial_state FILE.h5[:GROUP]: the stored state a sweep's rows also start
   from (a sweep file's /fields/K, a solve file's /state or /minima/k; docs/sweep.md
   "Fields and continuing a sweep"), read by the reader of -initial_state
   (NMStoredStateLoad, src/io/hdf5_read.c) on the sweep's own nodes. */
#include "nemamorph/io.h"
#include "nemamorph/private/sweepimpl.h"

#define OPTION "-sweep_initial_state"

/*
  NMSweepInitialStateLoad - the state of spec->initial_state on every rank (*seed:
  2 (n + 1) nodal values, PetscFree it; NULL when the option is not given). A file,
  group or dataset that is missing, or a state of another n, is refused naming the
  option.

  Collective.
*/
PetscErrorCode NMSweepInitialStateLoad(MPI_Comm comm, const NMSweepSpec *spec, const NMSweepGrid *grid, PetscScalar **seed)
{
  const PetscInt n1 = grid->npoints > 0 ? grid->params[0].n + 1 : 0;
  NMStoredState  st;
  PetscInt       count;

  PetscFunctionBeginUser;
  *seed = NULL;
  if (!spec->initial_state[0] || n1 == 0) PetscFunctionReturn(PETSC_SUCCESS);
  PetscCall(NMStoredStateLoad(comm, OPTION, spec->initial_state, &st));
  count = st.count;
  if (count != n1) PetscCall(NMStoredStateDestroy(&st));
  PetscCheck(count == n1, comm, PETSC_ERR_USER_INPUT, "Option " OPTION " %s: the stored state has %" PetscInt_FMT " nodes, the sweep's scenes %" PetscInt_FMT " (-n %" PetscInt_FMT "): a sweep continues from a state on its own nodes",
             spec->initial_state, count, n1, n1 - 1);
  PetscCall(PetscMalloc1(2 * n1, seed));
  for (PetscInt i = 0; i < n1; i++) {
    (*seed)[2 * i]     = st.phi[i];
    (*seed)[2 * i + 1] = st.psi[i];
  }
  PetscCall(NMStoredStateDestroy(&st));
  PetscFunctionReturn(PETSC_SUCCESS);
}
