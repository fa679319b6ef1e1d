/* Private declarations of the output module: the pieces the writers share. */
#ifndef NEMAMORPH_PRIVATE_IO_H
#define NEMAMORPH_PRIVATE_IO_H

#include <stdio.h>

#include <petscviewer.h>

#include "nemamorph/io.h"
#include "nemamorph/private/output.h"

PETSC_EXTERN PetscErrorCode NMParamsJson(const NMParams *, NMJson *);

PETSC_EXTERN PetscErrorCode NMSpectrumJson(const NMSpectrum *, NMJson *);

/* The pieces every HDF5 writer (solve, stability, surface, sweep) is built of, on
   rank 0's PETSC_COMM_SELF viewer. */
PETSC_EXTERN PetscErrorCode NMViewerHDF5WriteReals(PetscViewer, const char *name, const PetscReal *values, PetscInt count, PetscInt bs);
PETSC_EXTERN PetscErrorCode NMViewerHDF5WriteRealAttribute(PetscViewer, const char *group, const char *name, PetscReal value);
PETSC_EXTERN PetscErrorCode NMViewerHDF5WriteIntAttribute(PetscViewer, const char *group, const char *name, PetscInt value);

PETSC_EXTERN PetscErrorCode NMParamsWriteHDF5(PetscViewer, const NMParams *);
PETSC_EXTERN PetscErrorCode NMOutputCheckWritable(MPI_Comm, const char *option, const char *path);

#endif
