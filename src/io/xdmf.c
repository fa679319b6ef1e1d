/* XDMF output of the answer's surface for ParaView: the surface of revolution as a
   quadrilateral mesh (n + 1 radial nodes by NM_XDMF_NTHETA angles, periodic in theta),
   with its geometry, connectivity and point data in a small HDF5 file of its own written
   through PetscViewerHDF5 (the -output file is not touched), and an XDMF 3 file that
   names those datasets. Rank 0 writes both, each to a temporary name that is renamed. */
#include <errno.h>
#include <petscviewerhdf5.h>
#include <stdio.h>
#include <string.h>
#include <unistd.h>

#include "nemamorph/private/io.h"

#define NM_XDMF_NTHETA 64

/* Node fields of the revolved surface, node (i, j) = radius i, angle j at index i nt + j. */
typedef struct {
  PetscInt   nr, nt, nnodes, nquads;
  PetscReal *xyz, *director;           /* 3 per node */
  PetscReal *K, *H, *zeta, *phi, *psi; /* 1 per node */
  PetscInt  *quads;                    /* 4 per quadrilateral */
} NMSurface;

/*
  NMSolveXDMFSurfacePath - the surface file of -output_xdmf: <xmf_path without .xmf>.surface.h5
  (also checked as an output of its own before the solve).

  Not collective.
*/
PetscErrorCode NMSolveXDMFSurfacePath(const char *xmf_path, char *h5, size_t len)
{
  size_t n;

  PetscFunctionBeginUser;
  PetscCall(PetscStrlen(xmf_path, &n));
  if (n >= 4 && !strcmp(xmf_path + n - 4, ".xmf")) n -= 4;
  PetscCheck(n + sizeof(".surface.h5") <= len, PETSC_COMM_SELF, PETSC_ERR_ARG_SIZ, "Option -output_xdmf: file name too long: %s", xmf_path);
  memcpy(h5, xmf_path, n);
  h5[n] = 0;
  PetscCall(PetscStrlcat(h5, ".surface.h5", len));
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* How the XDMF file names the HDF5 file: its base name when both are in one directory
   (readers resolve it relative to the .xmf), otherwise an absolute path. */
static PetscErrorCode surface_reference(const char *xmf_path, const char *h5_path, char *ref, size_t len)
{
  const char *sx = strrchr(xmf_path, '/'), *sh = strrchr(h5_path, '/');
  size_t      dx = sx ? (size_t)(sx - xmf_path) : 0, dh = sh ? (size_t)(sh - h5_path) : 0;

  PetscFunctionBeginUser;
  if (dx == dh && !strncmp(xmf_path, h5_path, dx)) PetscCall(PetscStrncpy(ref, sh ? sh + 1 : h5_path, len));
  else if (h5_path[0] == '/') PetscCall(PetscStrncpy(ref, h5_path, len));
  else {
    char cwd[PETSC_MAX_PATH_LEN];
    PetscCheck(getcwd(cwd, sizeof(cwd)), PETSC_COMM_SELF, PETSC_ERR_SYS, "Option -output_xdmf: cannot get the working directory (%s)", strerror(errno));
    PetscCall(PetscSNPrintf(ref, len, "%s/%s", cwd, h5_path));
  }
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* Node values of a cell field: the average of the two neighbouring cells, ends copied. */
static void cells_to_nodes(PetscInt n, const PetscReal *cell, PetscReal *node)
{
  node[0] = cell[0];
  node[n] = cell[n - 1];
  for (PetscInt i = 1; i < n; i++) node[i] = 0.5 * (cell[i - 1] + cell[i]);
}

static PetscErrorCode surface_destroy(NMSurface *s)
{
  PetscFunctionBeginUser;
  PetscCall(PetscFree2(s->xyz, s->director));
  PetscCall(PetscFree5(s->K, s->H, s->zeta, s->phi, s->psi));
  PetscCall(PetscFree(s->quads));
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* Revolve the profile: geometry, director n = cos(psi) e_s + sin(psi) e_theta with
   e_s = (cos th cos phi, sin th cos phi, sin phi), e_theta = (-sin th, cos th, 0). */
static PetscErrorCode surface_create(const NMProfile *prof, NMSurface *s)
{
  const PetscInt n = prof->n, nr = n + 1, nt = NM_XDMF_NTHETA;
  PetscReal     *Kc, *Hc, *Kn, *Hn;

  PetscFunctionBeginUser;
  s->nr     = nr;
  s->nt     = nt;
  s->nnodes = nr * nt;
  s->nquads = n * nt;
  PetscCall(PetscMalloc2(3 * s->nnodes, &s->xyz, 3 * s->nnodes, &s->director));
  PetscCall(PetscMalloc5(s->nnodes, &s->K, s->nnodes, &s->H, s->nnodes, &s->zeta, s->nnodes, &s->phi, s->nnodes, &s->psi));
  PetscCall(PetscMalloc1(4 * s->nquads, &s->quads));
  PetscCall(PetscMalloc4(n, &Kc, n, &Hc, nr, &Kn, nr, &Hn));
  for (PetscInt i = 0; i < n; i++) {
    Kc[i] = prof->terms[i].gaussian_curvature;
    Hc[i] = prof->terms[i].mean_curvature;
  }
  cells_to_nodes(n, Kc, Kn);
  cells_to_nodes(n, Hc, Hn);
  for (PetscInt i = 0; i < nr; i++) {
    const PetscReal cp = PetscCosReal(prof->phi[i]), sp = PetscSinReal(prof->phi[i]);
    const PetscReal cq = PetscCosReal(prof->psi[i]), sq = PetscSinReal(prof->psi[i]);
    for (PetscInt j = 0; j < nt; j++) {
      const PetscInt  k  = i * nt + j;
      const PetscReal th = 2 * PETSC_PI * j / nt, ct = PetscCosReal(th), st = PetscSinReal(th);

      s->xyz[3 * k + 0]      = prof->r[i] * ct;
      s->xyz[3 * k + 1]      = prof->r[i] * st;
      s->xyz[3 * k + 2]      = prof->zeta[i];
      s->director[3 * k + 0] = cq * ct * cp - sq * st;
      s->director[3 * k + 1] = cq * st * cp + sq * ct;
      s->director[3 * k + 2] = cq * sp;
      s->K[k]                = Kn[i];
      s->H[k]                = Hn[i];
      s->zeta[k]             = prof->zeta[i];
      s->phi[k]              = prof->phi[i];
      s->psi[k]              = prof->psi[i];
    }
  }
  for (PetscInt i = 0; i < n; i++) {
    for (PetscInt j = 0; j < nt; j++) {
      const PetscInt q = i * nt + j, jn = (j + 1) % nt;

      s->quads[4 * q + 0] = i * nt + j;
      s->quads[4 * q + 1] = (i + 1) * nt + j;
      s->quads[4 * q + 2] = (i + 1) * nt + jn;
      s->quads[4 * q + 3] = i * nt + jn;
    }
  }
  PetscCall(PetscFree4(Kc, Hc, Kn, Hn));
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* The connectivity, an integer dataset of shape (nquads, 4). */
static PetscErrorCode write_quads(PetscViewer viewer, const char *name, const NMSurface *s)
{
  IS is;

  PetscFunctionBeginUser;
  PetscCall(ISCreateGeneral(PETSC_COMM_SELF, 4 * s->nquads, s->quads, PETSC_USE_POINTER, &is));
  PetscCall(ISSetBlockSize(is, 4));
  PetscCall(PetscObjectSetName((PetscObject)is, name));
  PetscCall(ISView(is, viewer));
  PetscCall(ISDestroy(&is));
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* The datasets of the surface file; every node field has one row per node (i, j) at i * ntheta + j. */
static const NMDatasetInfo surface_info[] = {
    {"geometry", NM_UNITS_LENGTH, "Position (x, y, z) = (r cos theta, r sin theta, zeta) of every node of the surface of revolution."},
    {"connectivity", NM_UNITS_INDEX, "The four nodes (i, j), (i + 1, j), (i + 1, j + 1), (i, j + 1) of every quadrilateral, as row indices of /geometry."},
    {"K", NM_UNITS_GAUSSIAN, "Gaussian curvature at every node (the two neighbouring cells' values averaged, ends copied)."},
    {"H", NM_UNITS_CURVATURE, "Mean curvature at every node (the two neighbouring cells' values averaged, ends copied)."},
    {"zeta", NM_UNITS_LENGTH, "Height of the membrane at every node."},
    {"phi", NM_UNITS_ANGLE, "Tangent angle phi of the meridian at every node."},
    {"psi", NM_UNITS_ANGLE, "Angle psi of the director from the meridian direction at every node."},
    {"director", NM_UNITS_RATIO, "Unit director n = cos(psi) e_s + sin(psi) e_theta at every node, as (x, y, z) components."},
};

static PetscErrorCode write_surface_data(PetscViewer viewer, const NMSurface *s, const NMMinimum *m)
{
  PetscInt         nr = s->nr, nt = s->nt;
  const PetscReal *fields[] = {s->K, s->H, s->zeta, s->phi, s->psi};

  PetscFunctionBeginUser;
  PetscCall(NMViewerHDF5WriteDescribedReals(viewer, "/", &surface_info[0], s->xyz, 3 * s->nnodes, 3));
  PetscCall(write_quads(viewer, "connectivity", s));
  PetscCall(NMViewerHDF5Describe(viewer, "/connectivity", surface_info[1].units, surface_info[1].description));
  for (size_t f = 0; f < sizeof(fields) / sizeof(fields[0]); f++) PetscCall(NMViewerHDF5WriteDescribedReals(viewer, "/", &surface_info[2 + f], fields[f], s->nnodes, 1));
  PetscCall(NMViewerHDF5WriteDescribedReals(viewer, "/", &surface_info[7], s->director, 3 * s->nnodes, 3));
  PetscCall(NMViewerHDF5WriteRunAttributes(viewer, "nemamorph-surface-2"));
  PetscCall(NMViewerHDF5WriteStringAttribute(viewer, "/", "state", m->state));
  PetscCall(PetscViewerHDF5WriteAttribute(viewer, "/", "energy", PETSC_REAL, &m->energy));
  PetscCall(PetscViewerHDF5WriteAttribute(viewer, "/", "nr", PETSC_INT, &nr));
  PetscCall(PetscViewerHDF5WriteAttribute(viewer, "/", "ntheta", PETSC_INT, &nt));
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* The surface file (rank 0); a failed write is kept in werr, werrno and the file closed. */
static PetscErrorCode write_surface_h5(const char *path, const NMSurface *s, const NMMinimum *m, PetscErrorCode *werr, int *werrno)
{
  PetscViewer    viewer = NULL;
  PetscErrorCode ierr;

  PetscFunctionBeginUser;
  PetscCall(NMOutputQuietBegin());
  ierr = PetscViewerHDF5Open(PETSC_COMM_SELF, path, FILE_MODE_WRITE, &viewer);
  if (!ierr) ierr = write_surface_data(viewer, s, m);
  NMOutputWriteFailed(ierr, werr, werrno);
  PetscCall(NMOutputQuietEnd());
  PetscCall(NMViewerHDF5Close(&viewer, path, werr, werrno));
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* Text with the five XML special characters escaped, for attribute values. */
static void xml_text(FILE *fp, const char *text)
{
  for (const char *c = text; *c; c++) {
    switch (*c) {
    case '&': fputs("&amp;", fp); break;
    case '<': fputs("&lt;", fp); break;
    case '>': fputs("&gt;", fp); break;
    case '"': fputs("&quot;", fp); break;
    case '\'': fputs("&apos;", fp); break;
    default: fputc(*c, fp);
    }
  }
}

static void xml_data_item(FILE *fp, const char *indent, const char *ref, const char *dataset, PetscInt rows, PetscInt cols, PetscBool integer)
{
  fprintf(fp, "%s<DataItem Dimensions=\"%" PetscInt_FMT, indent, rows);
  if (cols > 1) fprintf(fp, " %" PetscInt_FMT, cols);
  fprintf(fp, "\" NumberType=\"%s\" Precision=\"%d\" Format=\"HDF\">", integer ? "Int" : "Float", integer ? (int)sizeof(PetscInt) : (int)sizeof(PetscReal));
  xml_text(fp, ref);
  fprintf(fp, ":/%s</DataItem>\n", dataset);
}

static void xml_attribute(FILE *fp, const char *ref, const char *name, PetscInt nnodes, PetscInt ncomp)
{
  fprintf(fp, "      <Attribute Name=\"%s\" AttributeType=\"%s\" Center=\"Node\">\n", name, ncomp > 1 ? "Vector" : "Scalar");
  xml_data_item(fp, "        ", ref, name, nnodes, ncomp, PETSC_FALSE);
  fprintf(fp, "      </Attribute>\n");
}

static void xml_information(FILE *fp, const char *name, const char *value)
{
  fprintf(fp, "      <Information Name=\"%s\" Value=\"", name);
  xml_text(fp, value);
  fprintf(fp, "\"/>\n");
}

/* The XDMF 3 description of the surface file; returns errno on failure, 0 on success. */
static int write_xmf(const char *path, const char *ref, const NMSurface *s, const NMMinimum *m)
{
  FILE *fp = fopen(path, "w");
  char  buf[64];

  if (!fp) return errno ? errno : EIO;
  fprintf(fp, "<?xml version=\"1.0\" ?>\n<!DOCTYPE Xdmf SYSTEM \"Xdmf.dtd\" []>\n");
  fprintf(fp, "<Xdmf Version=\"3.0\" xmlns:xi=\"http://www.w3.org/2001/XInclude\">\n  <Domain>\n");
  fprintf(fp, "    <Grid Name=\"membrane\" GridType=\"Uniform\">\n");
  xml_information(fp, "state", m->state);
  snprintf(buf, sizeof(buf), "%.17g", (double)m->energy);
  xml_information(fp, "energy", buf);
  snprintf(buf, sizeof(buf), "%.17g", (double)m->apex_height);
  xml_information(fp, "apex_height", buf);
  fprintf(fp, "      <Topology TopologyType=\"Quadrilateral\" NumberOfElements=\"%" PetscInt_FMT "\">\n", s->nquads);
  xml_data_item(fp, "        ", ref, "connectivity", s->nquads, 4, PETSC_TRUE);
  fprintf(fp, "      </Topology>\n      <Geometry GeometryType=\"XYZ\">\n");
  xml_data_item(fp, "        ", ref, "geometry", s->nnodes, 3, PETSC_FALSE);
  fprintf(fp, "      </Geometry>\n");
  xml_attribute(fp, ref, "K", s->nnodes, 1);
  xml_attribute(fp, ref, "H", s->nnodes, 1);
  xml_attribute(fp, ref, "zeta", s->nnodes, 1);
  xml_attribute(fp, ref, "phi", s->nnodes, 1);
  xml_attribute(fp, ref, "psi", s->nnodes, 1);
  xml_attribute(fp, ref, "director", s->nnodes, 3);
  fprintf(fp, "    </Grid>\n  </Domain>\n</Xdmf>\n");
  errno = 0;
  if (fflush(fp) || ferror(fp)) { /* a full disk: the errno of the failed write */
    const int err = errno ? errno : EIO;
    fclose(fp);
    return err;
  }
  return fclose(fp) ? (errno ? errno : EIO) : 0;
}

/*
  NMSolveWriteXDMF - write the answer state of a solve as a surface for ParaView.

  Collective.

  Input:
+ prob     - the problem
. res      - the result of NMSolverSolve(); its answer (NMSolveResultAnswer()) is written
. xmf_path - the XDMF 3 file
- h5_path  - the HDF5 file holding the data, or NULL (or "") for <xmf_path without .xmf>.surface.h5

  The surface of revolution (r cos th, r sin th, zeta(r)) is a quadrilateral mesh of the
  n + 1 radial nodes by 64 angles, periodic in th (the core r < Delta is left open). The
  HDF5 file holds /geometry (nodes x 3), /connectivity (quadrilaterals x 4, node index
  i * 64 + j for radius i and angle j), and the point data /K, /H (cell values averaged
  over the two neighbouring cells, ends copied), /zeta, /phi, /psi and /director (nodes x 3,
  n = cos(psi) e_s + sin(psi) e_theta). The XDMF names them by path in that file, by its
  base name when both files are in one directory. Each file is written by rank 0 under a
  temporary name and renamed.
*/
PetscErrorCode NMSolveWriteXDMF(NMProblem prob, const NMSolveResult *res, const char *xmf_path, const char *h5_path)
{
  const NMMinimum *best = NMSolveResultAnswer(res);
  NMProfile        prof;
  PetscMPIInt      rank;
  char             h5[PETSC_MAX_PATH_LEN], ref[PETSC_MAX_PATH_LEN], failed[PETSC_MAX_PATH_LEN] = "", msg[512] = "";
  MPI_Comm         comm;

  PetscFunctionBeginUser;
  PetscCall(NMProblemGetComm(prob, &comm));
  PetscCheck(best, comm, PETSC_ERR_ARG_WRONGSTATE, "Option -output_xdmf: the solve has no state to write");
  PetscCheck(xmf_path && xmf_path[0], comm, PETSC_ERR_USER_INPUT, "Option -output_xdmf needs a file name");
  PetscCallMPI(MPI_Comm_rank(comm, &rank));
  if (h5_path && h5_path[0]) PetscCall(PetscStrncpy(h5, h5_path, sizeof(h5)));
  else PetscCall(NMSolveXDMFSurfacePath(xmf_path, h5, sizeof(h5)));
  PetscCall(NMProfileCompute(prob, best->X, &prof));
  if (rank == 0) {
    NMSurface      surf;
    NMAtomicFile   h5_file, xmf_file;
    PetscErrorCode werr   = 0;
    int            werrno = 0;

    PetscCall(surface_reference(xmf_path, h5, ref, sizeof(ref)));
    PetscCall(NMAtomicFileBegin(h5, &h5_file));
    PetscCall(NMAtomicFileBegin(xmf_path, &xmf_file));
    PetscCall(surface_create(&prof, &surf));
    PetscCall(write_surface_h5(h5_file.tmp, &surf, best, &werr, &werrno));
    if (werr) {
      PetscCall(NMAtomicFileAbort(&h5_file));
      NMOutputWriteErrorText(werr, werrno, msg, sizeof(msg));
    } else {
      int rerr;
      PetscCall(NMAtomicFileRename(&h5_file, &rerr));
      if (rerr) snprintf(msg, sizeof(msg), "%s", NMOutputStrerror(rerr));
    }
    if (msg[0]) {
      PetscCall(NMAtomicFileAbort(&xmf_file));
      PetscCall(PetscStrncpy(failed, h5, sizeof(failed)));
    } else {
      int xerr = write_xmf(xmf_file.tmp, ref, &surf, best);
      if (xerr) PetscCall(NMAtomicFileAbort(&xmf_file));
      else PetscCall(NMAtomicFileRename(&xmf_file, &xerr));
      if (xerr) {
        snprintf(msg, sizeof(msg), "%s", NMOutputStrerror(xerr));
        PetscCall(PetscStrncpy(failed, xmf_path, sizeof(failed)));
      }
    }
    PetscCall(surface_destroy(&surf));
  }
  PetscCall(NMProfileDestroy(&prof));
  PetscCallMPI(MPI_Bcast(msg, (PetscMPIInt)sizeof(msg), MPI_CHAR, 0, comm));
  PetscCallMPI(MPI_Bcast(failed, (PetscMPIInt)sizeof(failed), MPI_CHAR, 0, comm));
  PetscCheck(!msg[0], comm, PETSC_ERR_FILE_WRITE, "Option -output_xdmf: cannot write %s (%s); it is left as it was and no temporary file remains", failed, msg);
  PetscFunctionReturn(PETSC_SUCCESS);
}
