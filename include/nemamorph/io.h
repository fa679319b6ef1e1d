/* Output of nemamorph's results: the summary of a solve (human or JSON), the spectrum
   report, and the HDF5 and XDMF files of docs/output.md, and a state read back from
   them. Every file is written under a
   temporary name and renamed over the target when complete. */
#ifndef NEMAMORPH_IO_H
#define NEMAMORPH_IO_H

#include "nemamorph/solve.h"
#include "nemamorph/stability.h"

typedef enum { NM_SUMMARY_HUMAN, NM_SUMMARY_JSON } NMSummaryFormat;
PETSC_EXTERN const char *const NMSummaryFormats[];

PETSC_EXTERN PetscErrorCode   NMSolveSummaryView(NMProblem, const NMSolveResult *, NMSummaryFormat);
PETSC_EXTERN const NMMinimum *NMSolveResultAnswer(const NMSolveResult *);
PETSC_EXTERN PetscErrorCode   NMSpectrumView(MPI_Comm, const NMSpectrum *);
PETSC_EXTERN PetscErrorCode   NMSolveWriteHDF5(NMProblem, const NMSolveResult *, const char *path);
PETSC_EXTERN PetscErrorCode   NMSolveWriteXDMF(NMProblem, const NMSolveResult *, const char *xmf_path, const char *h5_path);
PETSC_EXTERN PetscErrorCode   NMSpectrumWriteHDF5(NMProblem, Vec, const NMSpectrum *, const NMModeSpectrum *, const char *path);
/* A state read back from such a file (src/io/hdf5_read.c): spec is FILE.h5[:PATH]. */
PETSC_EXTERN PetscErrorCode NMStoredStateLoad(MPI_Comm, const char *option, const char *spec, NMStoredState *);

#endif
