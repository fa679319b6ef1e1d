/* Reading a state back (-initial_state FILE.h5[:PATH]): the nodal r, phi and psi of a
   state group of a file nemamorph wrote (docs/output.md, "Reading a state back"). Rank
   0 reads with the HDF5 C API and broadcasts; every problem found in the file is one
   line naming the option, on every rank. */
#include <errno.h>
#include <hdf5.h>
#include <string.h>
#include <unistd.h>

#include "nemamorph/private/io.h"
#include "nemamorph/private/problemimpl.h" /* NM_ORDER_MAX */

/* The file formats whose groups hold states with the datasets r, phi, psi. */
static const char *const stored_formats[] = {"nemamorph-solve-1", "nemamorph-solve-2", "nemamorph-stability-2", "nemamorph-sweep-2", NULL};

/* The group of a file without :PATH: the answer of a solve. */
#define NM_STORED_DEFAULT_PATH "/state"

/* What rank 0 read: the message of the first problem ("" when none), and the state. */
typedef struct {
  char          msg[PETSC_MAX_PATH_LEN + 256];
  NMStoredState st;
} NMStoredRead;

/* FILE and PATH of FILE[:PATH]: PATH starts at the last ":/" (a file name may hold ':'). */
static PetscErrorCode split_spec(const char *spec, char *file, size_t flen, char *path, size_t plen)
{
  const char *colon = NULL;

  PetscFunctionBeginUser;
  for (const char *c = spec; *c; c++)
    if (c[0] == ':' && c[1] == '/') colon = c;
  PetscCall(PetscStrncpy(file, spec, colon ? PetscMin(flen, (size_t)(colon - spec) + 1) : flen));
  PetscCall(PetscStrncpy(path, colon ? colon + 1 : NM_STORED_DEFAULT_PATH, plen));
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* The string attribute `name` of obj (variable- or fixed-length) into buf; PETSC_FALSE
   when there is none or it is no string. */
static PetscBool read_string_attribute(hid_t obj, const char *name, char *buf, size_t len)
{
  hid_t     attr, type, mem;
  PetscBool ok = PETSC_FALSE;

  buf[0] = 0;
  if (H5Aexists(obj, name) <= 0 || (attr = H5Aopen(obj, name, H5P_DEFAULT)) < 0) return PETSC_FALSE;
  if ((type = H5Aget_type(attr)) >= 0) {
    /* read in the stored type itself: HDF5 converts no strings between character sets */
    if (H5Tget_class(type) == H5T_STRING && (mem = H5Tcopy(type)) >= 0) {
      if (H5Tis_variable_str(type) > 0) {
        char *value = NULL;
        if (H5Aread(attr, mem, &value) >= 0 && value) {
          ok = (PetscBool)(PetscStrncpy(buf, value, len) == PETSC_SUCCESS);
          H5free_memory(value);
        }
      } else if (H5Tget_size(type) < len) {
        memset(buf, 0, len);
        ok = (PetscBool)(H5Aread(attr, mem, buf) >= 0);
      }
      H5Tclose(mem);
    }
    H5Tclose(type);
  }
  H5Aclose(attr);
  return ok;
}

/* Whether the file's root attribute `format` is one whose groups hold states. */
static void check_format(hid_t file, const char *fname, char *msg, size_t len)
{
  char      format[128];
  PetscBool known = PETSC_FALSE;

  if (!read_string_attribute(file, "format", format, sizeof(format))) {
    (void)PetscSNPrintf(msg, len, "%s has no root attribute format: it is not a file nemamorph wrote", fname);
    return;
  }
  for (int k = 0; stored_formats[k]; k++) known = (PetscBool)(known || !strcmp(format, stored_formats[k]));
  if (!known) (void)PetscSNPrintf(msg, len, "%s has the format %s, which holds no state (a solve, stability or sweep file is needed)", fname, format);
}

/* The group `path` of the file (a negative id and msg set when there is none). */
static hid_t open_state_group(hid_t file, const char *fname, const char *path, char *msg, size_t len)
{
  char       format[128];
  PetscBool  is_sweep = (PetscBool)(read_string_attribute(file, "format", format, sizeof(format)) && !strncmp(format, "nemamorph-sweep-", 16));
  H5O_info_t info;
  hid_t      obj = -1;
  htri_t     exists;

  if (path[0] != '/' || !strcmp(path, "/")) {
    (void)PetscSNPrintf(msg, len, "the path %s in %s is not a state group (FILE.h5:/minima/0, for instance)", path, fname);
    return -1;
  }
  exists = 1;
  /* every component of the path must exist for H5Oopen to say more than "failed" */
  for (const char *c = path + 1; exists > 0; c++) {
    if (*c == '/' || !*c) {
      char prefix[PETSC_MAX_PATH_LEN];
      if (PetscStrncpy(prefix, path, PetscMin(sizeof(prefix), (size_t)(c - path) + 1)) != PETSC_SUCCESS) exists = -1;
      else exists = H5Lexists(file, prefix, H5P_DEFAULT);
      if (!*c) break;
    }
  }
  if (exists <= 0 || (obj = H5Oopen(file, path, H5P_DEFAULT)) < 0) {
    (void)PetscSNPrintf(msg, len, "%s has no group %s%s", fname, path, is_sweep ? " (a sweep file holds states only in the groups /fields/K of a sweep that stores its fields)" : "");
    return -1;
  }
  if (H5Oget_info(obj, &info) < 0 || info.type != H5O_TYPE_GROUP) {
    (void)PetscSNPrintf(msg, len, "%s in %s is not a group", path, fname);
    H5Oclose(obj);
    return -1;
  }
  return obj;
}

/* The number of values of the 1-D dataset `name` of group (-1 and msg set when not one). */
static hssize_t dataset_length(hid_t group, const char *fname, const char *path, const char *name, char *msg, size_t len)
{
  hid_t    dset, space;
  hssize_t count = -1;

  if (H5Lexists(group, name, H5P_DEFAULT) <= 0 || (dset = H5Dopen2(group, name, H5P_DEFAULT)) < 0) {
    (void)PetscSNPrintf(msg, len, "the group %s of %s has no dataset %s (a state group holds r, phi and psi)", path, fname, name);
    return -1;
  }
  if ((space = H5Dget_space(dset)) >= 0) {
    if (H5Sget_simple_extent_ndims(space) == 1) count = H5Sget_simple_extent_npoints(space);
    H5Sclose(space);
  }
  H5Dclose(dset);
  if (count < 0) (void)PetscSNPrintf(msg, len, "the dataset %s/%s of %s is not one-dimensional", path, name, fname);
  return count;
}

/* The count doubles of the dataset `name` of group into values (msg set on failure). */
static void read_dataset(hid_t group, const char *fname, const char *path, const char *name, PetscReal *values, char *msg, size_t len)
{
  hid_t dset;

  if ((dset = H5Dopen2(group, name, H5P_DEFAULT)) < 0 || H5Dread(dset, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, values) < 0) (void)PetscSNPrintf(msg, len, "the dataset %s/%s of %s cannot be read as real numbers", path, name, fname);
  if (dset >= 0) H5Dclose(dset);
}

/* Every stored value finite and the radii increasing (msg set otherwise). */
static void check_values(const NMStoredState *st, const char *fname, const char *path, char *msg, size_t len)
{
  const char *const names[]  = {"r", "phi", "psi"};
  const PetscReal  *fields[] = {st->r, st->phi, st->psi};

  for (int f = 0; f < 3; f++)
    for (PetscInt i = 0; i < st->count; i++)
      if (PetscIsInfOrNanReal(fields[f][i])) {
        (void)PetscSNPrintf(msg, len, "the dataset %s/%s of %s holds %s at index %" PetscInt_FMT " (a state must be finite)", path, names[f], fname, PetscIsNanReal(fields[f][i]) ? "NaN" : "an infinity", i);
        return;
      }
  for (PetscInt i = 1; i < st->count; i++)
    if (!(st->r[i] > st->r[i - 1])) {
      (void)PetscSNPrintf(msg, len, "the node radii %s/r of %s do not increase (r[%" PetscInt_FMT "] = %.17g, r[%" PetscInt_FMT "] = %.17g)", path, fname, i - 1, (double)st->r[i - 1], i, (double)st->r[i]);
      return;
    }
}

/* The element order of the file's states when its /parameters say they are of the
   arclength gauge (its fe_order, 1 when it has none: a sweep's), else 0. */
static PetscInt stored_arclength_order(hid_t file)
{
  char      gauge[64] = "";
  long long order     = 0;
  hid_t     group, attr;

  if (H5Lexists(file, "parameters", H5P_DEFAULT) <= 0 || (group = H5Gopen2(file, "parameters", H5P_DEFAULT)) < 0) return 0;
  if (read_string_attribute(group, "gauge", gauge, sizeof(gauge)) && !strcmp(gauge, NMPROBLEMARCLENGTH)) {
    order = 1;
    if (H5Aexists(group, "fe_order") > 0 && (attr = H5Aopen(group, "fe_order", H5P_DEFAULT)) >= 0) {
      if (H5Aread(attr, H5T_NATIVE_LLONG, &order) < 0) order = 1;
      H5Aclose(attr);
    }
  }
  H5Gclose(group);
  return (PetscInt)order;
}

/* An arclength state's nodes sit at x_i of its conformal coordinate (the GLL points of
   elements of `order` cells; i / n for order 1), and its r (the state's radii) may turn
   back: its nodes are given the radii r_0^(1 - x_i) of the flat disc instead (the log
   grid, increasing), at which NMStoredStateFill copies it to an arclength problem of the
   same n and order and interpolates it linearly in x otherwise. A stored order that does
   not divide the cells is left to check_values (the radii it leaves do not increase). */
static void conformal_node_radii(NMStoredState *st, PetscInt order)
{
  const PetscReal core = st->r[0];
  const PetscInt  n    = st->count - 1;

  if (order < 1 || order > NM_ORDER_MAX || n % order) return;
  for (PetscInt i = 1; i < n; i++) st->r[i] = NMArclengthNodeRadius(core, order, i, n);
}

/* The datasets r, phi, psi of the open group: equal lengths of at least 2 nodes, finite. */
static PetscErrorCode read_state_group(hid_t group, const char *fname, const char *path, PetscInt arclength_order, NMStoredRead *rd)
{
  const char *const names[] = {"r", "phi", "psi"};
  hssize_t          count[3];

  PetscFunctionBeginUser;
  for (int f = 0; f < 3 && !rd->msg[0]; f++) count[f] = dataset_length(group, fname, path, names[f], rd->msg, sizeof(rd->msg));
  if (rd->msg[0]) PetscFunctionReturn(PETSC_SUCCESS);
  if (count[0] != count[1] || count[0] != count[2] || count[0] < 2) {
    PetscCall(PetscSNPrintf(rd->msg, sizeof(rd->msg), "the group %s of %s has r, phi, psi of lengths %lld, %lld, %lld (equal lengths of at least 2 nodes needed)", path, fname, (long long)count[0], (long long)count[1], (long long)count[2]));
    PetscFunctionReturn(PETSC_SUCCESS);
  }
  rd->st.count = (PetscInt)count[0];
  PetscCall(PetscMalloc3(rd->st.count, &rd->st.r, rd->st.count, &rd->st.phi, rd->st.count, &rd->st.psi));
  read_dataset(group, fname, path, "r", rd->st.r, rd->msg, sizeof(rd->msg));
  if (!rd->msg[0]) read_dataset(group, fname, path, "phi", rd->st.phi, rd->msg, sizeof(rd->msg));
  if (!rd->msg[0]) read_dataset(group, fname, path, "psi", rd->st.psi, rd->msg, sizeof(rd->msg));
  if (!rd->msg[0] && arclength_order) conformal_node_radii(&rd->st, arclength_order);
  if (!rd->msg[0]) check_values(&rd->st, fname, path, rd->msg, sizeof(rd->msg));
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* Rank 0: open, check and read the state of spec into rd (rd->msg: the first problem).
   HDF5's own error stack is silenced meanwhile: each problem is one line of ours. */
static PetscErrorCode read_on_rank0(const char *spec, NMStoredRead *rd)
{
  char        fname[PETSC_MAX_PATH_LEN], path[PETSC_MAX_PATH_LEN];
  H5E_auto2_t old_func;
  void       *old_data;
  hid_t       file = -1, group = -1;
  htri_t      is_hdf5;

  PetscFunctionBeginUser;
  PetscCall(split_spec(spec, fname, sizeof(fname), path, sizeof(path)));
  PetscCall(PetscSNPrintf(rd->st.name, sizeof(rd->st.name), "file:%s", path));
  if (access(fname, R_OK)) {
    PetscCall(PetscSNPrintf(rd->msg, sizeof(rd->msg), "cannot read %s (%s)", fname, strerror(errno)));
    PetscFunctionReturn(PETSC_SUCCESS);
  }
  NM_H5(H5Eget_auto2(H5E_DEFAULT, &old_func, &old_data));
  NM_H5(H5Eset_auto2(H5E_DEFAULT, NULL, NULL));
  is_hdf5 = H5Fis_hdf5(fname);
  if (is_hdf5 <= 0 || (file = H5Fopen(fname, H5F_ACC_RDONLY, H5P_DEFAULT)) < 0) PetscCall(PetscSNPrintf(rd->msg, sizeof(rd->msg), "%s is not an HDF5 file", fname));
  if (!rd->msg[0]) check_format(file, fname, rd->msg, sizeof(rd->msg));
  if (!rd->msg[0]) group = open_state_group(file, fname, path, rd->msg, sizeof(rd->msg));
  if (!rd->msg[0]) PetscCall(read_state_group(group, fname, path, stored_arclength_order(file), rd));
  if (group >= 0) H5Oclose(group);
  if (file >= 0) H5Fclose(file);
  NM_H5(H5Eset_auto2(H5E_DEFAULT, old_func, old_data));
  PetscFunctionReturn(PETSC_SUCCESS);
}

/*
  NMStoredStateLoad - read the state of spec, "FILE.h5[:PATH]", from a file nemamorph
  wrote: the group PATH (default /state, the answer of a solve; /minima/K, /saddles/K,
  /stability, or any group with the same datasets) must hold r, phi and psi of equal
  lengths, finite, with increasing r. The root attribute format must be a solve,
  stability or sweep format. Each problem stops the run with one line naming the
  option that gave spec (-initial_state, -sweep_initial_state). Put it on a problem with
  NMStoredStateFill().

  Collective; rank 0 reads the file. Free with NMStoredStateDestroy().
*/
PetscErrorCode NMStoredStateLoad(MPI_Comm comm, const char *option, const char *spec, NMStoredState *st)
{
  NMStoredRead rd;
  PetscMPIInt  rank;
  PetscInt     count;

  PetscFunctionBeginUser;
  PetscCall(PetscMemzero(&rd, sizeof(rd)));
  PetscCallMPI(MPI_Comm_rank(comm, &rank));
  if (rank == 0) PetscCall(read_on_rank0(spec, &rd));
  PetscCallMPI(MPI_Bcast(rd.msg, (PetscMPIInt)sizeof(rd.msg), MPI_CHAR, 0, comm));
  if (rd.msg[0]) PetscCall(NMStoredStateDestroy(&rd.st));
  PetscCheck(!rd.msg[0], comm, PETSC_ERR_USER_INPUT, "Option %s %s: %s", option, spec, rd.msg);
  count = rd.st.count;
  PetscCallMPI(MPI_Bcast(&count, 1, MPIU_INT, 0, comm));
  PetscCallMPI(MPI_Bcast(rd.st.name, (PetscMPIInt)sizeof(rd.st.name), MPI_CHAR, 0, comm));
  if (rank) PetscCall(PetscMalloc3(count, &rd.st.r, count, &rd.st.phi, count, &rd.st.psi));
  rd.st.count = count;
  PetscCallMPI(MPI_Bcast(rd.st.r, (PetscMPIInt)count, MPIU_REAL, 0, comm));
  PetscCallMPI(MPI_Bcast(rd.st.phi, (PetscMPIInt)count, MPIU_REAL, 0, comm));
  PetscCallMPI(MPI_Bcast(rd.st.psi, (PetscMPIInt)count, MPIU_REAL, 0, comm));
  *st = rd.st;
  PetscFunctionReturn(PETSC_SUCCESS);
}
