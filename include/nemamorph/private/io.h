/* Private declarations of the output module: the pieces the writers share. */
#ifndef NEMAMORPH_PRIVATE_IO_H
#define NEMAMORPH_PRIVATE_IO_H

#include <stdio.h>

#include <petscviewerhdf5.h>

#include "nemamorph/io.h"
#include "nemamorph/private/output.h"

PETSC_EXTERN void           NMSummaryJsonBegin(NMJson *, const char *format, const char *command);
PETSC_EXTERN PetscErrorCode NMParamsJson(const NMParams *, NMJson *);
PETSC_EXTERN PetscErrorCode NMDiscretizationJson(NMProblem, NMJson *);

PETSC_EXTERN PetscErrorCode NMSpectrumJson(const NMSpectrum *, NMJson *);

/* HDF5 calls return a negative value on failure: NM_H5(call) raises a PETSc error
   naming the call, NM_H5R(var, call) keeps its result (an identifier) in var. */
#define NM_H5(call)                                                                                                                                                                                                                                      \
  do {                                                                                                                                                                                                                                                   \
    if ((call) < 0) SETERRQ(PETSC_COMM_SELF, PETSC_ERR_LIB, "HDF5 call %s failed", #call);                                                                                                                                                               \
  } while (0)
#define NM_H5R(var, call)                                                                                                                                                                                                                                \
  do {                                                                                                                                                                                                                                                   \
    (var) = (call);                                                                                                                                                                                                                                      \
    if ((var) < 0) SETERRQ(PETSC_COMM_SELF, PETSC_ERR_LIB, "HDF5 call %s failed", #call);                                                                                                                                                                \
  } while (0)

/* The pieces every HDF5 writer (solve, stability, surface, sweep) is built of, on
   rank 0's PETSC_COMM_SELF viewer. */
PETSC_EXTERN PetscErrorCode NMViewerHDF5WriteReals(PetscViewer, const char *name, const PetscReal *values, PetscInt count, PetscInt bs);
PETSC_EXTERN PetscErrorCode NMViewerHDF5WriteRealAttribute(PetscViewer, const char *group, const char *name, PetscReal value);
PETSC_EXTERN PetscErrorCode NMViewerHDF5WriteIntAttribute(PetscViewer, const char *group, const char *name, PetscInt value);

/* The parameters as attributes of /parameters; varying (NULL: none) flags the stored
   parameters (NMParamName < NM_PARAM_NSTORED) a sweep varies, which are left out. */
PETSC_EXTERN PetscErrorCode NMParamsWriteHDF5(PetscViewer, const NMParams *, const PetscBool *varying);
PETSC_EXTERN PetscErrorCode NMDiscretizationWriteHDF5(PetscViewer, NMProblem);

/* A state group (the nodal and cell fields, the summary as attributes): the solve
   file's /state, /minima/k, /saddles/k and a sweep file's /fields/K. */
PETSC_EXTERN PetscErrorCode NMStateWriteHDF5(PetscViewer, const char *group, const NMProfile *, const NMMinimum *);

/* Self-description (src/io/hdf5_meta.c): every string attribute variable-length UTF-8,
   every dataset with the attributes `units` and `description`, the run's root attributes.
   HDF5 1.10 writes no variable-length dataset through the MPI-IO driver of a
   PetscViewerHDF5: such datasets are written after the viewer is closed, on the file
   opened again serially (NMHDF5* on its hid_t). */
typedef struct {
  const char *name, *units, *description;
} NMDatasetInfo;

/* The units of the datasets: the model is dimensionless, with the membrane radius R = 1
   as the unit of length and the moduli kB, k1, k2, k3 (sigma: per R^2) in one unit of energy. */
#define NM_UNITS_LENGTH "1 (lengths in units of R, the membrane radius)"
#define NM_UNITS_ANGLE "rad"
#define NM_UNITS_CURVATURE "1/R (curvatures in units of 1/R)"
#define NM_UNITS_GAUSSIAN "1/R^2 (Gaussian curvature in units of 1/R^2)"
#define NM_UNITS_ENERGY "1 (energies in the unit of the moduli kB, k1, k2, k3)"
#define NM_UNITS_ENERGY_DENSITY "1 (energy per area: the moduli's unit of energy per R^2)"
#define NM_UNITS_MODULUS "1 (the unit of energy of the moduli)"
#define NM_UNITS_TENSION "1 (energy per area: the moduli's unit of energy per R^2)"
#define NM_UNITS_EIGENVALUE "1 (Hessian over the lumped area mass: the moduli's unit of energy per rad^2 per R^2)"
#define NM_UNITS_RATIO "1 (dimensionless)"
#define NM_UNITS_COUNT "1 (a count)"
#define NM_UNITS_INDEX "1 (an index, from 0)"
#define NM_UNITS_FLAG "1 (a flag: 1 true, 0 false)"
#define NM_UNITS_LABEL "none (text)"
#define NM_UNITS_SECONDS "s"

PETSC_EXTERN PetscErrorCode NMHDF5StringType(hid_t *);
PETSC_EXTERN PetscErrorCode NMHDF5WriteStringAttribute(hid_t obj, const char *name, const char *value);
PETSC_EXTERN PetscErrorCode NMHDF5Describe(hid_t obj, const char *units, const char *description);
PETSC_EXTERN PetscErrorCode NMViewerHDF5WriteStringAttribute(PetscViewer, const char *path, const char *name, const char *value);
PETSC_EXTERN PetscErrorCode NMViewerHDF5WriteStringListAttribute(PetscViewer, const char *path, const char *name, const char *const *values, PetscInt count);
PETSC_EXTERN PetscErrorCode NMViewerHDF5Describe(PetscViewer, const char *path, const char *units, const char *description);
PETSC_EXTERN PetscErrorCode NMViewerHDF5WriteDescribedReals(PetscViewer, const char *group, const NMDatasetInfo *, const PetscReal *values, PetscInt count, PetscInt bs);
PETSC_EXTERN PetscErrorCode NMViewerHDF5WriteRunAttributes(PetscViewer, const char *format);
PETSC_EXTERN PetscErrorCode NMViewerHDF5Link(PetscViewer, const char *target, const char *link);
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
