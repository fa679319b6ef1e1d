/* -sweep_initial_state FILE.h5[:GROUP]: the stored state a sweep's rows also start
   from, read by rank 0 from a state group (a sweep file's /fields/K, a solve file's
   /state or /minima/k: the datasets phi and psi, n + 1 each; docs/sweep.md "Fields
   and continuing a sweep") and broadcast. A minimal reader of its own (the solve's
   -initial_state has another, src/io). */
#include <hdf5.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "nemamorph/private/sweepimpl.h"

#define OPTION "-sweep_initial_state"

/* FILE.h5:GROUP split at the last ':' followed by '/'; GROUP is /state when not given. */
static PetscErrorCode split_target(const char *value, char *file, size_t flen, char *group, size_t glen)
{
  const char *colon = strrchr(value, ':');

  PetscFunctionBeginUser;
  if (colon && colon[1] == '/') {
    PetscCall(PetscStrncpy(file, value, PetscMin(flen, (size_t)(colon - value) + 1)));
    PetscCall(PetscStrncpy(group, colon + 1, glen));
  } else {
    PetscCall(PetscStrncpy(file, value, flen));
    PetscCall(PetscStrncpy(group, "/state", glen));
  }
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* The dataset group/name of n1 reals into out (stride 2); a message in why on failure. */
static void read_nodal(hid_t file, const char *group, const char *name, hsize_t n1, PetscScalar *out, char *why, size_t whylen)
{
  char    path[PETSC_MAX_PATH_LEN + 16];
  hid_t   dset, space;
  hsize_t dim = 0;
  double *buf;

  snprintf(path, sizeof(path), "%s/%s", group, name);
  dset = H5Dopen2(file, path, H5P_DEFAULT);
  if (dset < 0) {
    snprintf(why, whylen, "%s is no dataset (a state group holds phi and psi)", path);
    return;
  }
  space = H5Dget_space(dset);
  if (space < 0 || H5Sget_simple_extent_ndims(space) != 1 || H5Sget_simple_extent_dims(space, &dim, NULL) != 1 || dim != n1) {
    snprintf(why, whylen, "%s holds %llu values, not the n + 1 = %llu of the sweep's grid (-n)", path, (unsigned long long)dim, (unsigned long long)n1);
  } else if (!(buf = (double *)malloc(sizeof(double) * n1)) || H5Dread(dset, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, buf) < 0) {
    snprintf(why, whylen, "cannot read %s", path);
  } else {
    for (hsize_t i = 0; i < n1 && !why[0]; i++) {
      if (PetscIsInfOrNanReal(buf[i])) snprintf(why, whylen, "%s[%llu] = %g is not finite", path, (unsigned long long)i, buf[i]);
      out[2 * i] = buf[i];
    }
    free(buf);
  }
  if (space >= 0) H5Sclose(space);
  H5Dclose(dset);
}

/* Rank 0: read the state into x (2 n1 reals) or say why not. */
static void read_state(const char *value, hsize_t n1, PetscScalar *x, char *why, size_t whylen)
{
  char   file[PETSC_MAX_PATH_LEN], group[PETSC_MAX_PATH_LEN];
  hid_t  h5;
  htri_t is;

  if (split_target(value, file, sizeof(file), group, sizeof(group))) {
    snprintf(why, whylen, "%s cannot be parsed", value);
    return;
  }
  if (access(file, R_OK)) {
    snprintf(why, whylen, "%s cannot be read", file);
    return;
  }
  is = H5Fis_hdf5(file);
  if (is <= 0 || (h5 = H5Fopen(file, H5F_ACC_RDONLY, H5P_DEFAULT)) < 0) {
    snprintf(why, whylen, "%s is no HDF5 file", file);
    return;
  }
  if (H5Oexists_by_name(h5, group, H5P_DEFAULT) <= 0) snprintf(why, whylen, "%s has no group %s (a sweep file keeps /fields/K with -sweep_store_fields)", file, group);
  else read_nodal(h5, group, "phi", n1, x, why, whylen);
  if (!why[0]) read_nodal(h5, group, "psi", n1, x + 1, why, whylen);
  H5Fclose(h5);
}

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
  PetscMPIInt    rank;
  char           why[3 * PETSC_MAX_PATH_LEN] = "";

  PetscFunctionBeginUser;
  *seed = NULL;
  if (!spec->initial_state[0] || n1 == 0) PetscFunctionReturn(PETSC_SUCCESS);
  PetscCallMPI(MPI_Comm_rank(comm, &rank));
  PetscCall(PetscCalloc1(2 * n1, seed));
  if (rank == 0) {
    H5E_auto2_t func;
    void       *data;
    /* HDF5 prints its own error stack on a failed call: the message here says it */
    H5Eget_auto2(H5E_DEFAULT, &func, &data);
    H5Eset_auto2(H5E_DEFAULT, NULL, NULL);
    read_state(spec->initial_state, (hsize_t)n1, *seed, why, sizeof(why));
    H5Eset_auto2(H5E_DEFAULT, func, data);
  }
  PetscCallMPI(MPI_Bcast(why, (PetscMPIInt)sizeof(why), MPI_CHAR, 0, comm));
  if (why[0]) PetscCall(PetscFree(*seed));
  PetscCheck(!why[0], comm, PETSC_ERR_USER_INPUT, "Option " OPTION ": %s", why);
  PetscCallMPI(MPI_Bcast(*seed, (PetscMPIInt)(2 * n1), MPIU_SCALAR, 0, comm));
  PetscFunctionReturn(PETSC_SUCCESS);
}
