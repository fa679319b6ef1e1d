/* What makes every HDF5 file nemamorph writes self-describing (docs/output.md):
   variable-length UTF-8 string attributes, the units and description of every dataset,
   the run's attributes of the root group (versions, date, command line, ranks) and
   hard links. Raw HDF5 calls on the file of rank 0's PetscViewerHDF5, whose own
   string attributes are fixed-length. */
#include <petscviewerhdf5.h>
#include <slepcsys.h>
#include <stdio.h>
#include <string.h>
#include <time.h>

#include "nemamorph/private/io.h"
#include "nemamorph/version.h"

/* The object at the absolute `path`: a dataset that exists, else a group (created when
   absent, as PetscViewerHDF5WriteAttribute() does). Close it with H5Oclose(). */
static PetscErrorCode open_object(PetscViewer viewer, const char *path, hid_t *obj)
{
  PetscBool is_dataset = PETSC_FALSE;
  hid_t     file, group;

  PetscFunctionBeginUser;
  PetscCheck(path[0] == '/', PETSC_COMM_SELF, PETSC_ERR_ARG_WRONG, "HDF5 object path %s is not absolute", path);
  if (strcmp(path, "/")) PetscCall(PetscViewerHDF5HasDataset(viewer, path, &is_dataset));
  if (is_dataset) {
    PetscCall(PetscViewerHDF5GetFileId(viewer, &file));
    NM_H5R(*obj, H5Oopen(file, path, H5P_DEFAULT));
  } else {
    PetscCall(PetscViewerHDF5OpenGroup(viewer, path, &file, &group));
    *obj = group;
  }
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* A new attribute `name` of obj (an older one of that name is replaced). */
static PetscErrorCode create_attribute(hid_t obj, const char *name, hid_t type, hid_t space, hid_t *attr)
{
  htri_t exists;

  PetscFunctionBeginUser;
  NM_H5R(exists, H5Aexists(obj, name));
  if (exists) NM_H5(H5Adelete(obj, name));
  NM_H5R(*attr, H5Acreate2(obj, name, type, space, H5P_DEFAULT, H5P_DEFAULT));
  PetscFunctionReturn(PETSC_SUCCESS);
}

/*
  NMHDF5StringType - the variable-length UTF-8 string type (close it with H5Tclose()).

  Not collective.
*/
PetscErrorCode NMHDF5StringType(hid_t *type)
{
  PetscFunctionBeginUser;
  NM_H5R(*type, H5Tcopy(H5T_C_S1));
  NM_H5(H5Tset_size(*type, H5T_VARIABLE));
  NM_H5(H5Tset_cset(*type, H5T_CSET_UTF8));
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* count strings (count < 0: one scalar string) as the attribute `name` of obj. */
static PetscErrorCode write_strings_attribute(hid_t obj, const char *name, const char *const *values, PetscInt count)
{
  hid_t   type = -1, space = -1, attr = -1;
  hsize_t dim = (hsize_t)PetscMax(count, 0);

  PetscFunctionBeginUser;
  PetscCall(NMHDF5StringType(&type));
  if (count < 0) NM_H5R(space, H5Screate(H5S_SCALAR));
  else NM_H5R(space, H5Screate_simple(1, &dim, NULL));
  PetscCall(create_attribute(obj, name, type, space, &attr));
  if (count) NM_H5(H5Awrite(attr, type, values));
  NM_H5(H5Aclose(attr));
  NM_H5(H5Sclose(space));
  NM_H5(H5Tclose(type));
  PetscFunctionReturn(PETSC_SUCCESS);
}

/*
  NMHDF5WriteStringAttribute - the variable-length UTF-8 string attribute `name` of the
  open object obj (an older one of that name is replaced).

  Not collective.
*/
PetscErrorCode NMHDF5WriteStringAttribute(hid_t obj, const char *name, const char *value)
{
  PetscFunctionBeginUser;
  PetscCall(write_strings_attribute(obj, name, &value, -1));
  PetscFunctionReturn(PETSC_SUCCESS);
}

/*
  NMHDF5Describe - the attributes `units` and `description` of the open dataset obj;
  neither may be empty.

  Not collective.
*/
PetscErrorCode NMHDF5Describe(hid_t obj, const char *units, const char *description)
{
  PetscFunctionBeginUser;
  PetscCheck(units && units[0] && description && description[0], PETSC_COMM_SELF, PETSC_ERR_PLIB, "A dataset needs units and a description");
  PetscCall(NMHDF5WriteStringAttribute(obj, "units", units));
  PetscCall(NMHDF5WriteStringAttribute(obj, "description", description));
  PetscFunctionReturn(PETSC_SUCCESS);
}

/*
  NMViewerHDF5WriteStringAttribute - the string attribute `name` of the object at the
  absolute `path` (a group, created when absent, or a dataset), variable-length UTF-8.

  Not collective.
*/
PetscErrorCode NMViewerHDF5WriteStringAttribute(PetscViewer viewer, const char *path, const char *name, const char *value)
{
  hid_t obj = -1;

  PetscFunctionBeginUser;
  PetscCall(open_object(viewer, path, &obj));
  PetscCall(write_strings_attribute(obj, name, &value, -1));
  NM_H5(H5Oclose(obj));
  PetscFunctionReturn(PETSC_SUCCESS);
}

/*
  NMViewerHDF5WriteStringListAttribute - a one-dimensional attribute of count
  variable-length UTF-8 strings (count may be 0).

  Not collective.
*/
PetscErrorCode NMViewerHDF5WriteStringListAttribute(PetscViewer viewer, const char *path, const char *name, const char *const *values, PetscInt count)
{
  hid_t obj = -1;

  PetscFunctionBeginUser;
  PetscCall(open_object(viewer, path, &obj));
  PetscCall(write_strings_attribute(obj, name, values, count));
  NM_H5(H5Oclose(obj));
  PetscFunctionReturn(PETSC_SUCCESS);
}

/*
  NMViewerHDF5Describe - NMHDF5Describe() of the dataset at the absolute `path`.

  Not collective.
*/
PetscErrorCode NMViewerHDF5Describe(PetscViewer viewer, const char *path, const char *units, const char *description)
{
  hid_t obj = -1;

  PetscFunctionBeginUser;
  PetscCall(open_object(viewer, path, &obj));
  PetscCall(NMHDF5Describe(obj, units, description));
  NM_H5(H5Oclose(obj));
  PetscFunctionReturn(PETSC_SUCCESS);
}

/*
  NMViewerHDF5WriteDescribedReals - NMViewerHDF5WriteReals() into the group `group`
  (absolute), then NMViewerHDF5Describe() of the new dataset.

  Not collective.
*/
PetscErrorCode NMViewerHDF5WriteDescribedReals(PetscViewer viewer, const char *group, const NMDatasetInfo *info, const PetscReal *values, PetscInt count, PetscInt bs)
{
  char path[PETSC_MAX_PATH_LEN];

  PetscFunctionBeginUser;
  PetscCall(PetscViewerHDF5PushGroup(viewer, group));
  PetscCall(NMViewerHDF5WriteReals(viewer, info->name, values, count, bs));
  PetscCall(PetscViewerHDF5PopGroup(viewer));
  PetscCall(PetscSNPrintf(path, sizeof(path), "%s/%s", strcmp(group, "/") ? group : "", info->name));
  PetscCall(NMViewerHDF5Describe(viewer, path, info->units, info->description));
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* The command line of the run, each argument that is not plain quoted for a POSIX shell. */
static PetscErrorCode command_line(char *buf, size_t len)
{
  int    argc;
  char **args;
  size_t used = 0;

  PetscFunctionBeginUser;
  buf[0] = 0;
  PetscCall(PetscGetArgs(&argc, &args));
  for (int i = 0; i < argc && used + 1 < len; i++) {
    const char *a     = args[i];
    PetscBool   plain = (PetscBool)(a[0] != 0);

    for (const char *c = a; *c && plain; c++) plain = (PetscBool)(strchr("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789_-+=.,/:@%", *c) != NULL);
    if (i) buf[used++] = ' ';
    if (plain) used += (size_t)snprintf(buf + used, len - used, "%s", a);
    else {
      if (used + 1 < len) buf[used++] = '\'';
      for (const char *c = a; *c && used + 5 < len; c++) {
        if (*c == '\'') used += (size_t)snprintf(buf + used, len - used, "'\\''");
        else buf[used++] = *c;
      }
      if (used + 1 < len) buf[used++] = '\'';
    }
    if (used >= len) used = len - 1;
    buf[used] = 0;
  }
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* The versions of nemamorph and of the libraries this run uses, as root attributes. */
static PetscErrorCode write_versions(PetscViewer viewer)
{
  PetscInt major, minor, sub, release;
  unsigned hmaj, hmin, hrel;
  char     text[64];

  PetscFunctionBeginUser;
  PetscCall(NMViewerHDF5WriteStringAttribute(viewer, "/", "nemamorph_version", NEMAMORPH_VERSION_STRING));
  PetscCall(PetscGetVersionNumber(&major, &minor, &sub, &release));
  PetscCall(PetscSNPrintf(text, sizeof(text), "%" PetscInt_FMT ".%" PetscInt_FMT ".%" PetscInt_FMT, major, minor, sub));
  PetscCall(NMViewerHDF5WriteStringAttribute(viewer, "/", "petsc_version", text));
  PetscCall(SlepcGetVersionNumber(&major, &minor, &sub, &release));
  PetscCall(PetscSNPrintf(text, sizeof(text), "%" PetscInt_FMT ".%" PetscInt_FMT ".%" PetscInt_FMT, major, minor, sub));
  PetscCall(NMViewerHDF5WriteStringAttribute(viewer, "/", "slepc_version", text));
  NM_H5(H5get_libversion(&hmaj, &hmin, &hrel));
  PetscCall(PetscSNPrintf(text, sizeof(text), "%u.%u.%u", hmaj, hmin, hrel));
  PetscCall(NMViewerHDF5WriteStringAttribute(viewer, "/", "hdf5_version", text));
  PetscFunctionReturn(PETSC_SUCCESS);
}

/*
  NMViewerHDF5WriteRunAttributes - the root attributes every file carries: `format`,
  nemamorph_version, petsc_version, slepc_version, hdf5_version (of the libraries
  this run uses), date (ISO 8601, UTC, when the file was written), command_line (the
  arguments PETSc was initialized with, quoted for a POSIX shell where needed) and
  mpi_ranks (the size of PETSC_COMM_WORLD).

  Not collective.
*/
PetscErrorCode NMViewerHDF5WriteRunAttributes(PetscViewer viewer, const char *format)
{
  char         date[32], *cmd;
  time_t       now = time(NULL);
  struct tm    utc;
  PetscMPIInt  size;
  const size_t cmd_len = 65536;

  PetscFunctionBeginUser;
  PetscCall(NMViewerHDF5WriteStringAttribute(viewer, "/", "format", format));
  PetscCall(write_versions(viewer));
  PetscCheck(gmtime_r(&now, &utc) && strftime(date, sizeof(date), "%Y-%m-%dT%H:%M:%SZ", &utc), PETSC_COMM_SELF, PETSC_ERR_SYS, "Cannot format the date of the HDF5 file");
  PetscCall(NMViewerHDF5WriteStringAttribute(viewer, "/", "date", date));
  PetscCall(PetscMalloc1(cmd_len, &cmd));
  PetscCall(command_line(cmd, cmd_len));
  PetscCall(NMViewerHDF5WriteStringAttribute(viewer, "/", "command_line", cmd));
  PetscCall(PetscFree(cmd));
  PetscCallMPI(MPI_Comm_size(PETSC_COMM_WORLD, &size));
  PetscCall(NMViewerHDF5WriteIntAttribute(viewer, "/", "mpi_ranks", (PetscInt)size));
  PetscFunctionReturn(PETSC_SUCCESS);
}

/*
  NMViewerHDF5Link - a hard link `link` (absolute) to the object at `target`: both
  names are the same object.

  Not collective.
*/
PetscErrorCode NMViewerHDF5Link(PetscViewer viewer, const char *target, const char *link)
{
  hid_t file;

  PetscFunctionBeginUser;
  PetscCall(PetscViewerHDF5GetFileId(viewer, &file));
  NM_H5(H5Lcreate_hard(file, target, file, link, H5P_DEFAULT, H5P_DEFAULT));
  PetscFunctionReturn(PETSC_SUCCESS);
}
