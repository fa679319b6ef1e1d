/* Private declarations of the output module: the pieces the writers share. */
#ifndef NEMAMORPH_PRIVATE_IO_H
#define NEMAMORPH_PRIVATE_IO_H

#include <stdio.h>

#include <petscviewer.h>

#include "nemamorph/io.h"
#include "nemamorph/private/output.h"

PETSC_EXTERN void           NMSummaryJsonBegin(NMJson *, const char *format, const char *command);
PETSC_EXTERN PetscErrorCode NMParamsJson(const NMParams *, NMJson *);
PETSC_EXTERN PetscErrorCode NMDiscretizationJson(NMProblem, NMJson *);

PETSC_EXTERN PetscErrorCode NMSpectrumJson(const NMSpectrum *, NMJson *);

/* The pieces every HDF5 writer (solve, stability, surface, sweep) is built of, on
   rank 0's PETSC_COMM_SELF viewer. */
PETSC_EXTERN PetscErrorCode NMViewerHDF5WriteReals(PetscViewer, const char *name, const PetscReal *values, PetscInt count, PetscInt bs);
PETSC_EXTERN PetscErrorCode NMViewerHDF5WriteRealAttribute(PetscViewer, const char *group, const char *name, PetscReal value);
PETSC_EXTERN PetscErrorCode NMViewerHDF5WriteIntAttribute(PetscViewer, const char *group, const char *name, PetscInt value);

PETSC_EXTERN PetscErrorCode NMParamsWriteHDF5(PetscViewer, const NMParams *);
PETSC_EXTERN PetscErrorCode NMOutputCheckWritable(MPI_Comm, const char *option, const char *path);

/* The error path of rank 0's writes (src/io/hdf5_write.c): a failed write is kept,
   the later ones skipped, the file closed, and every rank reports one line. */
PETSC_EXTERN PetscErrorCode NMOutputQuietBegin(void);
PETSC_EXTERN PetscErrorCode NMOutputQuietEnd(void);
PETSC_EXTERN void           NMOutputWriteFailed(PetscErrorCode ierr, PetscErrorCode *werr, int *werrno);
PETSC_EXTERN PetscErrorCode NMViewerHDF5Close(PetscViewer *, const char *tmp, PetscErrorCode *werr, int *werrno);
PETSC_EXTERN void           NMOutputWriteErrorText(PetscErrorCode werr, int werrno, char *buf, size_t len);
PETSC_EXTERN PetscErrorCode NMSolveXDMFSurfacePath(const char *xmf_path, char *h5, size_t len);

#endif
