/* HDF5 output of a sweep: one file, written by rank 0 through PetscViewerHDF5 on
   PETSC_COMM_SELF to a temporary name and renamed (NMAtomicFile; layout:
   docs/sweep.md). Real arrays are Vecs viewed into the file (NMViewerHDF5WriteReals,
   as the solve's file does); integer and string arrays, which a Vec cannot hold, are
   written with the HDF5 calls on the viewer's file. */
#include <errno.h>
#include <petscviewerhdf5.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>

#include "nemamorph/private/io.h"
#include "nemamorph/stability.h"
#include "nemamorph/sweep.h"

#define NM_SWEEP_STRLEN 64

/* HDF5 calls return a negative value on failure. */
#define NM_H5(call)                                                                                                                                                                                                                                      \
  do {                                                                                                                                                                                                                                                   \
    if ((call) < 0) SETERRQ(PETSC_COMM_SELF, PETSC_ERR_LIB, "HDF5 call %s failed", #call);                                                                                                                                                               \
  } while (0)
#define NM_H5R(var, call)                                                                                                                                                                                                                                \
  do {                                                                                                                                                                                                                                                   \
    (var) = (call);                                                                                                                                                                                                                                      \
    if ((var) < 0) SETERRQ(PETSC_COMM_SELF, PETSC_ERR_LIB, "HDF5 call %s failed", #call);                                                                                                                                                                \
  } while (0)

static PetscErrorCode write_reals(PetscViewer viewer, const char *group, const char *name, const PetscReal *values, PetscInt count)
{
  PetscFunctionBeginUser;
  if (count > 0) {
    PetscCall(PetscViewerHDF5PushGroup(viewer, group));
    PetscCall(NMViewerHDF5WriteReals(viewer, name, values, count, 1));
    PetscCall(PetscViewerHDF5PopGroup(viewer));
  } else {
    hid_t   file, grp, space, dset;
    hsize_t dim = 0;
    PetscCall(PetscViewerHDF5OpenGroup(viewer, group, &file, &grp));
    NM_H5R(space, H5Screate_simple(1, &dim, NULL));
    NM_H5R(dset, H5Dcreate2(grp, name, H5T_NATIVE_DOUBLE, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT));
    NM_H5(H5Dclose(dset));
    NM_H5(H5Sclose(space));
    NM_H5(H5Gclose(grp));
  }
  PetscFunctionReturn(PETSC_SUCCESS);
}

static PetscErrorCode write_ints(PetscViewer viewer, const char *group, const char *name, const int64_t *values, PetscInt count)
{
  hid_t   file, grp, space, dset;
  hsize_t dim = (hsize_t)count;

  PetscFunctionBeginUser;
  PetscCall(PetscViewerHDF5OpenGroup(viewer, group, &file, &grp));
  NM_H5R(space, H5Screate_simple(1, &dim, NULL));
  NM_H5R(dset, H5Dcreate2(grp, name, H5T_NATIVE_INT64, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT));
  if (count > 0) NM_H5(H5Dwrite(dset, H5T_NATIVE_INT64, H5S_ALL, H5S_ALL, H5P_DEFAULT, values));
  NM_H5(H5Dclose(dset));
  NM_H5(H5Sclose(space));
  NM_H5(H5Gclose(grp));
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* Fixed-length strings of NM_SWEEP_STRLEN bytes (h5py reads them as bytes). */
static PetscErrorCode write_strings(PetscViewer viewer, const char *group, const char *name, const char *values, PetscInt count)
{
  hid_t   file, grp, space, dset, type;
  hsize_t dim = (hsize_t)count;

  PetscFunctionBeginUser;
  PetscCall(PetscViewerHDF5OpenGroup(viewer, group, &file, &grp));
  NM_H5R(type, H5Tcopy(H5T_C_S1));
  NM_H5(H5Tset_size(type, NM_SWEEP_STRLEN));
  NM_H5(H5Tset_strpad(type, H5T_STR_NULLTERM));
  NM_H5R(space, H5Screate_simple(1, &dim, NULL));
  NM_H5R(dset, H5Dcreate2(grp, name, type, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT));
  if (count > 0) NM_H5(H5Dwrite(dset, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, values));
  NM_H5(H5Dclose(dset));
  NM_H5(H5Sclose(space));
  NM_H5(H5Tclose(type));
  NM_H5(H5Gclose(grp));
  PetscFunctionReturn(PETSC_SUCCESS);
}

static PetscErrorCode write_spec(PetscViewer viewer, const NMSweepSpec *s, const NMSweepGrid *grid)
{
  PetscFunctionBeginUser;
  PetscCall(PetscViewerHDF5WriteAttribute(viewer, "/", "format", PETSC_STRING, "nemamorph-sweep-1"));
  PetscCall(PetscViewerHDF5WriteAttribute(viewer, "/", "space", PETSC_STRING, NMSweepSpaces[s->space]));
  PetscCall(PetscViewerHDF5WriteAttribute(viewer, "/", "description", PETSC_STRING, grid->description));
  PetscCall(NMViewerHDF5WriteIntAttribute(viewer, "/", "npoints", grid->npoints));
  PetscCall(NMViewerHDF5WriteIntAttribute(viewer, "/", "nrows", grid->nrows));
  PetscCall(PetscViewerHDF5WriteAttribute(viewer, "/", "axis0", PETSC_STRING, grid->axis_names[0]));
  PetscCall(PetscViewerHDF5WriteAttribute(viewer, "/", "axis1", PETSC_STRING, grid->axis_names[1]));
  PetscCall(PetscViewerHDF5WriteAttribute(viewer, "/", "solve", PETSC_STRING, NMSweepSolveModes[s->solve]));
  if (s->solve == NM_SWEEP_SOLVE_NUMERIC) {
    PetscCall(PetscViewerHDF5WriteAttribute(viewer, "/", "starts", PETSC_STRING, NMSweepStartModes[s->starts]));
    PetscCall(NMViewerHDF5WriteIntAttribute(viewer, "/", "flat_stability", s->flat_stability));
    PetscCall(NMViewerHDF5WriteIntAttribute(viewer, "/", "segment", s->segment));
    PetscCall(NMViewerHDF5WriteIntAttribute(viewer, "/", "reverse", s->reverse));
  }
  switch (s->space) {
  case NM_SWEEP_LINE:
    PetscCall(PetscViewerHDF5WriteAttribute(viewer, "/", "param", PETSC_STRING, NMSweepParams[s->param]));
    PetscCall(NMViewerHDF5WriteRealAttribute(viewer, "/", "range_lo", s->range[0]));
    PetscCall(NMViewerHDF5WriteRealAttribute(viewer, "/", "range_hi", s->range[1]));
    break;
  case NM_SWEEP_RATIO:
    PetscCall(PetscViewerHDF5WriteAttribute(viewer, "/", "param2", PETSC_STRING, NMSweepParams[s->param2]));
    PetscCall(NMViewerHDF5WriteRealAttribute(viewer, "/", "range_lo", s->range[0]));
    PetscCall(NMViewerHDF5WriteRealAttribute(viewer, "/", "range_hi", s->range[1]));
    PetscCall(NMViewerHDF5WriteRealAttribute(viewer, "/", "range2_lo", s->range2[0]));
    PetscCall(NMViewerHDF5WriteRealAttribute(viewer, "/", "range2_hi", s->range2[1]));
    PetscCall(NMViewerHDF5WriteRealAttribute(viewer, "/", "sum", s->sum));
    break;
  case NM_SWEEP_SIMPLEX:
  case NM_SWEEP_TRIANGLE:
    PetscCall(NMViewerHDF5WriteRealAttribute(viewer, "/", "step", s->step));
    PetscCall(NMViewerHDF5WriteRealAttribute(viewer, "/", "sum", s->sum));
    break;
  }
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* The per-state columns of a list of states (answers or minima) into group g. */
static PetscErrorCode write_states(PetscViewer viewer, const char *g, const NMSweepState *const *states, PetscInt count)
{
  PetscReal *buf;
  int64_t   *ibuf;
  char      *sbuf;
  const struct {
    const char *name;
    size_t      offset;
  } reals[] = {
      {"energy", offsetof(NMSweepState, energy)},     {"apex_height", offsetof(NMSweepState, apex_height)}, {"psi_center", offsetof(NMSweepState, psi_center)},
      {"psi_edge", offsetof(NMSweepState, psi_edge)}, {"lambda_min", offsetof(NMSweepState, lambda_min)},
  };

  PetscFunctionBeginUser;
  PetscCall(PetscMalloc3(PetscMax(count, 1), &buf, PetscMax(count, 1), &ibuf, NM_SWEEP_STRLEN * PetscMax(count, 1), &sbuf));
  for (size_t f = 0; f < sizeof(reals) / sizeof(reals[0]); f++) {
    for (PetscInt k = 0; k < count; k++) buf[k] = *(const PetscReal *)((const char *)states[k] + reals[f].offset);
    PetscCall(write_reals(viewer, g, reals[f].name, buf, count));
  }
  for (PetscInt k = 0; k < count; k++) ibuf[k] = states[k]->converged;
  PetscCall(write_ints(viewer, g, "converged", ibuf, count));
  for (PetscInt k = 0; k < count; k++) ibuf[k] = states[k]->stable;
  PetscCall(write_ints(viewer, g, "stable", ibuf, count));
  PetscCall(PetscMemzero(sbuf, NM_SWEEP_STRLEN * PetscMax(count, 1)));
  for (PetscInt k = 0; k < count; k++) PetscCall(PetscStrncpy(sbuf + NM_SWEEP_STRLEN * k, states[k]->state, NM_SWEEP_STRLEN));
  PetscCall(write_strings(viewer, g, "state", sbuf, count));
  PetscCall(PetscMemzero(sbuf, NM_SWEEP_STRLEN * PetscMax(count, 1)));
  for (PetscInt k = 0; k < count; k++) PetscCall(PetscStrncpy(sbuf + NM_SWEEP_STRLEN * k, states[k]->start, NM_SWEEP_STRLEN));
  PetscCall(write_strings(viewer, g, "start", sbuf, count));
  PetscCall(PetscFree3(buf, ibuf, sbuf));
  PetscFunctionReturn(PETSC_SUCCESS);
}

static PetscErrorCode write_file(PetscViewer viewer, const NMSweepSpec *spec, const NMSweepGrid *grid, const NMParams *base, const NMSweepRecord *rec)
{
  const PetscInt       np   = grid->npoints;
  PetscInt             nmin = 0;
  PetscReal           *buf;
  int64_t             *ibuf;
  const NMSweepState **states;

  PetscFunctionBeginUser;
  PetscCall(write_spec(viewer, spec, grid));
  PetscCall(NMParamsWriteHDF5(viewer, base));
  if (rec)
    for (PetscInt k = 0; k < np; k++) nmin += rec[k].nminima;
  PetscCall(PetscMalloc3(np + 1, &buf, PetscMax(np, grid->nrows) + 1, &ibuf, PetscMax(np, nmin) + 1, &states));
  /* /sweep: one entry per point */
  for (int a = 0; a < 2; a++) {
    for (PetscInt k = 0; k < np; k++) buf[k] = grid->axes[2 * k + a];
    PetscCall(write_reals(viewer, "/sweep", a ? "axis1" : "axis0", buf, np));
  }
  for (int v = 0; v < NM_SWEEP_NVALUES; v++) {
    for (PetscInt k = 0; k < np; k++) buf[k] = grid->values[k * NM_SWEEP_NVALUES + v];
    PetscCall(write_reals(viewer, "/sweep", NMSweepValueNames[v], buf, np));
  }
  /* the row of every point and its position along the row, from the grid (a
     numeric record carries the same numbers) */
  for (PetscInt r = 0; r < grid->nrows; r++)
    for (PetscInt k = grid->row_start[r]; k < grid->row_start[r + 1]; k++) ibuf[k] = r;
  PetscCall(write_ints(viewer, "/sweep", "row", ibuf, np));
  for (PetscInt r = 0; r < grid->nrows; r++)
    for (PetscInt k = grid->row_start[r]; k < grid->row_start[r + 1]; k++) ibuf[k] = k - grid->row_start[r];
  PetscCall(write_ints(viewer, "/sweep", "pos", ibuf, np));
  for (PetscInt r = 0; r <= grid->nrows; r++) ibuf[r] = grid->row_start[r];
  PetscCall(write_ints(viewer, "/sweep", "row_start", ibuf, grid->nrows + 1));
  /* the closed forms at every point (at the scene's core radius; in the limit
     Delta -> 0 for -sweep_solve analytic_delta0) */
  {
    PetscReal *av;
    PetscCall(PetscMalloc1(NM_SWEEP_NANALYTIC * (size_t)np + 1, &av));
    for (PetscInt k = 0; k < np; k++) PetscCall(NMSweepAnalyticValues(&grid->params[k], (PetscBool)(spec->solve == NM_SWEEP_SOLVE_ANALYTIC_DELTA0), &av[NM_SWEEP_NANALYTIC * k]));
    for (int a = 0; a < NM_SWEEP_NANALYTIC; a++) {
      for (PetscInt k = 0; k < np; k++) buf[k] = av[NM_SWEEP_NANALYTIC * k + a];
      PetscCall(write_reals(viewer, "/sweep", NMSweepAnalyticNames[a], buf, np));
    }
    PetscCall(PetscFree(av));
  }
  if (!rec) { /* an analytic sweep: no answers, no minima */
    PetscCall(PetscFree3(buf, ibuf, states));
    PetscFunctionReturn(PETSC_SUCCESS);
  }
  for (PetscInt k = 0; k < np; k++) ibuf[k] = rec[k].nminima;
  PetscCall(write_ints(viewer, "/sweep", "nminima", ibuf, np));
  for (PetscInt k = 0; k < np; k++) buf[k] = rec[k].lambda_min_shape;
  PetscCall(write_reals(viewer, "/sweep", "lambda_min_shape", buf, np));
  for (PetscInt k = 0; k < np; k++) buf[k] = rec[k].solve_time;
  PetscCall(write_reals(viewer, "/sweep", "solve_time", buf, np));
  for (PetscInt k = 0; k < np; k++) states[k] = &rec[k].best;
  PetscCall(write_states(viewer, "/sweep", states, np));
  /* /minima: every distinct minimum of every point, point after point */
  {
    int64_t *offset, *point;
    PetscInt m = 0;
    PetscCall(PetscMalloc2(np + 1, &offset, PetscMax(nmin, 1), &point));
    for (PetscInt k = 0; k < np; k++) {
      offset[k] = m;
      for (PetscInt j = 0; j < rec[k].nminima; j++, m++) {
        states[m] = &rec[k].minima[j];
        point[m]  = k;
      }
    }
    offset[np] = m;
    PetscCall(write_ints(viewer, "/minima", "offset", offset, np + 1));
    PetscCall(write_ints(viewer, "/minima", "point", point, nmin));
    PetscCall(write_states(viewer, "/minima", states, nmin));
    PetscCall(PetscFree2(offset, point));
  }
  PetscCall(PetscFree3(buf, ibuf, states));
  PetscFunctionReturn(PETSC_SUCCESS);
}

/*
  NMSweepWriteHDF5 - write the records of every point to `path`, atomically: a
  temporary file in the same directory, renamed into place (removed on failure).
  Not collective: call it on the rank that holds the records.
*/
PetscErrorCode NMSweepWriteHDF5(const NMSweepSpec *spec, const NMSweepGrid *grid, const NMParams *base, const NMSweepRecord *rec, const char *path)
{
  PetscViewer    viewer = NULL;
  NMAtomicFile   af;
  PetscErrorCode werr   = 0;
  int            werrno = 0;
  char           msg[512];

  PetscFunctionBeginUser;
  PetscCall(NMAtomicFileBegin(path, &af));
  /* quiet (one line at the end), the file closed and the temporary removed on any failure */
  PetscCall(NMOutputQuietBegin());
  werr = PetscViewerHDF5Open(PETSC_COMM_SELF, af.tmp, FILE_MODE_WRITE, &viewer);
  if (!werr) werr = write_file(viewer, spec, grid, base, rec);
  if (werr) werrno = errno;
  PetscCall(NMOutputQuietEnd());
  PetscCall(NMViewerHDF5Close(&viewer, af.tmp, &werr, &werrno));
  if (werr) {
    PetscCall(NMAtomicFileAbort(&af));
    NMOutputWriteErrorText(werr, werrno, msg, sizeof(msg));
    SETERRQ(PETSC_COMM_SELF, PETSC_ERR_FILE_WRITE, "Option -sweep_output: cannot write %s (%s); it is left as it was and no temporary file remains", path, msg);
  }
  PetscCall(NMAtomicFileCommit(PETSC_COMM_SELF, &af, "-sweep_output"));
  PetscFunctionReturn(PETSC_SUCCESS);
}
