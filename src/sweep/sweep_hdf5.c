/* HDF5 output of a sweep: one file, written by rank 0 through PetscViewerHDF5 on
   PETSC_COMM_SELF to a temporary name and renamed (NMAtomicFile; layout:
   docs/sweep.md). Real arrays are Vecs viewed into the file (NMViewerHDF5WriteReals,
   as the solve's file does); integer and string arrays, which a Vec cannot hold, are
   written with the HDF5 calls on the viewer's file. Every dataset has units and a
   description, strings are variable-length UTF-8, and the plot coordinates /sweep/axis0
   and /sweep/axis1 are dimension scales of every per-point dataset. */
#include <errno.h>
#include <hdf5_hl.h>
#include <petscviewerhdf5.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>

#include "nemamorph/private/io.h"
#include "nemamorph/stability.h"
#include "nemamorph/sweep.h"

#define NM_SWEEP_STRLEN 64

/* The absolute path group/name of a dataset. */
static PetscErrorCode dataset_path(const char *group, const char *name, char *path, size_t len)
{
  PetscFunctionBeginUser;
  PetscCall(PetscSNPrintf(path, len, "%s/%s", group, name));
  PetscFunctionReturn(PETSC_SUCCESS);
}

static PetscErrorCode write_reals(PetscViewer viewer, const char *group, const NMDatasetInfo *info, const PetscReal *values, PetscInt count)
{
  char path[PETSC_MAX_PATH_LEN];

  PetscFunctionBeginUser;
  if (count > 0) {
    PetscCall(NMViewerHDF5WriteDescribedReals(viewer, group, info, values, count, 1));
    PetscFunctionReturn(PETSC_SUCCESS);
  } else {
    hid_t   file, grp, space, dset;
    hsize_t dim = 0;
    PetscCall(PetscViewerHDF5OpenGroup(viewer, group, &file, &grp));
    NM_H5R(space, H5Screate_simple(1, &dim, NULL));
    NM_H5R(dset, H5Dcreate2(grp, info->name, H5T_NATIVE_DOUBLE, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT));
    NM_H5(H5Dclose(dset));
    NM_H5(H5Sclose(space));
    NM_H5(H5Gclose(grp));
  }
  PetscCall(dataset_path(group, info->name, path, sizeof(path)));
  PetscCall(NMViewerHDF5Describe(viewer, path, info->units, info->description));
  PetscFunctionReturn(PETSC_SUCCESS);
}

static PetscErrorCode write_ints(PetscViewer viewer, const char *group, const NMDatasetInfo *info, const int64_t *values, PetscInt count)
{
  hid_t   file, grp, space, dset;
  hsize_t dim = (hsize_t)count;
  char    path[PETSC_MAX_PATH_LEN];

  PetscFunctionBeginUser;
  PetscCall(PetscViewerHDF5OpenGroup(viewer, group, &file, &grp));
  NM_H5R(space, H5Screate_simple(1, &dim, NULL));
  NM_H5R(dset, H5Dcreate2(grp, info->name, H5T_NATIVE_INT64, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT));
  if (count > 0) NM_H5(H5Dwrite(dset, H5T_NATIVE_INT64, H5S_ALL, H5S_ALL, H5P_DEFAULT, values));
  NM_H5(H5Dclose(dset));
  NM_H5(H5Sclose(space));
  NM_H5(H5Gclose(grp));
  PetscCall(dataset_path(group, info->name, path, sizeof(path)));
  PetscCall(NMViewerHDF5Describe(viewer, path, info->units, info->description));
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* count strings of NM_SWEEP_STRLEN bytes each in values, as variable-length UTF-8
   strings, into the group g of the serially opened file. */
static PetscErrorCode write_strings(hid_t file, const char *g, const NMDatasetInfo *info, const char *values, PetscInt count)
{
  hid_t        grp, space, dset, type;
  hsize_t      dim = (hsize_t)count;
  const char **text;

  PetscFunctionBeginUser;
  PetscCall(PetscMalloc1(PetscMax(count, 1), &text));
  for (PetscInt k = 0; k < count; k++) text[k] = values + NM_SWEEP_STRLEN * k;
  NM_H5R(grp, H5Gopen2(file, g, H5P_DEFAULT));
  PetscCall(NMHDF5StringType(&type));
  NM_H5R(space, H5Screate_simple(1, &dim, NULL));
  NM_H5R(dset, H5Dcreate2(grp, info->name, type, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT));
  if (count > 0) NM_H5(H5Dwrite(dset, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, text));
  PetscCall(NMHDF5Describe(dset, info->units, info->description));
  NM_H5(H5Dclose(dset));
  NM_H5(H5Sclose(space));
  NM_H5(H5Tclose(type));
  NM_H5(H5Gclose(grp));
  PetscCall(PetscFree(text));
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* -stability_modes: the requested modes as a list "0,1,2" and the core model. */
static PetscErrorCode write_modes_attributes(PetscViewer viewer, const NMSweepSpec *s)
{
  char   list[8 * NM_SWEEP_MAX_MODES] = "";
  size_t used                         = 0;

  PetscFunctionBeginUser;
  for (PetscInt k = 0; k < s->nmodes; k++) {
    PetscCall(PetscSNPrintf(list + used, sizeof(list) - used, "%s%" PetscInt_FMT, k ? "," : "", s->modes[k]));
    PetscCall(PetscStrlen(list, &used));
  }
  PetscCall(NMViewerHDF5WriteStringAttribute(viewer, "/", "stability_modes", list));
  PetscCall(NMViewerHDF5WriteStringAttribute(viewer, "/", "core_model", NMCoreModels[s->core]));
  PetscFunctionReturn(PETSC_SUCCESS);
}

static PetscErrorCode write_spec(PetscViewer viewer, const NMSweepSpec *s, const NMSweepGrid *grid)
{
  PetscFunctionBeginUser;
  PetscCall(NMViewerHDF5WriteRunAttributes(viewer, "nemamorph-sweep-2"));
  PetscCall(NMViewerHDF5WriteStringAttribute(viewer, "/", "space", NMSweepSpaces[s->space]));
  PetscCall(NMViewerHDF5WriteStringAttribute(viewer, "/", "description", grid->description));
  PetscCall(NMViewerHDF5WriteIntAttribute(viewer, "/", "npoints", grid->npoints));
  PetscCall(NMViewerHDF5WriteIntAttribute(viewer, "/", "nrows", grid->nrows));
  PetscCall(NMViewerHDF5WriteStringAttribute(viewer, "/", "axis0", grid->axis_names[0]));
  PetscCall(NMViewerHDF5WriteStringAttribute(viewer, "/", "axis1", grid->axis_names[1]));
  PetscCall(NMViewerHDF5WriteStringAttribute(viewer, "/", "solve", NMSweepSolveModes[s->solve]));
  if (s->solve == NM_SWEEP_SOLVE_NUMERIC) {
    PetscCall(NMViewerHDF5WriteStringAttribute(viewer, "/", "starts", NMSweepStartModes[s->starts]));
    PetscCall(NMViewerHDF5WriteIntAttribute(viewer, "/", "flat_stability", s->flat_stability));
    PetscCall(NMViewerHDF5WriteIntAttribute(viewer, "/", "segment", s->segment));
    PetscCall(NMViewerHDF5WriteIntAttribute(viewer, "/", "reverse", s->reverse));
    if (s->nmodes > 0) PetscCall(write_modes_attributes(viewer, s));
  }
  switch (s->space) {
  case NM_SWEEP_LINE:
    PetscCall(NMViewerHDF5WriteStringAttribute(viewer, "/", "param", NMSweepParams[s->param]));
    PetscCall(NMViewerHDF5WriteRealAttribute(viewer, "/", "range_lo", s->range[0]));
    PetscCall(NMViewerHDF5WriteRealAttribute(viewer, "/", "range_hi", s->range[1]));
    break;
  case NM_SWEEP_RATIO:
    PetscCall(NMViewerHDF5WriteStringAttribute(viewer, "/", "param2", NMSweepParams[s->param2]));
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

/* The units and meaning of the scene's parameters, by name (NMParamNames). */
static const NMDatasetInfo param_info[] = {
    {"k1", NM_UNITS_MODULUS, "Splay modulus k1"},
    {"k2", NM_UNITS_MODULUS, "Twist modulus k2"},
    {"k3", NM_UNITS_MODULUS, "Bend modulus k3"},
    {"kB", NM_UNITS_MODULUS, "Bending modulus kB"},
    {"sigma", NM_UNITS_TENSION, "Surface tension sigma"},
    {"phase", NM_UNITS_ANGLE, "Director phase psi of -phase (used as -phase_mode says)"},
    {"phase_edge", NM_UNITS_ANGLE, "Edge phase psi(1) of -phase_edge (with -bc_phase fixed)"},
    {"core_radius", NM_UNITS_LENGTH, "Core radius Delta"},
    {"slope", NM_UNITS_RATIO, "Clamped edge slope zeta_r(1) of -slope (with -bc_slope clamped)"},
    {"k", NM_UNITS_MODULUS, "Sum k = k1 + k2 + k3 of the Frank moduli"},
};

/* The closed forms of every point (NMSweepAnalyticNames, in that order). */
static const NMDatasetInfo analytic_info[NM_SWEEP_NANALYTIC] = {
    {"analytic_phase", NM_UNITS_ANGLE, "Uniform phase psi at which the closed forms are evaluated at every point (the prescribed phase, else the fixed edge phase, else the aster)."},
    {"cone_slope2", NM_UNITS_RATIO, "Squared slope m^2 of the energy-minimizing cone at every point (SI eq:m2SI; negative: no cone)."},
    {"cone_height", NM_UNITS_LENGTH, "Height m = sqrt(max(m^2, 0)) of that cone at R = 1 at every point (SI Section 2.3)."},
    {"eq5_margin", NM_UNITS_MODULUS, "k1 minus the Eq. 5 threshold k1 at every point (> 0: past the flat/cone aster threshold)."},
    {"eq6_margin", NM_UNITS_MODULUS, "k1 minus the Eq. 6 k1 at the point's k3 (< 0: the aster cone is below the flat vortex)."},
    {"stability_margin", NM_UNITS_MODULUS, "LHS - RHS of SI eq:43 at the phase psi at every point (> 0: the flat disc is linearly unstable as Delta -> 0)."},
};

/* The units and meaning of a plot coordinate: a parameter's, else a dimensionless one. */
static void axis_info(const char *axis, int a, char *description, size_t len, const char **units)
{
  *units = NM_UNITS_RATIO;
  for (size_t i = 0; i < sizeof(param_info) / sizeof(param_info[0]); i++)
    if (!strcmp(axis, param_info[i].name)) *units = param_info[i].units;
  if (!strcmp(axis, "none")) snprintf(description, len, "Plot coordinate %d, none for this sweep (zero at every point).", a);
  else snprintf(description, len, "Plot coordinate %d, %s, of every point (the root attribute axis%d names it).", a, axis, a);
}

/* The numeric columns of a list of states (answers or minima, `whose`) into group g
   (the labels: write_labels()). */
static PetscErrorCode write_states(PetscViewer viewer, const char *g, const char *whose, const NMSweepState *const *states, PetscInt count)
{
  PetscReal *buf;
  int64_t   *ibuf;
  char       description[256];
  const struct {
    const char *name, *units, *what;
    size_t      offset;
  } reals[] = {
      {"energy", NM_UNITS_ENERGY, "Energy F", offsetof(NMSweepState, energy)},
      {"apex_height", NM_UNITS_LENGTH, "Apex height zeta(0), with the core cap,", offsetof(NMSweepState, apex_height)},
      {"psi_center", NM_UNITS_ANGLE, "Director angle psi at the core radius Delta", offsetof(NMSweepState, psi_center)},
      {"psi_edge", NM_UNITS_ANGLE, "Director angle psi at the edge r = 1", offsetof(NMSweepState, psi_edge)},
      {"lambda_min", NM_UNITS_EIGENVALUE, "Lowest Hessian eigenvalue (NaN when not computed)", offsetof(NMSweepState, lambda_min)},
  };
  NMDatasetInfo info;

  PetscFunctionBeginUser;
  info.description = description;
  PetscCall(PetscMalloc2(PetscMax(count, 1), &buf, PetscMax(count, 1), &ibuf));
  for (size_t f = 0; f < sizeof(reals) / sizeof(reals[0]); f++) {
    for (PetscInt k = 0; k < count; k++) buf[k] = *(const PetscReal *)((const char *)states[k] + reals[f].offset);
    info.name  = reals[f].name;
    info.units = reals[f].units;
    PetscCall(PetscSNPrintf(description, sizeof(description), "%s of %s.", reals[f].what, whose));
    PetscCall(write_reals(viewer, g, &info, buf, count));
  }
  info.units = NM_UNITS_FLAG;
  for (PetscInt k = 0; k < count; k++) ibuf[k] = states[k]->converged;
  info.name = "converged";
  PetscCall(PetscSNPrintf(description, sizeof(description), "Whether the solve of %s converged.", whose));
  PetscCall(write_ints(viewer, g, &info, ibuf, count));
  for (PetscInt k = 0; k < count; k++) ibuf[k] = states[k]->stable;
  info.name = "stable";
  PetscCall(PetscSNPrintf(description, sizeof(description), "Whether %s is a minimum, not a saddle (with -stability_modes, of the answer: and no requested angular mode m is unstable).", whose));
  PetscCall(write_ints(viewer, g, &info, ibuf, count));
  PetscCall(PetscFree2(buf, ibuf));
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* The labels of a list of states into group g of the serially opened file. */
static PetscErrorCode write_labels(hid_t file, const char *g, const char *whose, const NMSweepState *const *states, PetscInt count)
{
  char         *sbuf, description[256];
  NMDatasetInfo info = {"state", NM_UNITS_LABEL, description};

  PetscFunctionBeginUser;
  PetscCall(PetscCalloc1(NM_SWEEP_STRLEN * PetscMax(count, 1), &sbuf));
  for (PetscInt k = 0; k < count; k++) PetscCall(PetscStrncpy(sbuf + NM_SWEEP_STRLEN * k, states[k]->state, NM_SWEEP_STRLEN));
  PetscCall(PetscSNPrintf(description, sizeof(description), "State label (docs/model.md) of %s.", whose));
  PetscCall(write_strings(file, g, &info, sbuf, count));
  PetscCall(PetscMemzero(sbuf, NM_SWEEP_STRLEN * PetscMax(count, 1)));
  for (PetscInt k = 0; k < count; k++) PetscCall(PetscStrncpy(sbuf + NM_SWEEP_STRLEN * k, states[k]->start, NM_SWEEP_STRLEN));
  info.name = "start";
  PetscCall(PetscSNPrintf(description, sizeof(description), "Where %s came from: a start, forward, backward, an escape, or error.", whose));
  PetscCall(write_strings(file, g, &info, sbuf, count));
  PetscCall(PetscFree(sbuf));
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* /parameters of a sweep: the stored parameters that vary over the points are listed
   in `varying`, each with <name>_min, <name>_max and <name>_count (distinct values; the
   value at every point is /sweep/<name>), and left out as scalars; the others, listed
   in `fixed`, have the value every point shares, as do the scene's other settings. */
static PetscErrorCode write_parameters(PetscViewer viewer, const NMSweepGrid *grid, const NMParams *base)
{
  const PetscInt np = grid->npoints;
  PetscBool      varying[NM_SWEEP_NVALUES];
  const char    *names[2][NM_SWEEP_NVALUES];
  PetscInt       count[2] = {0, 0};
  PetscReal     *sorted;
  char           attr[64];
  NMProblem      prob;

  PetscFunctionBeginUser;
  PetscCall(PetscMalloc1(PetscMax(np, 1), &sorted));
  for (int v = 0; v < NM_SWEEP_NVALUES; v++) {
    PetscInt distinct = np > 0;
    for (PetscInt k = 0; k < np; k++) sorted[k] = grid->values[k * NM_SWEEP_NVALUES + v];
    PetscCall(PetscSortReal(np, sorted));
    for (PetscInt k = 1; k < np; k++) distinct += sorted[k] != sorted[k - 1];
    varying[v]                             = (PetscBool)(distinct > 1);
    names[varying[v]][count[varying[v]]++] = NMSweepValueNames[v];
    if (!varying[v]) continue;
    PetscCall(PetscSNPrintf(attr, sizeof(attr), "%s_min", NMSweepValueNames[v]));
    PetscCall(NMViewerHDF5WriteRealAttribute(viewer, "/parameters", attr, sorted[0]));
    PetscCall(PetscSNPrintf(attr, sizeof(attr), "%s_max", NMSweepValueNames[v]));
    PetscCall(NMViewerHDF5WriteRealAttribute(viewer, "/parameters", attr, sorted[np - 1]));
    PetscCall(PetscSNPrintf(attr, sizeof(attr), "%s_count", NMSweepValueNames[v]));
    PetscCall(NMViewerHDF5WriteIntAttribute(viewer, "/parameters", attr, distinct));
  }
  PetscCall(PetscFree(sorted));
  PetscCall(NMViewerHDF5WriteStringListAttribute(viewer, "/parameters", "varying", names[1], count[1]));
  PetscCall(NMViewerHDF5WriteStringListAttribute(viewer, "/parameters", "fixed", names[0], count[0]));
  PetscCall(NMParamsWriteHDF5(viewer, np > 0 ? &grid->params[0] : base, varying));
  PetscCall(NMProblemCreate(PETSC_COMM_SELF, np > 0 ? &grid->params[0] : base, &prob)); /* the discretization every point has */
  PetscCall(NMDiscretizationWriteHDF5(viewer, prob));
  PetscCall(NMProblemDestroy(&prob));
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* axis0 and axis1 of /sweep as dimension scales, attached to dimension 0 of every other
   per-point dataset of /sweep. */
static PetscErrorCode write_scales(hid_t file, const NMSweepGrid *grid)
{
  static const char *const per_point[] = {"row",   "pos",   "energy",  "apex_height",      "psi_center", "psi_edge",   "lambda_min",       "converged",  "stable",
                                          "state", "start", "nminima", "lambda_min_shape", "solve_time", "has_fields", "modes_lambda_min", "modes_m_min"};
  hid_t                    scale[2], dset;
  htri_t                   exists;

  PetscFunctionBeginUser;
  for (int a = 0; a < 2; a++) {
    NM_H5R(scale[a], H5Dopen2(file, a ? "/sweep/axis1" : "/sweep/axis0", H5P_DEFAULT));
    NM_H5(H5DSset_scale(scale[a], grid->axis_names[a]));
  }
  for (size_t i = 0; i < sizeof(per_point) / sizeof(per_point[0]) + NM_SWEEP_NVALUES + NM_SWEEP_NANALYTIC; i++) {
    const size_t np   = sizeof(per_point) / sizeof(per_point[0]);
    const char  *name = i < np ? per_point[i] : (i < np + NM_SWEEP_NVALUES ? NMSweepValueNames[i - np] : NMSweepAnalyticNames[i - np - NM_SWEEP_NVALUES]);
    char         path[PETSC_MAX_PATH_LEN];

    PetscCall(dataset_path("/sweep", name, path, sizeof(path)));
    NM_H5R(exists, H5Lexists(file, path, H5P_DEFAULT));
    if (!exists) continue; /* an analytic sweep has no answers */
    NM_H5R(dset, H5Dopen2(file, path, H5P_DEFAULT));
    for (int a = 0; a < 2; a++) NM_H5(H5DSattach_scale(dset, scale[a], 0));
    NM_H5(H5Dclose(dset));
  }
  for (int a = 0; a < 2; a++) NM_H5(H5Dclose(scale[a]));
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* Every dataset of /sweep that the grid gives: plot coordinates, scenes, rows, closed forms. */
static PetscErrorCode write_grid(PetscViewer viewer, const NMSweepSpec *spec, const NMSweepGrid *grid, PetscReal *buf, int64_t *ibuf)
{
  const PetscInt np = grid->npoints;
  NMDatasetInfo  info;
  char           description[256];

  PetscFunctionBeginUser;
  for (int a = 0; a < 2; a++) {
    for (PetscInt k = 0; k < np; k++) buf[k] = grid->axes[2 * k + a];
    axis_info(grid->axis_names[a], a, description, sizeof(description), &info.units);
    info.name        = a ? "axis1" : "axis0";
    info.description = description;
    PetscCall(write_reals(viewer, "/sweep", &info, buf, np));
  }
  for (int v = 0; v < NM_SWEEP_NVALUES; v++) {
    PetscCheck(!strcmp(param_info[v].name, NMSweepValueNames[v]), PETSC_COMM_SELF, PETSC_ERR_PLIB, "The units of /sweep/%s are not known", NMSweepValueNames[v]);
    for (PetscInt k = 0; k < np; k++) buf[k] = grid->values[k * NM_SWEEP_NVALUES + v];
    PetscCall(PetscSNPrintf(description, sizeof(description), "%s of every point's scene.", param_info[v].description));
    info = (NMDatasetInfo){NMSweepValueNames[v], param_info[v].units, description};
    PetscCall(write_reals(viewer, "/sweep", &info, buf, np));
  }
  /* the row of every point and its position along the row, from the grid (a
     numeric record carries the same numbers) */
  for (PetscInt r = 0; r < grid->nrows; r++)
    for (PetscInt k = grid->row_start[r]; k < grid->row_start[r + 1]; k++) ibuf[k] = r;
  info = (NMDatasetInfo){"row", NM_UNITS_INDEX, "Row of every point (rows are solved by continuation)."};
  PetscCall(write_ints(viewer, "/sweep", &info, ibuf, np));
  for (PetscInt r = 0; r < grid->nrows; r++)
    for (PetscInt k = grid->row_start[r]; k < grid->row_start[r + 1]; k++) ibuf[k] = k - grid->row_start[r];
  info = (NMDatasetInfo){"pos", NM_UNITS_INDEX, "Position of every point along its row, in continuation order."};
  PetscCall(write_ints(viewer, "/sweep", &info, ibuf, np));
  for (PetscInt r = 0; r <= grid->nrows; r++) ibuf[r] = grid->row_start[r];
  info = (NMDatasetInfo){"row_start", NM_UNITS_INDEX, "First point of every row, then npoints (nrows + 1 entries)."};
  PetscCall(write_ints(viewer, "/sweep", &info, ibuf, grid->nrows + 1));
  /* the closed forms at every point (at the scene's core radius; in the limit
     Delta -> 0 for -sweep_solve analytic_delta0) */
  {
    PetscReal *av;
    PetscCall(PetscMalloc1(NM_SWEEP_NANALYTIC * (size_t)np + 1, &av));
    for (PetscInt k = 0; k < np; k++) PetscCall(NMSweepAnalyticValues(&grid->params[k], (PetscBool)(spec->solve == NM_SWEEP_SOLVE_ANALYTIC_DELTA0), &av[NM_SWEEP_NANALYTIC * k]));
    for (int a = 0; a < NM_SWEEP_NANALYTIC; a++) {
      for (PetscInt k = 0; k < np; k++) buf[k] = av[NM_SWEEP_NANALYTIC * k + a];
      PetscCall(write_reals(viewer, "/sweep", &analytic_info[a], buf, np));
    }
    PetscCall(PetscFree(av));
  }
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* The answers of every point into /sweep and every distinct minimum into /minima. */
static PetscErrorCode write_records(PetscViewer viewer, const NMSweepGrid *grid, const NMSweepRecord *rec, PetscInt nmin, PetscReal *buf, int64_t *ibuf, const NMSweepState **states)
{
  const PetscInt np = grid->npoints;
  NMDatasetInfo  info;

  PetscFunctionBeginUser;
  for (PetscInt k = 0; k < np; k++) ibuf[k] = rec[k].nminima;
  info = (NMDatasetInfo){"nminima", NM_UNITS_COUNT, "Number of distinct stable minima found at every point."};
  PetscCall(write_ints(viewer, "/sweep", &info, ibuf, np));
  for (PetscInt k = 0; k < np; k++) buf[k] = rec[k].lambda_min_shape;
  info = (NMDatasetInfo){"lambda_min_shape", NM_UNITS_EIGENVALUE, "Lowest shape eigenvalue of the flat state at every point (negative: the flat disc is unstable; NaN when not computed)."};
  PetscCall(write_reals(viewer, "/sweep", &info, buf, np));
  if (np > 0 && rec[0].modes) { /* -stability_modes */
    for (PetscInt k = 0; k < np; k++) buf[k] = rec[k].modes_lambda_min;
    info = (NMDatasetInfo){"modes_lambda_min", NM_UNITS_EIGENVALUE,
                           "Lowest eigenvalue over every block of every requested angular mode m (-stability_modes, the root's stability_modes) of the answer at every point (NaN when not computed: the answer is no minimum, or is gauge-limited)."};
    PetscCall(write_reals(viewer, "/sweep", &info, buf, np));
    for (PetscInt k = 0; k < np; k++) ibuf[k] = rec[k].modes_m_min;
    info = (NMDatasetInfo){"modes_m_min", NM_UNITS_INDEX, "The angular mode m of modes_lambda_min at every point (-1 when not computed)."};
    PetscCall(write_ints(viewer, "/sweep", &info, ibuf, np));
  }
  for (PetscInt k = 0; k < np; k++) buf[k] = rec[k].solve_time;
  info = (NMDatasetInfo){"solve_time", NM_UNITS_SECONDS, "Wall time spent on every point, forward and backward passes."};
  PetscCall(write_reals(viewer, "/sweep", &info, buf, np));
  for (PetscInt k = 0; k < np; k++) states[k] = &rec[k].best;
  PetscCall(write_states(viewer, "/sweep", "the answer at every point", states, np));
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
    info       = (NMDatasetInfo){"offset", NM_UNITS_INDEX, "The minima of point p are the entries offset[p] to offset[p+1] - 1, lowest energy first (npoints + 1 entries)."};
    PetscCall(write_ints(viewer, "/minima", &info, offset, np + 1));
    info = (NMDatasetInfo){"point", NM_UNITS_INDEX, "Point (index into /sweep) of every minimum."};
    PetscCall(write_ints(viewer, "/minima", &info, point, nmin));
    PetscCall(write_states(viewer, "/minima", "every distinct minimum", states, nmin));
    PetscCall(PetscFree2(offset, point));
  }
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* -sweep_store_fields: the answer of point k as the state group /fields/k, the
   datasets and attributes of a solve file's /state (NMStateWriteHDF5), its profile
   computed from the kept nodal values on a problem of the point's scene. */
static PetscErrorCode write_point_fields(PetscViewer viewer, const NMParams *p, const NMSweepRecord *rec)
{
  const PetscReal *head = rec->fields;
  NMProblem        prob;
  NMProfile        prof;
  NMMinimum        m;
  DM               da;
  Vec              X;
  PetscScalar     *x;
  PetscInt         size, stable = rec->best.stable;
  char             group[64];

  PetscFunctionBeginUser;
  PetscCall(NMProblemCreate(PETSC_COMM_SELF, p, &prob));
  PetscCall(NMProblemGetDM(prob, &da));
  PetscCall(DMCreateGlobalVector(da, &X));
  PetscCall(VecGetLocalSize(X, &size));
  PetscCall(VecGetArray(X, &x));
  PetscCall(PetscArraycpy(x, head + NM_SWEEP_FIELD_HEAD, size));
  PetscCall(VecRestoreArray(X, &x));
  PetscCall(NMProfileCompute(prob, X, &prof));
  PetscCall(PetscMemzero(&m, sizeof(m)));
  PetscCall(PetscStrncpy(m.state, rec->best.state, sizeof(m.state)));
  PetscCall(PetscStrncpy(m.start, rec->best.start, sizeof(m.start)));
  m.energy        = rec->best.energy;
  m.apex_height   = rec->best.apex_height;
  m.psi_center    = rec->best.psi_center;
  m.psi_edge      = rec->best.psi_edge;
  m.lambda_min    = rec->best.lambda_min;
  m.converged     = rec->best.converged;
  m.phi_core      = head[NM_SWEEP_FIELD_PHI_CORE];
  m.max_abs_phi   = head[NM_SWEEP_FIELD_MAX_ABS_PHI];
  m.reason        = (TaoConvergedReason)head[NM_SWEEP_FIELD_REASON];
  m.iterations    = (PetscInt)head[NM_SWEEP_FIELD_ITERATIONS];
  m.gauge_limited = (PetscBool)(head[NM_SWEEP_FIELD_GAUGE_LIMITED] != 0.0);
  m.overhang      = prof.overhang; /* the geometry of the stored fields, as solve's */
  m.self_contact  = prof.self_contact;
  m.min_radius    = prof.min_radius;
  PetscCall(PetscSNPrintf(group, sizeof(group), "/fields/%" PetscInt_FMT, rec->index));
  PetscCall(NMStateWriteHDF5(viewer, group, &prof, &m));
  PetscCall(NMViewerHDF5WriteRealAttribute(viewer, group, "lambda_min", m.lambda_min));
  PetscCall(PetscViewerHDF5WriteAttribute(viewer, group, "stable", PETSC_INT, &stable));
  PetscCall(NMProfileDestroy(&prof));
  PetscCall(VecDestroy(&X));
  PetscCall(NMProblemDestroy(&prob));
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* -sweep_store_fields: /sweep/has_fields and a group /fields/k for every point that has them. */
static PetscErrorCode write_fields(PetscViewer viewer, const NMSweepGrid *grid, const NMSweepRecord *rec, int64_t *ibuf)
{
  const PetscInt np = grid->npoints;
  NMDatasetInfo  info;

  PetscFunctionBeginUser;
  for (PetscInt k = 0; k < np; k++) ibuf[k] = rec[k].fields != NULL;
  info = (NMDatasetInfo){"has_fields", NM_UNITS_FLAG, "Whether the answer's state of every point is the group /fields/<point> (-sweep_store_fields; not for points resumed from the journal, nor for a solve that failed with an error)."};
  PetscCall(write_ints(viewer, "/sweep", &info, ibuf, np));
  for (PetscInt k = 0; k < np; k++)
    if (rec[k].fields) PetscCall(write_point_fields(viewer, &grid->params[k], &rec[k]));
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
  PetscCall(write_parameters(viewer, grid, base));
  if (rec)
    for (PetscInt k = 0; k < np; k++) nmin += rec[k].nminima;
  PetscCall(PetscMalloc3(np + 1, &buf, PetscMax(np, grid->nrows) + 1, &ibuf, PetscMax(np, nmin) + 1, &states));
  PetscCall(write_grid(viewer, spec, grid, buf, ibuf));
  if (rec) PetscCall(write_records(viewer, grid, rec, nmin, buf, ibuf, states)); /* an analytic sweep: no answers, no minima */
  if (rec && spec->store_fields) PetscCall(write_fields(viewer, grid, rec, ibuf));
  PetscCall(PetscFree3(buf, ibuf, states));
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* What the MPI-IO driver of the viewer cannot write, on the closed temporary file
   opened again serially: the labels (variable-length strings) and the dimension
   scales. A failure is kept in *werr, *werrno. */
static PetscErrorCode write_serial(const char *tmp, const NMSweepGrid *grid, const NMSweepRecord *rec, PetscErrorCode *werr, int *werrno)
{
  const PetscInt       np   = grid->npoints;
  PetscInt             nmin = 0, m = 0;
  const NMSweepState **states;
  hid_t                file;

  PetscFunctionBeginUser;
  if (rec)
    for (PetscInt k = 0; k < np; k++) nmin += rec[k].nminima;
  PetscCall(PetscMalloc1(PetscMax(np, nmin) + 1, &states));
  PetscCall(NMOutputQuietBegin());
  file = H5Fopen(tmp, H5F_ACC_RDWR, H5P_DEFAULT);
  if (file < 0) NMOutputWriteFailed(PETSC_ERR_FILE_OPEN, werr, werrno);
  if (file >= 0 && rec) {
    for (PetscInt k = 0; k < np; k++) states[k] = &rec[k].best;
    NMOutputWriteFailed(write_labels(file, "/sweep", "the answer at every point", states, np), werr, werrno);
    for (PetscInt k = 0; k < np; k++)
      for (PetscInt j = 0; j < rec[k].nminima; j++) states[m++] = &rec[k].minima[j];
    if (!*werr) NMOutputWriteFailed(write_labels(file, "/minima", "every distinct minimum", states, nmin), werr, werrno);
  }
  if (file >= 0 && np > 0 && !*werr) NMOutputWriteFailed(write_scales(file, grid), werr, werrno);
  if (file >= 0 && H5Fclose(file) < 0) NMOutputWriteFailed(PETSC_ERR_FILE_WRITE, werr, werrno);
  PetscCall(NMOutputQuietEnd());
  PetscCall(PetscFree(states));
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
  if (!werr) PetscCall(write_serial(af.tmp, grid, rec, &werr, &werrno));
  if (werr) {
    PetscCall(NMAtomicFileAbort(&af));
    NMOutputWriteErrorText(werr, werrno, msg, sizeof(msg));
    SETERRQ(PETSC_COMM_SELF, PETSC_ERR_FILE_WRITE, "Option -sweep_output: cannot write %s (%s); it is left as it was and no temporary file remains", path, msg);
  }
  PetscCall(NMAtomicFileCommit(PETSC_COMM_SELF, &af, "-sweep_output"));
  PetscFunctionReturn(PETSC_SUCCESS);
}
