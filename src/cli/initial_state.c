/* -initial_state FILE.h5[:PATH] of solve and stability: the stored state read and
   checked against the scene before any work. */
#include "commands.h"

/*
  NMInitialStateLoad - read the state of spec (NMStoredStateLoad) and put it once on the
  nodes of prob, so that a state of another domain stops the run before any work.

  Collective. Free with NMStoredStateDestroy().
*/
PetscErrorCode NMInitialStateLoad(NMProblem prob, const char *spec, NMStoredState *st)
{
  MPI_Comm comm;
  Vec      X;
  DM       da;

  PetscFunctionBeginUser;
  PetscCall(NMProblemGetComm(prob, &comm));
  PetscCheck(spec[0], comm, PETSC_ERR_USER_INPUT, "Option -initial_state needs a file name (FILE.h5 or FILE.h5:/minima/0)");
  PetscCall(NMStoredStateLoad(comm, "-initial_state", spec, st));
  PetscCall(NMProblemGetDM(prob, &da));
  PetscCall(DMCreateGlobalVector(da, &X));
  PetscCall(NMStoredStateFill(prob, st, X));
  PetscCall(VecDestroy(&X));
  PetscFunctionReturn(PETSC_SUCCESS);
}
