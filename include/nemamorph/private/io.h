/* Private declarations of the output module. */
#ifndef NEMAMORPH_PRIVATE_IO_H
#define NEMAMORPH_PRIVATE_IO_H

#include <stdio.h>

#include <petscviewer.h>

#include "nemamorph/solve.h"

typedef enum { NM_SUMMARY_HUMAN, NM_SUMMARY_JSON } NMSummaryFormat;
PETSC_EXTERN const char *const NMSummaryFormats[];

/* A minimal JSON writer on rank 0's stdout: keys and scalars, objects and lists. */
typedef struct {
  FILE *fp;
  int   depth;
  int   need_comma[32];
} NMJson;

PETSC_EXTERN void nm_json_begin(NMJson *, FILE *);
PETSC_EXTERN void nm_json_open(NMJson *, const char *key, char bracket);
PETSC_EXTERN void nm_json_close(NMJson *, char bracket);
PETSC_EXTERN void nm_json_real(NMJson *, const char *key, double value);
PETSC_EXTERN void nm_json_int(NMJson *, const char *key, long value);
PETSC_EXTERN void nm_json_bool(NMJson *, const char *key, int value);
PETSC_EXTERN void nm_json_string(NMJson *, const char *key, const char *value);
PETSC_EXTERN void nm_json_end(NMJson *);

PETSC_EXTERN PetscErrorCode   NMParamsJson(const NMParams *, NMJson *);
PETSC_EXTERN PetscErrorCode   NMSolveSummaryView(NMProblem, const NMSolveResult *, NMSummaryFormat);
PETSC_EXTERN const NMMinimum *NMSolveResultAnswer(const NMSolveResult *);

PETSC_EXTERN PetscErrorCode NMSpectrumJson(const NMSpectrum *, NMJson *);
PETSC_EXTERN PetscErrorCode NMSpectrumView(MPI_Comm, const NMSpectrum *);

PETSC_EXTERN PetscErrorCode NMParamsWriteHDF5(PetscViewer, const NMParams *);
PETSC_EXTERN PetscErrorCode NMOutputCheckWritable(MPI_Comm, const char *option, const char *path);
PETSC_EXTERN PetscErrorCode NMSolveWriteHDF5(NMProblem, const NMSolveResult *, const char *path);
PETSC_EXTERN PetscErrorCode NMSolveWriteXDMF(NMProblem, const NMSolveResult *, const char *xmf_path, const char *h5_path);
PETSC_EXTERN PetscErrorCode NMSpectrumWriteHDF5(NMProblem, Vec, const NMSpectrum *, const char *path);

#endif
