/* HDF5 output of a solve through PetscViewerHDF5: the answer's fields, every minimum,
   and the parameters and options as attributes (layout: docs/output.md). Rank 0
   writes a temporary file and renames it, so a crash never leaves a truncated file. */
#include <errno.h>
#include <petscviewerhdf5.h>
#include <stdio.h>
#include <string.h>
#include <sys/stat.h>

#include "nemamorph/private/io.h"

/* Close the viewer of rank 0 and rename its temporary file into place; when a write
   failed (werr, werrno: the first failure, e.g. a full disk), the temporary file is
   removed instead, the target is left as it was, and every rank stops with one line. */
static PetscErrorCode finish_file(MPI_Comm comm, PetscViewer *viewer, NMAtomicFile *af, const char *option, PetscErrorCode werr, int werrno)
{
  PetscMPIInt rank;
  char        msg[512] = "";

  PetscFunctionBeginUser;
  PetscCallMPI(MPI_Comm_rank(comm, &rank));
  if (rank == 0) {
    PetscCall(NMViewerHDF5Close(viewer, af->tmp, &werr, &werrno));
    if (werr) {
      PetscCall(NMAtomicFileAbort(af));
      NMOutputWriteErrorText(werr, werrno, msg, sizeof(msg));
    }
  }
  PetscCallMPI(MPI_Bcast(msg, (PetscMPIInt)sizeof(msg), MPI_CHAR, 0, comm));
  PetscCheck(!msg[0], comm, PETSC_ERR_FILE_WRITE, "Option %s: cannot write %s (%s); it is left as it was and no temporary file remains", option, af->path, msg);
  PetscCall(NMAtomicFileCommit(comm, af, option));
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* A quiet write on rank 0: skipped after a failure, which is kept (finish_file() reports it). */
#define NM_WRITE(werr, werrno, call)                                                                                                                                                                                                                     \
  do {                                                                                                                                                                                                                                                   \
    if (!*(werr)) {                                                                                                                                                                                                                                      \
      PetscCall(NMOutputQuietBegin());                                                                                                                                                                                                                   \
      NMOutputWriteFailed((call), (werr), (werrno));                                                                                                                                                                                                     \
      PetscCall(NMOutputQuietEnd());                                                                                                                                                                                                                     \
    }                                                                                                                                                                                                                                                    \
  } while (0)

/*
  NMOutputCheckWritable - fail early, before any solve, when the HDF5 output `path`
  cannot be written (NMOutputCheckTarget(): not a regular file, a symbolic link, too
  long, a directory that takes no file).

  Collective.
*/
PetscErrorCode NMOutputCheckWritable(MPI_Comm comm, const char *option, const char *path)
{
  PetscFunctionBeginUser;
  PetscCall(NMOutputCheckTarget(comm, option, path, NM_OUTPUT_HDF5));
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* The nodal fields of a state group (n + 1 each). */
static const NMDatasetInfo node_fields[] = {
    {"r", NM_UNITS_LENGTH, "Radius of every node, from r[0] = Delta (the core radius) to r[n] = 1."},
    {"zeta", NM_UNITS_LENGTH, "Height of the membrane at every node, zeta = 0 at the edge r = 1."},
    {"phi", NM_UNITS_ANGLE, "Tangent angle of the meridian at every node, phi = atan(dzeta/dr)."},
    {"psi", NM_UNITS_ANGLE, "Angle of the director from the meridian direction at every node (0 aster, pi/2 vortex)."},
};

/* The cell fields: r_mid, then one array per NMDensityTerms member. */
static const struct {
  NMDatasetInfo info;
  size_t        offset;
} cell_fields[] = {
    {{"H", NM_UNITS_CURVATURE, "Mean curvature at the cell midpoints."}, offsetof(NMDensityTerms, mean_curvature)},
    {{"K", NM_UNITS_GAUSSIAN, "Gaussian curvature at the cell midpoints."}, offsetof(NMDensityTerms, gaussian_curvature)},
    {{"bending", NM_UNITS_ENERGY_DENSITY, "Bending energy per unit area kB H^2 at the cell midpoints."}, offsetof(NMDensityTerms, bending)},
    {{"tension", NM_UNITS_ENERGY_DENSITY, "Tension energy per unit area sigma at the cell midpoints."}, offsetof(NMDensityTerms, tension)},
    {{"splay", NM_UNITS_ENERGY_DENSITY, "Splay energy per unit area k1 S^2 at the cell midpoints."}, offsetof(NMDensityTerms, splay)},
    {{"twist", NM_UNITS_ENERGY_DENSITY, "Twist energy per unit area k2 T^2 at the cell midpoints."}, offsetof(NMDensityTerms, twist)},
    {{"bend", NM_UNITS_ENERGY_DENSITY, "Bend energy per unit area k3 B^2 at the cell midpoints."}, offsetof(NMDensityTerms, bend)},
    {{"energy_density", NM_UNITS_ENERGY_DENSITY, "Total energy per unit area f (the sum of the five terms) at the cell midpoints."}, offsetof(NMDensityTerms, total)},
};

static const NMDatasetInfo r_mid_info = {"r_mid", NM_UNITS_LENGTH, "Radius of every cell midpoint, where the cell fields are evaluated."};

static PetscErrorCode write_cell_terms(PetscViewer viewer, const char *group, const NMProfile *prof)
{
  const PetscInt n = prof->n;
  PetscReal     *buf;

  PetscFunctionBeginUser;
  PetscCall(NMViewerHDF5WriteDescribedReals(viewer, group, &r_mid_info, prof->r_mid, n, 1));
  PetscCall(PetscMalloc1(n, &buf));
  for (size_t f = 0; f < sizeof(cell_fields) / sizeof(cell_fields[0]); f++) {
    for (PetscInt i = 0; i < n; i++) buf[i] = *(const double *)((const char *)&prof->terms[i] + cell_fields[f].offset);
    PetscCall(NMViewerHDF5WriteDescribedReals(viewer, group, &cell_fields[f].info, buf, n, 1));
  }
  PetscCall(PetscFree(buf));
  PetscFunctionReturn(PETSC_SUCCESS);
}

/*
  NMStateWriteHDF5 - a state group: the nodal and cell fields of prof and the summary
  of m as attributes (docs/output.md "Each state group holds"); rank 0's viewer. The
  solve file's states and a sweep file's /fields/K (src/sweep/sweep_hdf5.c).
*/
PetscErrorCode NMStateWriteHDF5(PetscViewer viewer, const char *group, const NMProfile *prof, const NMMinimum *m)
{
  const PetscInt   n       = prof->n;
  const PetscReal *nodal[] = {prof->r, prof->zeta, prof->phi, prof->psi};

  PetscFunctionBeginUser;
  for (size_t f = 0; f < sizeof(node_fields) / sizeof(node_fields[0]); f++) PetscCall(NMViewerHDF5WriteDescribedReals(viewer, group, &node_fields[f], nodal[f], n + 1, 1));
  PetscCall(write_cell_terms(viewer, group, prof));
  PetscCall(NMViewerHDF5WriteRealAttribute(viewer, group, "energy", m->energy));
  PetscCall(NMViewerHDF5WriteRealAttribute(viewer, group, "apex_height", m->apex_height));
  PetscCall(NMViewerHDF5WriteRealAttribute(viewer, group, "psi_center", m->psi_center));
  PetscCall(NMViewerHDF5WriteRealAttribute(viewer, group, "psi_edge", m->psi_edge));
  PetscCall(NMViewerHDF5WriteRealAttribute(viewer, group, "phi_core", m->phi_core));
  PetscCall(NMViewerHDF5WriteRealAttribute(viewer, group, "max_abs_phi", m->max_abs_phi));
  PetscCall(NMViewerHDF5WriteRealAttribute(viewer, group, "core_energy", prof->core_energy));
  PetscCall(NMViewerHDF5WriteStringAttribute(viewer, group, "state", m->state));
  PetscCall(NMViewerHDF5WriteStringAttribute(viewer, group, "start", m->start));
  PetscCall(NMViewerHDF5WriteStringAttribute(viewer, group, "tao_reason", TaoConvergedReasons[m->reason]));
  PetscCall(NMViewerHDF5WriteIntAttribute(viewer, group, "converged", m->converged));
  PetscCall(NMViewerHDF5WriteIntAttribute(viewer, group, "gauge_limited", m->gauge_limited));
  PetscCall(NMViewerHDF5WriteIntAttribute(viewer, group, "overhang", m->overhang));
  PetscCall(NMViewerHDF5WriteIntAttribute(viewer, group, "self_contact", m->self_contact));
  PetscCall(NMViewerHDF5WriteRealAttribute(viewer, group, "min_radius", m->min_radius));
  PetscCall(NMViewerHDF5WriteIntAttribute(viewer, group, "iterations", m->iterations));
  PetscFunctionReturn(PETSC_SUCCESS);
}

/*
  NMParamsWriteHDF5 - the scene as attributes of /parameters, with every option of the
  run (rank 0's viewer). Shared by the solve, stability and sweep files; a sweep flags
  the stored parameters it varies in varying[NM_PARAM_NSTORED] (NULL: none), which are
  left out (its file says where they are).
*/
PetscErrorCode NMParamsWriteHDF5(PetscViewer viewer, const NMParams *p, const PetscBool *varying)
{
  const char *g = "/parameters";
  PetscInt    n = p->n;
  char       *options;

  PetscFunctionBeginUser;
  for (int v = 0; v < NM_PARAM_NSTORED; v++)
    if (!varying || !varying[v]) PetscCall(NMViewerHDF5WriteRealAttribute(viewer, g, NMParamNames[v], NMParamsGetValue(p, (NMParamName)v)));
  PetscCall(PetscViewerHDF5WriteAttribute(viewer, g, "n", PETSC_INT, &n));
  PetscCall(NMViewerHDF5WriteStringAttribute(viewer, g, "grid", NMGridTypes[p->grid]));
  PetscCall(NMViewerHDF5WriteStringAttribute(viewer, g, "bc_slope", NMSlopeBCs[p->bc_slope]));
  PetscCall(NMViewerHDF5WriteStringAttribute(viewer, g, "bc_phase", NMPhaseBCs[p->bc_phase]));
  PetscCall(NMViewerHDF5WriteStringAttribute(viewer, g, "phase_mode", NMPhaseModes[p->phase_mode]));
  PetscCall(NMViewerHDF5WriteRealAttribute(viewer, g, "gauge_margin", p->gauge_margin));
  PetscCall(PetscOptionsGetAll(NULL, &options));
  PetscCall(NMViewerHDF5WriteStringAttribute(viewer, g, "options", options));
  PetscCall(PetscFree(options));
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* NMDiscretizationWriteHDF5 - the problem's gauge, quadrature and fe_order as attributes
   of /parameters (a stored state's nodes follow from them). */
PetscErrorCode NMDiscretizationWriteHDF5(PetscViewer viewer, NMProblem prob)
{
  NMQuadratureType quadrature;
  PetscInt         fe_order;
  NMProblemType    gauge;

  PetscFunctionBeginUser;
  PetscCall(NMProblemGetQuadrature(prob, &quadrature));
  PetscCall(NMProblemGetFEOrder(prob, &fe_order));
  PetscCall(NMProblemGetType(prob, &gauge));
  PetscCall(NMViewerHDF5WriteStringAttribute(viewer, "/parameters", "gauge", gauge));
  PetscCall(NMViewerHDF5WriteStringAttribute(viewer, "/parameters", "quadrature", NMQuadratureTypes[quadrature]));
  PetscCall(PetscViewerHDF5WriteAttribute(viewer, "/parameters", "fe_order", PETSC_INT, &fe_order));
  PetscFunctionReturn(PETSC_SUCCESS);
}

static PetscErrorCode write_parameters(PetscViewer viewer, NMProblem prob, const char *tao_type)
{
  const NMParams *p;

  PetscFunctionBeginUser;
  PetscCall(NMProblemGetParams(prob, &p));
  PetscCall(NMParamsWriteHDF5(viewer, p, NULL));
  PetscCall(NMDiscretizationWriteHDF5(viewer, prob));
  PetscCall(NMViewerHDF5WriteStringAttribute(viewer, "/parameters", "tao_type", tao_type));
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* One profile per written state; computed collectively, written by rank 0. The
   answer /state is a hard link to /minima/0 when it is the lowest minimum (it is
   written as a group of its own only when there is no minimum: a failed solve). */
static PetscErrorCode write_states(NMProblem prob, const NMSolveResult *res, PetscViewer viewer, PetscMPIInt rank, PetscErrorCode *werr, int *werrno)
{
  const NMMinimum *best      = NMSolveResultAnswer(res);
  const PetscBool  is_linked = (PetscBool)(best && res->nminima > 0 && best == &res->minima[0]);
  char             group[64];

  PetscFunctionBeginUser;
  for (PetscInt k = -1; k < res->nminima + res->nsaddles; k++) {
    const PetscBool  saddle = (PetscBool)(k >= res->nminima);
    const NMMinimum *m      = k < 0 ? best : (saddle ? &res->saddles[k - res->nminima] : &res->minima[k]);
    NMProfile        prof;

    if (!m || (k < 0 && is_linked)) continue;
    PetscCall(NMProfileCompute(prob, m->X, &prof));
    if (k < 0) PetscCall(PetscStrncpy(group, "/state", sizeof(group)));
    else if (saddle) PetscCall(PetscSNPrintf(group, sizeof(group), "/saddles/%" PetscInt_FMT, k - res->nminima));
    else PetscCall(PetscSNPrintf(group, sizeof(group), "/minima/%" PetscInt_FMT, k));
    if (rank == 0) {
      NM_WRITE(werr, werrno, NMStateWriteHDF5(viewer, group, &prof, m));
      if (k >= 0) NM_WRITE(werr, werrno, NMViewerHDF5WriteRealAttribute(viewer, group, "lambda_min", m->lambda_min));
      if (k >= 0 && m->modes_checked) { /* -stability_modes: as in the JSON minima */
        NM_WRITE(werr, werrno, NMViewerHDF5WriteStringAttribute(viewer, group, "modes_verdict", NMVerdicts[m->modes_verdict]));
        NM_WRITE(werr, werrno, NMViewerHDF5WriteRealAttribute(viewer, group, "modes_lambda_min", m->modes_lambda_min));
        NM_WRITE(werr, werrno, NMViewerHDF5WriteIntAttribute(viewer, group, "modes_m_min", m->modes_m_min));
      }
    }
    PetscCall(NMProfileDestroy(&prof));
  }
  if (rank == 0 && is_linked) NM_WRITE(werr, werrno, NMViewerHDF5Link(viewer, "/minima/0", "/state"));
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* -solve_richardson: attributes of the answer's group /state (docs/output.md; rank 0). */
static PetscErrorCode write_richardson(PetscViewer viewer, const NMRichardson *r)
{
  const PetscInt trusted = r->trusted, order = r->order, n_fine = r->n_fine;

  PetscFunctionBeginUser;
  PetscCall(NMViewerHDF5WriteRealAttribute(viewer, "/state", "energy_2n", r->energy_fine));
  PetscCall(NMViewerHDF5WriteRealAttribute(viewer, "/state", "energy_extrapolated", r->trusted ? r->extrapolated : NAN));
  PetscCall(NMViewerHDF5WriteRealAttribute(viewer, "/state", "error_estimate", r->trusted ? r->error_estimate : NAN));
  PetscCall(PetscViewerHDF5WriteAttribute(viewer, "/state", "richardson_trusted", PETSC_INT, &trusted));
  PetscCall(PetscViewerHDF5WriteAttribute(viewer, "/state", "richardson_order", PETSC_INT, &order));
  PetscCall(PetscViewerHDF5WriteAttribute(viewer, "/state", "richardson_n_2n", PETSC_INT, &n_fine));
  PetscCall(NMViewerHDF5WriteStringAttribute(viewer, "/state", "richardson_remark", r->remark));
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* The solve file's parameters and counts (rank 0). */
static PetscErrorCode write_header(PetscViewer viewer, NMProblem prob, const NMSolveResult *res)
{
  PetscInt nminima = res->nminima, nsaddles = res->nsaddles;

  PetscFunctionBeginUser;
  PetscCall(write_parameters(viewer, prob, res->tao_type));
  PetscCall(PetscViewerHDF5WriteAttribute(viewer, "/", "nminima", PETSC_INT, &nminima));
  PetscCall(PetscViewerHDF5WriteAttribute(viewer, "/", "nsaddles", PETSC_INT, &nsaddles));
  PetscCall(NMViewerHDF5WriteRunAttributes(viewer, "nemamorph-solve-2"));
  PetscFunctionReturn(PETSC_SUCCESS);
}

/*
  NMSolveWriteHDF5 - write the result of a solve to `path` (atomically, by rank 0).

  Collective.
*/
PetscErrorCode NMSolveWriteHDF5(NMProblem prob, const NMSolveResult *res, const char *path)
{
  PetscViewer     viewer = NULL;
  PetscMPIInt     rank;
  NMAtomicFile    af;
  const NMParams *params;
  MPI_Comm        comm;
  PetscErrorCode  werr   = 0;
  int             werrno = 0;

  PetscFunctionBeginUser;
  PetscCall(NMProblemGetParams(prob, &params));
  PetscCall(NMProblemGetComm(prob, &comm));
  PetscCallMPI(MPI_Comm_rank(comm, &rank));
  PetscCall(NMAtomicFileBegin(path, &af));
  if (rank == 0) {
    NM_WRITE(&werr, &werrno, PetscViewerHDF5Open(PETSC_COMM_SELF, af.tmp, FILE_MODE_WRITE, &viewer));
    NM_WRITE(&werr, &werrno, write_header(viewer, prob, res));
  }
  PetscCall(write_states(prob, res, viewer, rank, &werr, &werrno));
  if (rank == 0 && res->richardson.computed && NMSolveResultAnswer(res)) NM_WRITE(&werr, &werrno, write_richardson(viewer, &res->richardson));
  PetscCall(finish_file(comm, &viewer, &af, "-output", werr, werrno));
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* The spectrum's datasets of /stability. */
static const NMDatasetInfo spectrum_fields[] = {
    {"eigenvalues", NM_UNITS_EIGENVALUE, "Eigenvalues lambda of H v = lambda M v (the energy's Hessian over the lumped area mass), ascending."},
    {"residuals", NM_UNITS_RATIO, "Relative residual of every eigenpair as SLEPc reports it."},
    {"blocks", NM_UNITS_INDEX, "Block of every eigenpair: 0 shape (phi), 1 director (psi), 2 mixed."},
};

/* The modes' datasets of /stability/modes/K. */
static const NMDatasetInfo mode_fields[] = {
    {"phi", "rad (per unit amplitude of the mode, normalized as SLEPc returns it)", "The mode's phi component at every node (zero at fixed unknowns)."},
    {"psi", "rad (per unit amplitude of the mode, normalized as SLEPc returns it)", "The mode's psi component at every node (zero at fixed unknowns)."},
};

/* The stability file's parameters, state and spectrum (rank 0). */
static PetscErrorCode write_spectrum(PetscViewer viewer, NMProblem prob, const NMProfile *prof, const NMSpectrum *spec)
{
  PetscReal     *blocks;
  PetscInt       nconv     = spec->nconv;
  const PetscInt converged = spec->converged;

  PetscFunctionBeginUser;
  PetscCall(write_parameters(viewer, prob, "none"));
  PetscCall(NMViewerHDF5WriteRunAttributes(viewer, "nemamorph-stability-2"));
  PetscCall(NMViewerHDF5WriteDescribedReals(viewer, "/stability", &node_fields[0], prof->r, prof->n + 1, 1));
  PetscCall(NMViewerHDF5WriteDescribedReals(viewer, "/stability", &node_fields[2], prof->phi, prof->n + 1, 1));
  PetscCall(NMViewerHDF5WriteDescribedReals(viewer, "/stability", &node_fields[3], prof->psi, prof->n + 1, 1));
  if (nconv > 0) {
    PetscCall(NMViewerHDF5WriteDescribedReals(viewer, "/stability", &spectrum_fields[0], spec->eigenvalues, nconv, 1));
    PetscCall(NMViewerHDF5WriteDescribedReals(viewer, "/stability", &spectrum_fields[1], spec->residuals, nconv, 1));
    PetscCall(PetscMalloc1(nconv, &blocks));
    for (PetscInt k = 0; k < nconv; k++) blocks[k] = (PetscReal)spec->blocks[k];
    PetscCall(NMViewerHDF5WriteDescribedReals(viewer, "/stability", &spectrum_fields[2], blocks, nconv, 1));
    PetscCall(PetscFree(blocks));
  }
  PetscCall(PetscViewerHDF5WriteAttribute(viewer, "/stability", "nconv", PETSC_INT, &nconv));
  PetscCall(NMViewerHDF5WriteStringAttribute(viewer, "/stability", "verdict", NMVerdicts[spec->verdict]));
  PetscCall(PetscViewerHDF5WriteAttribute(viewer, "/stability", "converged", PETSC_INT, &converged));
  PetscCall(NMViewerHDF5WriteRealAttribute(viewer, "/stability", "lambda_min", spec->lambda_min));
  PetscCall(NMViewerHDF5WriteRealAttribute(viewer, "/stability", "coupling_norm", spec->coupling_norm));
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* Mode k of the spectrum (rank 0). */
static PetscErrorCode write_mode(PetscViewer viewer, PetscInt k, const NMProfile *mode, const NMSpectrum *spec)
{
  char group[64];

  PetscFunctionBeginUser;
  PetscCall(PetscSNPrintf(group, sizeof(group), "/stability/modes/%" PetscInt_FMT, k));
  PetscCall(NMViewerHDF5WriteDescribedReals(viewer, group, &mode_fields[0], mode->phi, mode->n + 1, 1));
  PetscCall(NMViewerHDF5WriteDescribedReals(viewer, group, &mode_fields[1], mode->psi, mode->n + 1, 1));
  PetscCall(NMViewerHDF5WriteRealAttribute(viewer, group, "lambda", spec->eigenvalues[k]));
  PetscCall(NMViewerHDF5WriteStringAttribute(viewer, group, "block", NMBlocks[spec->blocks[k]]));
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* The eigenvalues of a block of an angular mode, /angular_modes/m<M>_<block>/eigenvalues. */
static const NMDatasetInfo angular_mode_eigenvalues = {
    "eigenvalues", NM_UNITS_EIGENVALUE,
    "Lowest eigenvalues of this block of angular mode m, ascending, the zero modes removed (H v = lambda M v, M the lumped mass of docs/stability.md); each double (cos and sin copy) listed once when multiplicity is 2."};

/* One block of the angular modes (rank 0): its eigenvalues and attributes. */
static PetscErrorCode write_angular_block(PetscViewer viewer, const NMModeBlock *blk)
{
  char group[64];

  PetscFunctionBeginUser;
  PetscCall(PetscSNPrintf(group, sizeof(group), "/angular_modes/m%" PetscInt_FMT "_%s", blk->m, NMBlocks[blk->block]));
  if (blk->nconv > 0) PetscCall(NMViewerHDF5WriteDescribedReals(viewer, group, &angular_mode_eigenvalues, blk->eigenvalues, blk->nconv, 1));
  PetscCall(NMViewerHDF5WriteIntAttribute(viewer, group, "m", blk->m));
  PetscCall(NMViewerHDF5WriteStringAttribute(viewer, group, "block", NMBlocks[blk->block]));
  PetscCall(NMViewerHDF5WriteStringAttribute(viewer, group, "verdict", NMVerdicts[blk->verdict]));
  PetscCall(NMViewerHDF5WriteIntAttribute(viewer, group, "multiplicity", blk->multiplicity));
  PetscCall(NMViewerHDF5WriteIntAttribute(viewer, group, "zero_modes", blk->zero_modes));
  PetscCall(NMViewerHDF5WriteIntAttribute(viewer, group, "missed_below", blk->below_count));
  PetscCall(NMViewerHDF5WriteIntAttribute(viewer, group, "nconv", blk->nconv));
  PetscCall(NMViewerHDF5WriteIntAttribute(viewer, group, "converged", blk->converged));
  PetscCall(NMViewerHDF5WriteIntAttribute(viewer, group, "cos_sin_coupled", blk->cos_sin_coupled));
  PetscCall(NMViewerHDF5WriteRealAttribute(viewer, group, "shape_director_coupling", blk->coupling));
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* The angular modes of -stability_modes (rank 0): /angular_modes with the verdict over
   every m and one group per m and block (docs/output.md). */
static PetscErrorCode write_angular_modes(PetscViewer viewer, const NMModeSpectrum *ms)
{
  PetscFunctionBeginUser;
  PetscCall(NMViewerHDF5WriteStringAttribute(viewer, "/angular_modes", "core_model", NMCoreModels[ms->core]));
  PetscCall(NMViewerHDF5WriteStringAttribute(viewer, "/angular_modes", "modes_state", ms->solved ? "solved" : "flat"));
  PetscCall(NMViewerHDF5WriteStringAttribute(viewer, "/angular_modes", "verdict", NMVerdicts[ms->verdict]));
  PetscCall(NMViewerHDF5WriteIntAttribute(viewer, "/angular_modes", "converged", ms->converged));
  PetscCall(NMViewerHDF5WriteIntAttribute(viewer, "/angular_modes", "nblocks", ms->nblocks));
  for (PetscInt b = 0; b < ms->nblocks; b++) PetscCall(write_angular_block(viewer, &ms->blocks[b]));
  PetscFunctionReturn(PETSC_SUCCESS);
}

/*
  NMSpectrumWriteHDF5 - write a spectrum (eigenvalues, blocks, residuals, and each
  mode's phi and psi on the nodes), the state's node radii and, when `ms` is not NULL,
  the angular modes (-stability_modes) to `path`, atomically.

  Collective.
*/
PetscErrorCode NMSpectrumWriteHDF5(NMProblem prob, Vec X, const NMSpectrum *spec, const NMModeSpectrum *ms, const char *path)
{
  PetscViewer    viewer = NULL;
  PetscMPIInt    rank;
  NMAtomicFile   af;
  NMProfile      prof;
  MPI_Comm       comm;
  PetscErrorCode werr   = 0;
  int            werrno = 0;

  PetscFunctionBeginUser;
  PetscCall(NMProblemGetComm(prob, &comm));
  PetscCallMPI(MPI_Comm_rank(comm, &rank));
  PetscCall(NMAtomicFileBegin(path, &af));
  PetscCall(NMProfileCompute(prob, X, &prof));
  if (rank == 0) {
    NM_WRITE(&werr, &werrno, PetscViewerHDF5Open(PETSC_COMM_SELF, af.tmp, FILE_MODE_WRITE, &viewer));
    NM_WRITE(&werr, &werrno, write_spectrum(viewer, prob, &prof, spec));
    if (ms) NM_WRITE(&werr, &werrno, write_angular_modes(viewer, ms));
  }
  for (PetscInt k = 0; k < spec->nconv; k++) {
    NMProfile mode;
    PetscCall(NMProfileCompute(prob, spec->modes[k], &mode));
    if (rank == 0) NM_WRITE(&werr, &werrno, write_mode(viewer, k, &mode, spec));
    PetscCall(NMProfileDestroy(&mode));
  }
  PetscCall(NMProfileDestroy(&prof));
  PetscCall(finish_file(comm, &viewer, &af, "-output", werr, werrno));
  PetscFunctionReturn(PETSC_SUCCESS);
}
