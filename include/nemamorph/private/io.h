/* Private declarations of the output module. */
#ifndef NEMAMORPH_PRIVATE_IO_H
#define NEMAMORPH_PRIVATE_IO_H

#include <stdio.h>

#include <petscviewer.h>

#include "nemamorph/private/output.h"
#include "nemamorph/solve.h"

typedef enum { NM_SUMMARY_HUMAN, NM_SUMMARY_JSON } NMSummaryFormat;
PETSC_EXTERN const char *const NMSummaryFormats[];

PETSC_EXTERN PetscErrorCode   NMParamsJson(const NMParams *, NMJson *);
PETSC_EXTERN PetscErrorCode   NMSolveSummaryView(NMProblem, const NMSolveResult *, NMSummaryFormat);
PETSC_EXTERN const NMMinimum *NMSolveResultAnswer(const NMSolveResult *);

PETSC_EXTERN PetscErrorCode NMSpectrumJson(const NMSpectrum *, NMJson *);
PETSC_EXTERN PetscErrorCode NMSpectrumView(MPI_Comm, const NMSpectrum *);

/* The pieces every HDF5 writer (solve, stability, surface, sweep) is built of, on
   rank 0's PETSC_COMM_SELF viewer. */
PETSC_EXTERN PetscErrorCode NMViewerHDF5WriteReals(PetscViewer, const char *name, const PetscReal *values, PetscInt count, PetscInt bs);
PETSC_EXTERN PetscErrorCode NMViewerHDF5WriteRealAttribute(PetscViewer, const char *group, const char *name, PetscReal value);
PETSC_EXTERN PetscErrorCode NMViewerHDF5WriteIntAttribute(PetscViewer, const char *group, const char *name, PetscInt value);

PETSC_EXTERN PetscErrorCode NMParamsWriteHDF5(PetscViewer, const NMParams *);
PETSC_EXTERN PetscErrorCode NMOutputCheckWritable(MPI_Comm, const char *option, const char *path);
PETSC_EXTERN PetscErrorCode NMSolveWriteHDF5(NMProblem, const NMSolveResult *, const char *path);
PETSC_EXTERN PetscErrorCode NMSolveWriteXDMF(NMProblem, const NMSolveResult *, const char *xmf_path, const char *h5_path);
PETSC_EXTERN PetscErrorCode NMSpectrumWriteHDF5(NMProblem, Vec, const NMSpectrum *, const char *path);

#endif
