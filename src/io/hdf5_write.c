/* The pieces of every HDF5 file nemamorph writes through PetscViewerHDF5: a real
   array as a sequential Vec viewed into the current group, and scalar attributes. */
#include <petscviewerhdf5.h>

#include "nemamorph/private/io.h"

/*
  NMViewerHDF5WriteReals - write count reals as the dataset `name` of the viewer's
  current group: shape (count / bs, bs) when bs > 1, else (count).

  Not collective (the viewer is on PETSC_COMM_SELF).
*/
PetscErrorCode NMViewerHDF5WriteReals(PetscViewer viewer, const char *name, const PetscReal *values, PetscInt count, PetscInt bs)
{
  Vec v;

  PetscFunctionBeginUser;
  PetscCall(VecCreateSeqWithArray(PETSC_COMM_SELF, bs, count, values, &v));
  PetscCall(PetscObjectSetName((PetscObject)v, name));
  PetscCall(VecView(v, viewer));
  PetscCall(VecDestroy(&v));
  PetscFunctionReturn(PETSC_SUCCESS);
}

/*
  NMViewerHDF5WriteRealAttribute - the real attribute `name` of `group`.

  Not collective.
*/
PetscErrorCode NMViewerHDF5WriteRealAttribute(PetscViewer viewer, const char *group, const char *name, PetscReal value)
{
  PetscFunctionBeginUser;
  PetscCall(PetscViewerHDF5WriteAttribute(viewer, group, name, PETSC_REAL, &value));
  PetscFunctionReturn(PETSC_SUCCESS);
}

/*
  NMViewerHDF5WriteIntAttribute - the integer attribute `name` of `group`.

  Not collective.
*/
PetscErrorCode NMViewerHDF5WriteIntAttribute(PetscViewer viewer, const char *group, const char *name, PetscInt value)
{
  PetscFunctionBeginUser;
  PetscCall(PetscViewerHDF5WriteAttribute(viewer, group, name, PETSC_INT, &value));
  PetscFunctionReturn(PETSC_SUCCESS);
}
