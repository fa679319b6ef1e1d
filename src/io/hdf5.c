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

/* The cell fields: one array per NMDensityTerms member. */
static PetscErrorCode write_cell_terms(PetscViewer viewer, const NMProfile *prof)
{
  const PetscInt n = prof->n;
  PetscReal     *buf;
  const struct {
    const char *name;
    size_t      offset;
  } fields[] = {
      {"H", offsetof(NMDensityTerms, mean_curvature)}, {"K", offsetof(NMDensityTerms, gaussian_curvature)}, {"bending", offsetof(NMDensityTerms, bending)}, {"tension", offsetof(NMDensityTerms, tension)},
      {"splay", offsetof(NMDensityTerms, splay)},      {"twist", offsetof(NMDensityTerms, twist)},          {"bend", offsetof(NMDensityTerms, bend)},       {"energy_density", offsetof(NMDensityTerms, total)},
  };

  PetscFunctionBeginUser;
  PetscCall(PetscMalloc1(n, &buf));
  for (size_t f = 0; f < sizeof(fields) / sizeof(fields[0]); f++) {
    for (PetscInt i = 0; i < n; i++) buf[i] = *(const double *)((const char *)&prof->terms[i] + fields[f].offset);
    PetscCall(NMViewerHDF5WriteReals(viewer, fields[f].name, buf, n, 1));
  }
  PetscCall(PetscFree(buf));
  PetscFunctionReturn(PETSC_SUCCESS);
}

static PetscErrorCode write_state(PetscViewer viewer, const char *group, const NMProfile *prof, const NMMinimum *m)
{
  const PetscInt n    = prof->n;
  PetscInt       its  = m->iterations;
  PetscInt       conv = m->converged, gauge = m->gauge_limited;

  PetscFunctionBeginUser;
  PetscCall(PetscViewerHDF5PushGroup(viewer, group));
  PetscCall(NMViewerHDF5WriteReals(viewer, "r", prof->r, n + 1, 1));
  PetscCall(NMViewerHDF5WriteReals(viewer, "zeta", prof->zeta, n + 1, 1));
  PetscCall(NMViewerHDF5WriteReals(viewer, "phi", prof->phi, n + 1, 1));
  PetscCall(NMViewerHDF5WriteReals(viewer, "psi", prof->psi, n + 1, 1));
  PetscCall(NMViewerHDF5WriteReals(viewer, "r_mid", prof->r_mid, n, 1));
  PetscCall(write_cell_terms(viewer, prof));
  PetscCall(PetscViewerHDF5PopGroup(viewer));
  PetscCall(NMViewerHDF5WriteRealAttribute(viewer, group, "energy", m->energy));
  PetscCall(NMViewerHDF5WriteRealAttribute(viewer, group, "apex_height", m->apex_height));
  PetscCall(NMViewerHDF5WriteRealAttribute(viewer, group, "psi_center", m->psi_center));
  PetscCall(NMViewerHDF5WriteRealAttribute(viewer, group, "psi_edge", m->psi_edge));
  PetscCall(NMViewerHDF5WriteRealAttribute(viewer, group, "phi_core", m->phi_core));
  PetscCall(NMViewerHDF5WriteRealAttribute(viewer, group, "max_abs_phi", m->max_abs_phi));
  PetscCall(NMViewerHDF5WriteRealAttribute(viewer, group, "core_energy", prof->core_energy));
  PetscCall(PetscViewerHDF5WriteAttribute(viewer, group, "state", PETSC_STRING, m->state));
  PetscCall(PetscViewerHDF5WriteAttribute(viewer, group, "start", PETSC_STRING, m->start));
  PetscCall(PetscViewerHDF5WriteAttribute(viewer, group, "tao_reason", PETSC_STRING, TaoConvergedReasons[m->reason]));
  PetscCall(PetscViewerHDF5WriteAttribute(viewer, group, "converged", PETSC_INT, &conv));
  PetscCall(PetscViewerHDF5WriteAttribute(viewer, group, "gauge_limited", PETSC_INT, &gauge));
  PetscCall(PetscViewerHDF5WriteAttribute(viewer, group, "iterations", PETSC_INT, &its));
  PetscFunctionReturn(PETSC_SUCCESS);
}

/*
  NMParamsWriteHDF5 - the scene as attributes of /parameters, with every option of the
  run (rank 0's viewer). Shared by the solve, stability and sweep files.
*/
PetscErrorCode NMParamsWriteHDF5(PetscViewer viewer, const NMParams *p)
{
  const char *g = "/parameters";
  PetscInt    n = p->n;
  char       *options;

  PetscFunctionBeginUser;
  PetscCall(NMViewerHDF5WriteRealAttribute(viewer, g, "kB", p->moduli.kB));
  PetscCall(NMViewerHDF5WriteRealAttribute(viewer, g, "sigma", p->moduli.sigma));
  PetscCall(NMViewerHDF5WriteRealAttribute(viewer, g, "k1", p->moduli.k1));
  PetscCall(NMViewerHDF5WriteRealAttribute(viewer, g, "k2", p->moduli.k2));
  PetscCall(NMViewerHDF5WriteRealAttribute(viewer, g, "k3", p->moduli.k3));
  PetscCall(NMViewerHDF5WriteRealAttribute(viewer, g, "core_radius", p->core_radius));
  PetscCall(PetscViewerHDF5WriteAttribute(viewer, g, "n", PETSC_INT, &n));
  PetscCall(PetscViewerHDF5WriteAttribute(viewer, g, "grid", PETSC_STRING, NMGridTypes[p->grid]));
  PetscCall(PetscViewerHDF5WriteAttribute(viewer, g, "bc_slope", PETSC_STRING, NMSlopeBCs[p->bc_slope]));
  PetscCall(NMViewerHDF5WriteRealAttribute(viewer, g, "slope", p->slope));
  PetscCall(PetscViewerHDF5WriteAttribute(viewer, g, "bc_phase", PETSC_STRING, NMPhaseBCs[p->bc_phase]));
  PetscCall(NMViewerHDF5WriteRealAttribute(viewer, g, "phase_edge", p->phase_edge));
  PetscCall(PetscViewerHDF5WriteAttribute(viewer, g, "phase_mode", PETSC_STRING, NMPhaseModes[p->phase_mode]));
  PetscCall(NMViewerHDF5WriteRealAttribute(viewer, g, "phase", p->phase));
  PetscCall(NMViewerHDF5WriteRealAttribute(viewer, g, "gauge_margin", p->gauge_margin));
  PetscCall(PetscOptionsGetAll(NULL, &options));
  PetscCall(PetscViewerHDF5WriteAttribute(viewer, g, "options", PETSC_STRING, options));
  PetscCall(PetscFree(options));
  PetscFunctionReturn(PETSC_SUCCESS);
}

static PetscErrorCode write_parameters(PetscViewer viewer, NMProblem prob, const char *tao_type)
{
  const NMParams  *p;
  NMQuadratureType quadrature;
  PetscInt         fe_order;

  PetscFunctionBeginUser;
  PetscCall(NMProblemGetParams(prob, &p));
  PetscCall(NMProblemGetQuadrature(prob, &quadrature));
  PetscCall(NMProblemGetFEOrder(prob, &fe_order));
  PetscCall(NMParamsWriteHDF5(viewer, p));
  PetscCall(PetscViewerHDF5WriteAttribute(viewer, "/parameters", "quadrature", PETSC_STRING, NMQuadratureTypes[quadrature]));
  PetscCall(PetscViewerHDF5WriteAttribute(viewer, "/parameters", "fe_order", PETSC_INT, &fe_order));
  PetscCall(PetscViewerHDF5WriteAttribute(viewer, "/parameters", "tao_type", PETSC_STRING, tao_type));
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* One profile per written state; computed collectively, written by rank 0. */
static PetscErrorCode write_states(NMProblem prob, const NMSolveResult *res, PetscViewer viewer, PetscMPIInt rank, PetscErrorCode *werr, int *werrno)
{
  const NMMinimum *best = NMSolveResultAnswer(res);
  char             group[64];

  PetscFunctionBeginUser;
  for (PetscInt k = -1; k < res->nminima + res->nsaddles; k++) {
    const PetscBool  saddle = (PetscBool)(k >= res->nminima);
    const NMMinimum *m      = k < 0 ? best : (saddle ? &res->saddles[k - res->nminima] : &res->minima[k]);
    NMProfile        prof;

    if (!m) continue;
    PetscCall(NMProfileCompute(prob, m->X, &prof));
    if (k < 0) PetscCall(PetscStrncpy(group, "/state", sizeof(group)));
    else if (saddle) PetscCall(PetscSNPrintf(group, sizeof(group), "/saddles/%" PetscInt_FMT, k - res->nminima));
    else PetscCall(PetscSNPrintf(group, sizeof(group), "/minima/%" PetscInt_FMT, k));
    if (rank == 0) {
      NM_WRITE(werr, werrno, write_state(viewer, group, &prof, m));
      if (k >= 0) NM_WRITE(werr, werrno, NMViewerHDF5WriteRealAttribute(viewer, group, "lambda_min", m->lambda_min));
    }
    PetscCall(NMProfileDestroy(&prof));
  }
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
  PetscCall(PetscViewerHDF5WriteAttribute(viewer, "/state", "richardson_remark", PETSC_STRING, r->remark));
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
  PetscCall(PetscViewerHDF5WriteAttribute(viewer, "/", "format", PETSC_STRING, "nemamorph-solve-1"));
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

/* The stability file's parameters, state and spectrum (rank 0). */
static PetscErrorCode write_spectrum(PetscViewer viewer, NMProblem prob, const NMProfile *prof, const NMSpectrum *spec)
{
  PetscReal     *blocks;
  PetscInt       nconv     = spec->nconv;
  const PetscInt converged = spec->converged;

  PetscFunctionBeginUser;
  PetscCall(write_parameters(viewer, prob, "none"));
  PetscCall(PetscViewerHDF5WriteAttribute(viewer, "/", "format", PETSC_STRING, "nemamorph-stability-1"));
  PetscCall(PetscViewerHDF5PushGroup(viewer, "/stability"));
  PetscCall(NMViewerHDF5WriteReals(viewer, "r", prof->r, prof->n + 1, 1));
  PetscCall(NMViewerHDF5WriteReals(viewer, "phi", prof->phi, prof->n + 1, 1));
  PetscCall(NMViewerHDF5WriteReals(viewer, "psi", prof->psi, prof->n + 1, 1));
  if (nconv > 0) {
    PetscCall(NMViewerHDF5WriteReals(viewer, "eigenvalues", spec->eigenvalues, nconv, 1));
    PetscCall(NMViewerHDF5WriteReals(viewer, "residuals", spec->residuals, nconv, 1));
    PetscCall(PetscMalloc1(nconv, &blocks));
    for (PetscInt k = 0; k < nconv; k++) blocks[k] = (PetscReal)spec->blocks[k];
    PetscCall(NMViewerHDF5WriteReals(viewer, "blocks", blocks, nconv, 1)); /* 0 shape, 1 director, 2 mixed */
    PetscCall(PetscFree(blocks));
  }
  PetscCall(PetscViewerHDF5PopGroup(viewer));
  PetscCall(PetscViewerHDF5WriteAttribute(viewer, "/stability", "nconv", PETSC_INT, &nconv));
  PetscCall(PetscViewerHDF5WriteAttribute(viewer, "/stability", "verdict", PETSC_STRING, NMVerdicts[spec->verdict]));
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
  PetscCall(PetscViewerHDF5PushGroup(viewer, group));
  PetscCall(NMViewerHDF5WriteReals(viewer, "phi", mode->phi, mode->n + 1, 1));
  PetscCall(NMViewerHDF5WriteReals(viewer, "psi", mode->psi, mode->n + 1, 1));
  PetscCall(PetscViewerHDF5PopGroup(viewer));
  PetscCall(NMViewerHDF5WriteRealAttribute(viewer, group, "lambda", spec->eigenvalues[k]));
  PetscCall(PetscViewerHDF5WriteAttribute(viewer, group, "block", PETSC_STRING, NMBlocks[spec->blocks[k]]));
  PetscFunctionReturn(PETSC_SUCCESS);
}

/*
  NMSpectrumWriteHDF5 - write a spectrum (eigenvalues, blocks, residuals, and each
  mode's phi and psi on the nodes) and the state's node radii to `path`, atomically.

  Collective.
*/
PetscErrorCode NMSpectrumWriteHDF5(NMProblem prob, Vec X, const NMSpectrum *spec, const char *path)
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
