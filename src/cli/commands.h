/* The commands of the nemamorph executable. */
#ifndef NEMAMORPH_CLI_COMMANDS_H
#define NEMAMORPH_CLI_COMMANDS_H

#include "nemamorph/private/io.h"

PetscErrorCode NMCommandSolve(MPI_Comm);
PetscErrorCode NMCommandStability(MPI_Comm);
PetscErrorCode NMCommandThreshold(MPI_Comm);
PetscErrorCode NMCommandAnalytic(MPI_Comm);
PetscErrorCode NMCommandSweep(MPI_Comm);

PetscErrorCode NMInitialStateLoad(NMProblem, const char *, NMStoredState *);

int            NMCheckArguments(int, char **);
int            NMVersionOption(int, char **);
PetscErrorCode NMCheckOptionValues(MPI_Comm);
PetscErrorCode NMCheckUnusedOptionsBefore(MPI_Comm, const char *, PetscBool *);
PetscErrorCode NMCheckUnusedOptionsAfter(MPI_Comm, const char *, PetscBool);

#endif
